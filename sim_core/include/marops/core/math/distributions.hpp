#pragma once
// Distribution functions the sweep's sampling and statistics use: the standard normal CDF and its inverse, and the
// two-sided quantile of Student's t distribution (the confidence interval of a mean over replications).
#include <cstdint>

namespace marops::math {

// Phi(z) = P(Z <= z) for a standard normal Z, from std::erfc (accurate in both tails).
double normal_cdf(double z);

// Phi^-1(p) for p in (0, 1): Acklam's rational approximation (relative error below 1.2e-9) refined by one Halley step
// on normal_cdf, which brings it to about 1e-15. Throws marops::Error (usage) for p outside (0, 1).
double normal_quantile(double p);

// P(|T| <= t) for Student's t with nu >= 1 degrees of freedom, t >= 0: the closed finite sums of Abramowitz and Stegun
// 26.7.3 (nu odd) and 26.7.4 (nu even) in theta = atan(t / sqrt(nu)).
double student_t_two_sided(double t, std::uint64_t nu);

// The t with P(|T| <= t) = confidence (e.g. 0.95 gives 12.706 for nu = 1, 2.262 for nu = 9): bisection on
// student_t_two_sided to a relative 1e-12. Throws marops::Error (usage) for confidence outside (0, 1) or nu = 0.
double student_t_two_sided_quantile(double confidence, std::uint64_t nu);

}  // namespace marops::math
