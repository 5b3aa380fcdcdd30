// Kinematics of the knuckle-boom crane against an independent computation: the chain built from Eigen homogeneous
// transforms (slew about z, pivot offsets, boom rotations about the boom-plane normal) vs the closed form of physics.md.
#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "marops/models/crane/crane_kinematics.hpp"

#include "crane_harness.hpp"

namespace mc = marops::models::crane;

namespace {

using crane_test::chain_to_outer_boom;

constexpr double deg = 3.14159265358979323846 / 180.0;

Eigen::Vector3d chain_tip(const mc::CraneGeometry& g, const mc::JointPosition& q) {
  return chain_to_outer_boom(g, q) * Eigen::Vector3d(0, 0, -(g.l3_m + q.d4_m));
}

mc::CraneGeometry scaled_geometry() {
  mc::CraneGeometry g;
  g.l2_m = 4.5;
  g.l3_m = 4.68;
  g.l0_m = 0.3;
  return g;
}

}  // namespace

TEST(CraneKinematics, ClosedFormMatchesTransformChainAtManyPostures) {
  // Both are exact; they differ only by rounding (|tip| < 25 m, so 1e-12 m is a few ulps times the chain length).
  for (const auto& g : {mc::CraneGeometry{}, scaled_geometry()}) {
    for (double theta1 : {-3.0, -1.57, 0.0, 0.7, 2.5}) {
      for (double cl1 : {1.1, 1.45, 1.8}) {
        for (double cl2 : {1.2, 1.55, 1.9}) {
          for (double cl3 : {1.5, 6.0, 11.5}) {
            const auto q = mc::joints_from_actuators(theta1, cl1, cl2, cl3);
            const Eigen::Vector3d closed = mc::tip_in_crane_frame(g, q);
            const Eigen::Vector3d chain = chain_tip(g, q);
            EXPECT_NEAR((closed - chain).norm(), 0.0, 1e-12) << theta1 << " " << cl1 << " " << cl2 << " " << cl3;
          }
        }
      }
    }
  }
}

TEST(CraneKinematics, CylinderLawOfCosinesGivesThePublishedJointRanges) {
  // physics.md quotes the ranges to 0.1 deg: theta2 -37.6..51.3 deg, theta3 -23.0..67.7 deg.
  EXPECT_NEAR(mc::main_boom_angle(1.1) / deg, -37.6, 0.15);
  EXPECT_NEAR(mc::main_boom_angle(1.8) / deg, 51.3, 0.15);
  EXPECT_NEAR(mc::outer_boom_angle(1.2) / deg, -23.0, 0.15);
  EXPECT_NEAR(mc::outer_boom_angle(1.9) / deg, 67.7, 0.15);
}

TEST(CraneKinematics, InverseKinematicsRoundTrip) {
  // acos / sqrt round trip: conditioning of acos near the stroke ends stays far from |u| = 1, so 1e-10 m holds.
  for (double cl1 = 1.1; cl1 <= 1.8 + 1e-12; cl1 += 0.07) {
    EXPECT_NEAR(mc::main_cylinder_length(mc::main_boom_angle(cl1)), cl1, 1e-10);
  }
  for (double cl2 = 1.2; cl2 <= 1.9 + 1e-12; cl2 += 0.07) {
    EXPECT_NEAR(mc::outer_cylinder_length(mc::outer_boom_angle(cl2)), cl2, 1e-10);
  }
  for (double theta2 = -37.0 * deg; theta2 < 51.0 * deg; theta2 += 5 * deg) {
    EXPECT_NEAR(mc::main_boom_angle(mc::main_cylinder_length(theta2)), theta2, 1e-10);
  }
}

TEST(CraneKinematics, JacobianAndCylinderRatesMatchFiniteDifferences) {
  // Central differences with h = 1e-6: truncation ~h^2 * |f'''| ~ 1e-11, rounding ~1e-16 * 20 m / 1e-6 = 2e-9.
  const mc::CraneGeometry g = scaled_geometry();
  const mc::JointPosition q{0.4, 0.3, 0.5, 4.0};
  const auto j = mc::tip_jacobian(g, q);
  const double h = 1e-6;
  for (int k = 0; k < 4; ++k) {
    mc::JointPosition plus = q, minus = q;
    double* p[4] = {&plus.theta1_rad, &plus.theta2_rad, &plus.theta3_rad, &plus.d4_m};
    double* m[4] = {&minus.theta1_rad, &minus.theta2_rad, &minus.theta3_rad, &minus.d4_m};
    *p[k] += h;
    *m[k] -= h;
    const Eigen::Vector3d fd = (mc::tip_in_crane_frame(g, plus) - mc::tip_in_crane_frame(g, minus)) / (2 * h);
    EXPECT_NEAR((fd - j.col(k)).norm(), 0.0, 1e-7) << "column " << k;
  }
  for (double cl1 : {1.15, 1.5, 1.75}) {
    const double fd = (mc::main_boom_angle(cl1 + h) - mc::main_boom_angle(cl1 - h)) / (2 * h);
    EXPECT_NEAR(mc::main_boom_angle_rate_per_length(cl1), fd, 1e-6);
  }
  for (double cl2 : {1.25, 1.5, 1.85}) {
    const double fd = (mc::outer_boom_angle(cl2 + h) - mc::outer_boom_angle(cl2 - h)) / (2 * h);
    EXPECT_NEAR(mc::outer_boom_angle_rate_per_length(cl2), fd, 1e-6);
  }
}

TEST(CraneKinematics, ScaledBoomsReachThePublishedOutreach) {
  // Main boom level (theta2 = 0), outer boom horizontal (theta2 + theta3 = 90 deg), telescope out: the closed form
  // gives rho = -a + l2 + (l3 + d4) = 20.3 m with the scaled parameter set (l2 = 4.5 m, l3 = 4.68 m).
  const mc::CraneGeometry g = scaled_geometry();
  const mc::JointPosition q{0.0, 0.0, 90.0 * deg, 11.5};
  EXPECT_NEAR(mc::outreach(g, q), std::hypot(20.3, g.b_m), 1e-9);
}

TEST(CraneKinematics, LinkCentresLieOnTheChain) {
  // The telescope's centre is the chain point half way along the extended part; the outer boom's half way along l3.
  const mc::CraneGeometry g = scaled_geometry();
  const mc::JointPosition q{-1.2, 0.4, 0.6, 5.0};
  const auto c = mc::link_centres(g, q);
  const Eigen::Isometry3d t = chain_to_outer_boom(g, q);
  EXPECT_NEAR((c.outer_boom - t * Eigen::Vector3d(0, 0, -0.5 * g.l3_m)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c.telescope - t * Eigen::Vector3d(0, 0, -(g.l3_m + 0.5 * q.d4_m))).norm(), 0.0, 1e-12);
  Eigen::Isometry3d pivot = Eigen::Isometry3d::Identity();
  pivot.rotate(Eigen::AngleAxisd(q.theta1_rad, Eigen::Vector3d::UnitZ()));
  pivot.translate(Eigen::Vector3d(-g.a_m, -g.b_m, g.l0_m + g.l1_m));
  pivot.rotate(Eigen::AngleAxisd(-q.theta2_rad, Eigen::Vector3d::UnitY()));
  EXPECT_NEAR((c.main_boom - pivot * Eigen::Vector3d(0.5 * g.l2_m, 0, 0)).norm(), 0.0, 1e-12);
}
