#include "marops/core/math/constants.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace marops::math;

// The constants are the doubles nearest to the real numbers; the literals below are the shortest decimal spellings of
// those doubles, as the code replaced by this header wrote them, so equality is exact.
TEST(MathConstants, AreTheNearestDoubles) {
  EXPECT_EQ(pi, 3.141592653589793);
  EXPECT_EQ(two_pi, 6.283185307179586);
  EXPECT_EQ(half_pi, 1.5707963267948966);
  EXPECT_EQ(pi, std::acos(-1.0));
  EXPECT_EQ(two_pi, 2.0 * pi);
}

TEST(MathConstants, DegreeConversions) {
  EXPECT_EQ(deg_to_rad(180.0), pi);
  EXPECT_EQ(deg_to_rad(90.0), half_pi);
  EXPECT_EQ(rad_to_deg(pi), 180.0);
  // The protocol converted with deg * (2 pi / 360): the factor is the same double as pi / 180 (scaling by 2 is exact),
  // so deg_to_rad reproduces it bit for bit.
  for (double d : {-720.5, -90.0, 0.1, 1.0, 33.3, 45.0, 123.456, 359.999, 1e6}) EXPECT_EQ(deg_to_rad(d), d * (two_pi / 360.0));
  // A round trip is exact to a few ulps (two roundings each way).
  for (double d : {0.1, 1.0, 33.3, 123.456}) EXPECT_NEAR(rad_to_deg(deg_to_rad(d)), d, 4 * d * 1.1e-16);
}

}  // namespace
