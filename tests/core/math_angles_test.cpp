#include "marops/core/math/angles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using namespace marops::math;

// The forms these wraps replaced, written out here so the tests pin bit identity.
double old_dp_wrap(double angle_rad) {
  double a = std::fmod(angle_rad + pi, two_pi);
  if (a < 0.0) a += two_pi;
  return a - pi;
}
double old_protocol_wrap(double r) {
  r = std::fmod(r, two_pi);
  if (r < 0) r += two_pi;
  if (r >= two_pi) r = 0.0;
  return r;
}

const double samples[] = {0.0, -0.0, 1e-300, -1e-300, -1e-17, 1e-17, 0.5, -0.5, 3.0, -3.0, pi, -pi, two_pi, -two_pi,
                          7.0, -7.0, 100.25, -100.25, 1e9, -1e9, std::nextafter(pi, 0.0), std::nextafter(-pi, 0.0)};

TEST(Angles, WrapToPiIsTheDpChainsWrap) {
  for (double a : samples) EXPECT_EQ(wrap_to_pi(a), old_dp_wrap(a)) << a;
}

TEST(Angles, WrapToTwoPiIsTheProtocolsWrap) {
  for (double a : samples) EXPECT_EQ(wrap_to_two_pi(a), old_protocol_wrap(a)) << a;
}

TEST(Angles, Ranges) {
  for (double a : samples) {
    const double w = wrap_to_two_pi(a);
    EXPECT_GE(w, 0.0) << a;
    EXPECT_LT(w, two_pi) << a;
    const double c = wrap_to_two_pi_closed(a);
    EXPECT_GE(c, 0.0) << a;
    EXPECT_LE(c, two_pi) << a;
    const double p = wrap_to_pi(a);
    EXPECT_GE(p, -pi) << a;
    EXPECT_LE(p, pi) << a;
  }
}

TEST(Angles, TinyNegativeAngle) {
  // The closed wrap rounds -1e-17 + 2 pi to 2 pi; the half-open one maps that to 0.
  EXPECT_EQ(wrap_to_two_pi_closed(-1e-17), two_pi);
  EXPECT_EQ(wrap_to_two_pi(-1e-17), 0.0);
  // A larger negative angle is representable below 2 pi.
  EXPECT_LT(wrap_to_two_pi_closed(-1e-12), two_pi);
}

TEST(Angles, WrapsKeepTheAngle) {
  // The wrapped angle differs from the original by a multiple of 2 pi: same sine and cosine to rounding (the
  // tolerance allows for the fmod's exact remainder against a rounded 2 pi, a few ulps of the input's magnitude).
  for (double a : {0.3, -0.3, 4.0, -4.0, 10.0, -10.0, 1000.0}) {
    const double tol = 8.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::fabs(a) / two_pi) * two_pi;
    EXPECT_NEAR(std::sin(wrap_to_pi(a)), std::sin(a), tol) << a;
    EXPECT_NEAR(std::cos(wrap_to_pi(a)), std::cos(a), tol) << a;
    EXPECT_NEAR(std::sin(wrap_to_two_pi(a)), std::sin(a), tol) << a;
    EXPECT_NEAR(std::cos(wrap_to_two_pi(a)), std::cos(a), tol) << a;
  }
  EXPECT_DOUBLE_EQ(wrap_to_pi(1.5 * pi), -0.5 * pi);
  EXPECT_DOUBLE_EQ(wrap_to_two_pi(-0.5 * pi), 1.5 * pi);
}

}  // namespace
