#include "marops/core/math/frames.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "marops/core/math/constants.hpp"

namespace {

using namespace marops::math;

const double angle_sets[][3] = {{0.0, 0.0, 0.0}, {0.1, -0.2, 0.3}, {-0.5, 0.4, 2.9}, {0.05, 0.02, -1.4}, {1.0, 1.2, -3.0}};

// Independent construction: R = Rz(psi) Ry(theta) Rx(phi) from Eigen's axis rotations. The two differ only by
// rounding of a few products of unit-magnitude terms, so 1e-15 bounds the difference.
TEST(Frames, RotationIsZyxEulerComposition) {
  for (const auto& e : angle_sets) {
    const Eigen::Matrix3d expected = (Eigen::AngleAxisd(e[2], Eigen::Vector3d::UnitZ()) *
                                      Eigen::AngleAxisd(e[1], Eigen::Vector3d::UnitY()) *
                                      Eigen::AngleAxisd(e[0], Eigen::Vector3d::UnitX()))
                                         .toRotationMatrix();
    double r[9];
    rotation_ned_from_body(e[0], e[1], e[2], r);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(r[3 * i + j], expected(i, j), 1e-15);
    // The Eigen form has the same entries bit for bit.
    const Eigen::Matrix3d m = rotation_ned_from_body(e);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_EQ(m(i, j), r[3 * i + j]);
  }
}

TEST(Frames, RotateAndTransposeAreInverse) {
  const double v[3] = {1.5, -2.0, 0.25};
  for (const auto& e : angle_sets) {
    double r[9], ned[3], back[3];
    rotation_ned_from_body(e[0], e[1], e[2], r);
    rotate(r, v, ned);
    rotate_transposed(r, ned, back);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], v[i], 1e-14);  // orthonormal to rounding, |v| ~ 2.5
  }
  // Yaw 90 deg: body x (forward) points east.
  double r[9], out[3];
  const double x[3] = {1.0, 0.0, 0.0};
  rotation_ned_from_body(0.0, 0.0, half_pi, r);
  rotate(r, x, out);
  EXPECT_NEAR(out[0], 0.0, 1e-16);
  EXPECT_NEAR(out[1], 1.0, 1e-16);
  EXPECT_NEAR(out[2], 0.0, 1e-16);
}

TEST(Frames, Cross) {
  const double a[3] = {1.0, 2.0, 3.0}, b[3] = {-4.0, 0.5, 2.0};
  double c[3];
  cross(a, b, c);
  EXPECT_EQ(c[0], 2.0 * 2.0 - 3.0 * 0.5);
  EXPECT_EQ(c[1], 3.0 * -4.0 - 1.0 * 2.0);
  EXPECT_EQ(c[2], 1.0 * 0.5 - 2.0 * -4.0);
}

// Independent check: omega = T^{-1}(Theta) Theta_dot with T^{-1} = [[1, 0, -s theta], [0, c phi, c theta s phi],
// [0, -s phi, c theta c phi]] (Fossen 2011, eq. 2.41) recovers the body rates; rounding of a few products, 1e-14.
TEST(Frames, EulerRatesInvertTheKnownInverse) {
  const double omega[3] = {0.03, -0.2, 0.5};
  for (const auto& e : angle_sets) {
    double rates[3], bounded[3];
    euler_rates(e, omega, rates);
    euler_rates_bounded(e, omega, bounded);
    const double sf = std::sin(e[0]), cf = std::cos(e[0]), st = std::sin(e[1]), ct = std::cos(e[1]);
    const double p = rates[0] - st * rates[2];
    const double q = cf * rates[1] + ct * sf * rates[2];
    const double r = -sf * rates[1] + ct * cf * rates[2];
    EXPECT_NEAR(p, omega[0], 1e-14);
    EXPECT_NEAR(q, omega[1], 1e-14);
    EXPECT_NEAR(r, omega[2], 1e-14);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(bounded[i], rates[i], 1e-14);
  }
}

TEST(Frames, BoundedRatesStayFiniteAtNinetyDegreesPitch) {
  const double e[3] = {0.1, half_pi, 0.0}, omega[3] = {0.0, 0.1, 0.1};
  double rates[3];
  euler_rates_bounded(e, omega, rates);
  for (double x : rates) EXPECT_TRUE(std::isfinite(x));
}

}  // namespace
