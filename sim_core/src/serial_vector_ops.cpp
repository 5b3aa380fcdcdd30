#include "marops/core/serial_vector_ops.hpp"

#include <cmath>

// Each operation below matches the element arithmetic of the same-named N_V*_Serial of SUNDIALS 6.4 (see the header).
namespace marops::detail {

namespace {

inline realtype* data(N_Vector v) { return NV_DATA_S(v); }
inline sunindextype length(N_Vector v) { return NV_LENGTH_S(v); }

sunindextype get_length(N_Vector v) { return length(v); }
realtype* get_array_pointer(N_Vector v) { return data(v); }

void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  const sunindextype n = length(x);
  const realtype* xd = data(x);
  const realtype* yd = data(y);
  realtype* zd = data(z);
  // The library's case order. Every case but a == b and a == -b (below) equals a x + b y element for element, as
  // multiplying by +-1 is exact; those two factor the sum.
  const bool plus_minus_one = (a == 1.0 || a == -1.0 || b == 1.0 || b == -1.0);
  if (!plus_minus_one && a == b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
    return;
  }
  if (!plus_minus_one && a == -b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
    return;
  }
  if (b == 1.0 && a == 1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] + yd[i];
    return;
  }
  if (b == 1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] + yd[i];
    return;
  }
  if (a == 1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = b * yd[i] + xd[i];
    return;
  }
  if (b == -1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] - yd[i];
    return;
  }
  if (a == -1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = b * yd[i] - xd[i];
    return;
  }
  for (sunindextype i = 0; i < n; ++i) zd[i] = (a * xd[i]) + (b * yd[i]);
}

void constant(realtype c, N_Vector z) {
  realtype* zd = data(z);
  for (sunindextype i = 0, n = length(z); i < n; ++i) zd[i] = c;
}

void scale(realtype c, N_Vector x, N_Vector z) {
  const realtype* xd = data(x);
  realtype* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = c * xd[i];  // c = +-1: exact, as the library's copy
}

void absolute(N_Vector x, N_Vector z) {
  const realtype* xd = data(x);
  realtype* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = std::fabs(xd[i]);
}

void inverse(N_Vector x, N_Vector z) {
  const realtype* xd = data(x);
  realtype* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = 1.0 / xd[i];
}

void add_constant(N_Vector x, realtype b, N_Vector z) {
  const realtype* xd = data(x);
  realtype* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = xd[i] + b;
}

void product(N_Vector x, N_Vector y, N_Vector z) {
  const realtype* xd = data(x);
  const realtype* yd = data(y);
  realtype* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = xd[i] * yd[i];
}

realtype weighted_square_sum(N_Vector x, N_Vector w) {
  const realtype* xd = data(x);
  const realtype* wd = data(w);
  realtype sum = 0.0;  // summed in index order, as the library does (no reassociation: no -ffast-math)
  for (sunindextype i = 0, n = length(x); i < n; ++i) {
    const realtype p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}

realtype weighted_rms_norm(N_Vector x, N_Vector w) {
  const realtype mean = weighted_square_sum(x, w) / static_cast<realtype>(length(x));
  return mean <= 0.0 ? 0.0 : std::sqrt(mean);
}

realtype max_norm(N_Vector x) {
  const realtype* xd = data(x);
  realtype largest = 0.0;
  for (sunindextype i = 0, n = length(x); i < n; ++i) {
    if (std::fabs(xd[i]) > largest) largest = std::fabs(xd[i]);
  }
  return largest;
}

// z = c0 X0 + c1 X1 + ...: the library's fallback, N_VScale(c0, X0, z) then N_VLinearSum(c_i, X_i, 1, z, z) for
// i = 1, 2, ..., pass after pass (z may be one of the X_i: each element depends on that element only).
int linear_combination(int count, realtype* c, N_Vector* vectors, N_Vector z) {
  realtype* zd = data(z);
  const sunindextype n = length(z);
  const realtype* x0 = data(vectors[0]);
  for (sunindextype j = 0; j < n; ++j) zd[j] = c[0] * x0[j];
  for (int i = 1; i < count; ++i) {
    const realtype* xi = data(vectors[i]);
    const realtype ci = c[i];
    for (sunindextype j = 0; j < n; ++j) zd[j] = ci * xi[j] + zd[j];
  }
  return 0;
}

// Z_i = a_i x + Y_i: the library's fallback, N_VLinearSum(a_i, x, 1, Y_i, Z_i) for i = 0, 1, ... in turn (a Z_i may
// be x, which the later terms then read).
int scale_add_multi(int count, realtype* a, N_Vector x, N_Vector* ys, N_Vector* zs) {
  const realtype* xd = data(x);
  const sunindextype n = length(x);
  for (int i = 0; i < count; ++i) {
    const realtype* yd = data(ys[i]);
    realtype* zd = data(zs[i]);
    const realtype ai = a[i];
    for (sunindextype j = 0; j < n; ++j) zd[j] = ai * xd[j] + yd[j];
  }
  return 0;
}

}  // namespace

void use_compiled_serial_vector_ops(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvgetlength = get_length;
  ops->nvgetarraypointer = get_array_pointer;
  ops->nvlinearsum = linear_sum;
  ops->nvconst = constant;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = add_constant;
  ops->nvprod = product;
  ops->nvwrmsnorm = weighted_rms_norm;
  ops->nvwsqrsumlocal = weighted_square_sum;
  ops->nvmaxnorm = max_norm;
  ops->nvmaxnormlocal = max_norm;
  ops->nvlinearcombination = linear_combination;
  ops->nvscaleaddmulti = scale_add_multi;
}

}  // namespace marops::detail
