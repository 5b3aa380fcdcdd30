#pragma once
// Reference frames (Fossen's conventions): body axes x forward, y starboard, z down; NED north, east, down; zyx Euler
// angles Theta = (roll phi, pitch theta, yaw psi), yaw clockwise from north. Each function states its formula; the
// operations are written in a fixed order so that every user computes the same bits.
#include <array>
#include <cmath>

#include <Eigen/Core>

namespace marops::math {

// Rotation matrix R(Theta) from body to NED axes (v_ned = R v_body), row-major: r[3 * row + column].
//   R = | c psi c theta   -s psi c phi + c psi s theta s phi    s psi s phi + c psi c phi s theta |
//       | s psi c theta    c psi c phi + s phi s theta s psi   -c psi s phi + s theta s psi c phi |
//       | -s theta         c theta s phi                        c theta c phi                     |
inline void rotation_ned_from_body(double roll, double pitch, double yaw, double* r) {
  const double cf = std::cos(roll), sf = std::sin(roll), ct = std::cos(pitch), st = std::sin(pitch);
  const double cp = std::cos(yaw), sp = std::sin(yaw);
  r[0] = cp * ct;
  r[1] = -sp * cf + cp * st * sf;
  r[2] = sp * sf + cp * cf * st;
  r[3] = sp * ct;
  r[4] = cp * cf + sf * st * sp;
  r[5] = -cp * sf + st * sp * cf;
  r[6] = -st;
  r[7] = ct * sf;
  r[8] = ct * cf;
}

// The same matrix as an Eigen matrix (the same entries, bit for bit). euler = (roll, pitch, yaw).
inline Eigen::Matrix3d rotation_ned_from_body(const double* euler) {
  std::array<double, 9> r;
  rotation_ned_from_body(euler[0], euler[1], euler[2], r.data());
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.data());
}

// out = R v (body to NED for the matrix above), r row-major; out must not alias v.
inline void rotate(const double* r, const double* v, double* out) {
  for (int i = 0; i < 3; ++i) out[i] = r[3 * i] * v[0] + r[3 * i + 1] * v[1] + r[3 * i + 2] * v[2];
}

// out = R^T v (NED to body), r row-major; out must not alias v.
inline void rotate_transposed(const double* r, const double* v, double* out) {
  for (int i = 0; i < 3; ++i) out[i] = r[i] * v[0] + r[3 + i] * v[1] + r[6 + i] * v[2];
}

// out = a x b; out must alias neither.
inline void cross(const double* a, const double* b, double* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// Euler-angle rates from body angular rates, Theta_dot = T(Theta) omega (omega = (p, q, r)):
//   phi_dot   = p + s phi t theta q + c phi t theta r
//   theta_dot = c phi q - s phi r
//   psi_dot   = (s phi q + c phi r) / c theta
// Singular at pitch +-90 deg (c theta = 0); see euler_rates_bounded for a guarded form.
inline void euler_rates(const double* euler, const double* omega, double* rates) {
  const double sf = std::sin(euler[0]), cf = std::cos(euler[0]);
  const double ct = std::cos(euler[1]), tt = std::tan(euler[1]);
  rates[0] = omega[0] + sf * tt * omega[1] + cf * tt * omega[2];
  rates[1] = cf * omega[1] - sf * omega[2];
  rates[2] = (sf * omega[1] + cf * omega[2]) / ct;
}

// T(Theta) omega as euler_rates, with c theta kept at least 1e-6 in magnitude (its sign kept) and t theta computed as
// s theta / c theta from the bounded cosine, so the rates stay finite at pitch +-90 deg. Not bit-identical to
// euler_rates away from the singularity (tan differs from sin / cos in the last bit), so each model keeps its form.
inline void euler_rates_bounded(const double* euler, const double* omega, double* rates) {
  const double cf = std::cos(euler[0]), sf = std::sin(euler[0]);
  const double ct = std::cos(euler[1]);
  const double ct_safe = std::fabs(ct) < 1e-6 ? (ct < 0 ? -1e-6 : 1e-6) : ct;
  const double tt = std::sin(euler[1]) / ct_safe;
  rates[0] = omega[0] + sf * tt * omega[1] + cf * tt * omega[2];
  rates[1] = cf * omega[1] - sf * omega[2];
  rates[2] = (sf * omega[1] + cf * omega[2]) / ct_safe;
}

}  // namespace marops::math
