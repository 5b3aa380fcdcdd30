// The normal quantile and Student's t quantile (sim_core math/distributions) against published tables.
#include "marops/core/math/distributions.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "marops/core/error.hpp"

namespace marops::math {
namespace {

TEST(Distributions, NormalQuantileInvertsTheCdf) {
  // Phi comes from std::erfc, independently of the quantile's rational approximation: after the Halley step the round
  // trip holds to a few ulps of p in the centre and to a relative 1e-12 far in the tails.
  for (double p : {1e-12, 1e-6, 0.001, 0.02425, 0.1, 0.3, 0.5, 0.7, 0.975, 0.999, 1 - 1e-9}) {
    EXPECT_NEAR(normal_cdf(normal_quantile(p)), p, 1e-12 * std::min(p, 1 - p) + 1e-16) << p;
  }
  // Tabulated values (Abramowitz and Stegun 26.2): z(0.975) = 1.959963985, z(0.999) = 3.090232306.
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-12);
  EXPECT_NEAR(normal_quantile(0.999), 3.090232306167814, 1e-12);
  EXPECT_EQ(normal_quantile(0.5), 0.0);
  EXPECT_THROW(normal_quantile(0.0), Error);
  EXPECT_THROW(normal_quantile(1.0), Error);
}

TEST(Distributions, StudentTQuantilesMatchTheTable) {
  // Two-sided 95 % points of Student's t (any statistics table, to the 3 decimals printed there).
  const std::pair<std::uint64_t, double> table[] = {{1, 12.706}, {2, 4.303}, {3, 3.182}, {4, 2.776},  {5, 2.571},
                                                    {9, 2.262},  {10, 2.228}, {19, 2.093}, {29, 2.045}, {120, 1.980}};
  for (const auto& [nu, t] : table) EXPECT_NEAR(student_t_two_sided_quantile(0.95, nu), t, 0.0006) << nu;
  EXPECT_NEAR(student_t_two_sided_quantile(0.99, 4), 4.604, 0.0006);
  EXPECT_NEAR(student_t_two_sided_quantile(0.90, 7), 1.895, 0.0006);
  // Many degrees of freedom: the normal's z = 1.959964 plus the first term of the expansion in 1/nu (Cornish-Fisher,
  // A&S 26.7.5), (z^3 + z) / (4 nu) = 2.37e-5 at nu = 100000; the next term is of order 1e-10.
  EXPECT_NEAR(student_t_two_sided_quantile(0.95, 100000), 1.959964 + 2.3726e-5, 2e-6);
  // nu = 1 is Cauchy: P(|T| <= t) = 2 atan(t) / pi exactly.
  EXPECT_NEAR(student_t_two_sided(1.0, 1), 0.5, 1e-15);
  EXPECT_THROW(student_t_two_sided_quantile(1.0, 3), Error);
}

}  // namespace
}  // namespace marops::math
