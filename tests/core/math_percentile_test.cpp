#include "marops/core/math/percentile.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "marops/core/error.hpp"

namespace {

using marops::math::percentile;
using marops::math::percentile_of_sorted;

// Reference values computed by hand from the definition (type 7): h = p (n - 1), Q = x[i] + (h - i)(x[i+1] - x[i]);
// they match R's quantile(x, type = 7) and numpy.percentile's default for the same samples.
TEST(Percentile, LinearInterpolationBetweenClosestRanks) {
  const std::vector<double> x = {1.0, 2.0, 3.0, 4.0};  // n = 4
  EXPECT_EQ(percentile(x, 0.0), 1.0);
  EXPECT_EQ(percentile(x, 1.0), 4.0);
  EXPECT_EQ(percentile(x, 0.5), 2.5);   // h = 1.5
  EXPECT_EQ(percentile(x, 0.25), 1.75); // h = 0.75
  EXPECT_DOUBLE_EQ(percentile(x, 0.99), 3.97);  // h = 2.97
}

TEST(Percentile, OrderOfInputDoesNotMatter) {
  EXPECT_EQ(percentile({5.0, 1.0, 3.0}, 0.5), 3.0);
  EXPECT_EQ(percentile({5.0, 1.0, 3.0}, 0.75), 4.0);  // h = 1.5 between 3 and 5
}

TEST(Percentile, SingleValueAndTies) {
  EXPECT_EQ(percentile({7.0}, 0.0), 7.0);
  EXPECT_EQ(percentile({7.0}, 0.99), 7.0);
  EXPECT_EQ(percentile({2.0, 2.0, 2.0, 9.0}, 0.5), 2.0);
}

TEST(Percentile, P99OfHundredValues) {
  // 1, 2, ..., 100: h = 0.99 * 99 = 98.01, Q = 99 + 0.01 (100 - 99) = 99.01 (the nearest-rank definitions gave 99 or 100).
  std::vector<double> x;
  for (int i = 1; i <= 100; ++i) x.push_back(i);
  EXPECT_NEAR(percentile_of_sorted(x, 0.99), 99.01, 1e-12);
  EXPECT_EQ(percentile_of_sorted(x, 0.5), 50.5);
}

TEST(Percentile, RejectsEmptySampleAndBadFraction) {
  EXPECT_THROW(percentile({}, 0.5), marops::Error);
  EXPECT_THROW(percentile({1.0}, -0.1), marops::Error);
  EXPECT_THROW(percentile({1.0}, 1.5), marops::Error);
  EXPECT_THROW(percentile({1.0}, std::nan("")), marops::Error);
}

}  // namespace
