#include "marops/core/math/distributions.hpp"

#include <cmath>
#include <string>

#include "marops/core/error.hpp"
#include "marops/core/math/constants.hpp"

namespace marops::math {

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

double normal_quantile(double p) {
  if (!(p > 0.0 && p < 1.0)) throw_usage("normal quantile of " + std::to_string(p) + ": expected a fraction in (0, 1)");
  // Acklam's coefficients: a rational function in the central region, another in sqrt(-2 ln p) in the tails.
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01,  -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  constexpr double p_low = 0.02425;
  double x = 0;
  if (p < p_low || p > 1.0 - p_low) {
    const double q = std::sqrt(-2.0 * std::log(p < p_low ? p : 1.0 - p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
    if (p > 1.0 - p_low) x = -x;
  } else {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  }
  // One Halley step on Phi(x) - p (third-order convergence from 1e-9).
  const double e = normal_cdf(x) - p;
  const double u = e * std::sqrt(2.0 * pi) * std::exp(0.5 * x * x);
  return x - u / (1.0 + 0.5 * x * u);
}

double student_t_two_sided(double t, std::uint64_t nu) {
  if (nu == 0) throw_usage("Student t with 0 degrees of freedom");
  if (!(t > 0.0)) return 0.0;
  const double theta = std::atan(t / std::sqrt(double(nu)));
  const double s = std::sin(theta), c2 = std::cos(theta) * std::cos(theta);
  if (nu % 2 == 1) {
    // A = (2/pi) [theta + sin(theta) (cos + 2/3 cos^3 + ... + (2.4...(nu-3))/(1.3...(nu-2)) cos^(nu-2))]
    double sum = 0, term = std::cos(theta);
    for (std::uint64_t k = 1; k + 2 <= nu; k += 2) {
      sum += term;
      term *= c2 * double(k + 1) / double(k + 2);
    }
    return 2.0 / pi * (theta + s * sum);
  }
  // A = sin(theta) [1 + 1/2 cos^2 + (1.3)/(2.4) cos^4 + ... + (1.3...(nu-3))/(2.4...(nu-2)) cos^(nu-2)]
  double sum = 0, term = 1.0;
  for (std::uint64_t k = 0; k + 2 <= nu; k += 2) {
    sum += term;
    term *= c2 * double(k + 1) / double(k + 2);
  }
  return s * sum;
}

double student_t_two_sided_quantile(double confidence, std::uint64_t nu) {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw_usage("confidence " + std::to_string(confidence) + ": expected a fraction in (0, 1)");
  }
  if (nu == 0) throw_usage("Student t with 0 degrees of freedom");
  double lo = 0.0, hi = 1.0;
  while (student_t_two_sided(hi, nu) < confidence) hi *= 2.0;  // A(t) -> 1 as t grows: terminates
  while (hi - lo > 1e-12 * hi) {
    const double mid = 0.5 * (lo + hi);
    (student_t_two_sided(mid, nu) < confidence ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace marops::math
