#include "marops/core/time.hpp"

#include <gtest/gtest.h>

namespace marops {

TEST(Time, SecondsRoundTripExactly) {
  EXPECT_EQ(from_seconds(0.01), 10'000'000);
  EXPECT_EQ(from_seconds(0.001), 1'000'000);
  EXPECT_EQ(from_seconds(-2.5), -2'500'000'000);
  EXPECT_DOUBLE_EQ(to_seconds(10'000'000), 0.01);
}

TEST(Time, TenMillionStepsAccumulateNoRounding) {
  // 10^7 steps of 0.01 s land exactly on 100000 s; a double accumulator would not.
  const time_ns step = from_seconds(0.01);
  time_ns t = 0;
  double t_double = 0.0;
  for (int i = 0; i < 10'000'000; ++i) {
    t += step;
    t_double += 0.01;
  }
  EXPECT_EQ(t, 100'000 * ns_per_second);
  EXPECT_NE(t_double, 100000.0);  // shows why integer time matters
}

TEST(Time, RejectsNonFinite) {
  EXPECT_THROW(from_seconds(std::nan("")), std::invalid_argument);
  EXPECT_THROW(from_seconds(1e300), std::invalid_argument);
}

}  // namespace marops
