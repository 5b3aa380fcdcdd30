// PMAzimuth, TunnelThruster and ThrusterDrive against the open-water law and the first-order response.
#include <cmath>

#include <gtest/gtest.h>

#include "harness.hpp"
#include "marops/core/math/constants.hpp"

using marops::test::Harness;

namespace {
constexpr double rho = 1025.0;
using marops::math::pi;

TEST(PMAzimuth, ThrustAndTorqueFollowTheOpenWaterLaw) {
  Harness az("PMAzimuth");
  az.initialize();
  az.set("input_act_revs", 180.0);  // 3 rev/s
  az.set("input_act_angle", 0.5);
  az.step(0.01);
  const double d = 1.9, n = 3.0;
  const double thrust = 0.40 * rho * std::pow(d, 4) * n * n;  // independent evaluation of K_T rho D^4 n|n|
  const double torque = 0.060 * rho * std::pow(d, 5) * n * n;
  // Same formula, different evaluation order: agreement to rounding.
  EXPECT_NEAR(az.get("output_thrust"), thrust, 1e-9 * thrust);
  EXPECT_NEAR(az.get("output_force_surge"), thrust * std::cos(0.5), 1e-9 * thrust);
  EXPECT_NEAR(az.get("output_force_sway"), thrust * std::sin(0.5), 1e-9 * thrust);
  EXPECT_EQ(az.get("output_force_heave"), 0.0);
  EXPECT_NEAR(az.get("output_torque"), torque, 1e-9 * torque);
}

TEST(PMAzimuth, ReverseRevolutionsGiveReverseThrustAndSaturate) {
  Harness az("PMAzimuth");
  az.set("max_thrust", 50e3);
  az.initialize();
  az.set("input_act_revs", -120.0);  // -2 rev/s
  az.step(0.01);
  const double thrust = 0.40 * rho * std::pow(1.9, 4) * 4.0;
  EXPECT_NEAR(az.get("output_force_surge"), -thrust, 1e-9 * thrust);
  az.set("input_act_revs", 600.0);
  az.step(0.01);
  EXPECT_DOUBLE_EQ(az.get("output_force_surge"), 50e3);
}

TEST(PMAzimuth, AdvanceSpeedReducesThrustByTheLinearKtSlope) {
  Harness az("PMAzimuth");
  az.set("advance_slope", 0.3);
  az.set("wake_fraction", 0.2);
  az.initialize();
  az.set("input_act_revs", 180.0);
  az.set("input_cg_surge_vel", 2.0);
  az.step(0.01);
  // J = Va / (n D) with Va = (1 - w) u; K_T = 0.40 - 0.3 J.
  const double j = 0.8 * 2.0 / (3.0 * 1.9);
  const double thrust = (0.40 - 0.3 * j) * rho * std::pow(1.9, 4) * 9.0;
  EXPECT_NEAR(az.get("output_thrust"), thrust, 1e-9 * thrust);
}

TEST(PMAzimuth, DisabledGivesNothingAndPositionPassesThrough) {
  Harness az("PMAzimuth");
  az.set("input_enabled", 0.0);
  az.set("input_x_rel_ap", 1.5);
  az.set("input_y_rel_cl", -2.0);
  az.set("input_z_rel_bl", 0.3);
  az.initialize();
  az.set("input_act_revs", 200.0);
  az.step(0.01);
  EXPECT_EQ(az.get("output_force_surge"), 0.0);
  EXPECT_EQ(az.get("output_torque"), 0.0);
  EXPECT_EQ(az.get("output_x_rel_ap"), 1.5);
  EXPECT_EQ(az.get("output_y_rel_cl"), -2.0);
  EXPECT_EQ(az.get("output_z_rel_bl"), 0.3);
}

TEST(TunnelThruster, PushesToStarboardForPositiveRevolutions) {
  Harness tunnel("TunnelThruster");
  tunnel.initialize();
  tunnel.set("input_act_revs", 300.0);  // 5 rev/s
  tunnel.step(0.01);
  const double thrust = 0.40 * rho * 1.0 * 25.0;
  EXPECT_EQ(tunnel.get("output_force_surge"), 0.0);
  EXPECT_NEAR(tunnel.get("output_force_sway"), thrust, 1e-9 * thrust);
}

TEST(ThrusterDrive, ShaftSpeedIsFirstOrderWithTheTimeConstant) {
  Harness drive("ThrusterDrive");
  drive.set("time_constant", 0.8);
  drive.set("max_shaft_acceleration", 1e3);  // rate limit out of the way
  drive.initialize();
  drive.set("ThrustCom", 40e3);
  const double w_ref = drive.get("max_shaft_speed") > 0 ? 2.0 * pi * std::sqrt(40e3 / (rho * std::pow(1.9, 4) * 0.40)) : 0;
  for (int k = 0; k < 80; ++k) drive.step(0.01);  // t = tau
  // The exponential step is exact at step boundaries: 1 - e^-1 to rounding (1e-9 relative).
  EXPECT_NEAR(drive.get("Shaft.f"), w_ref * (1.0 - std::exp(-1.0)), 1e-9 * w_ref);
  for (int k = 0; k < 800; ++k) drive.step(0.01);  // 11 tau: e^-11 < 2e-5
  EXPECT_NEAR(drive.get("Shaft.f"), w_ref, 2e-5 * w_ref);
}

TEST(ThrusterDrive, RateLimitGivesARamp) {
  Harness drive("ThrusterDrive");
  drive.set("max_shaft_acceleration", 2.0);
  drive.initialize();
  drive.set("ThrustCom", 70e3);
  for (int k = 0; k < 100; ++k) drive.step(0.01);
  // Rate limit active throughout (the unlimited first step would be ~0.2 rad/s > 0.02): w = a t.
  EXPECT_NEAR(drive.get("Shaft.f"), 2.0, 1e-9);
}

TEST(ThrusterDrive, SteadyThrustOfTheDrivenAzimuthEqualsTheCommand) {
  Harness drive("ThrusterDrive");
  Harness az("PMAzimuth");
  drive.initialize();
  az.initialize();
  drive.set("ThrustCom", 30e3);
  for (int k = 0; k < 2000; ++k) {
    drive.step(0.01);
    az.set("input_act_revs", drive.get("Shaft.f") * 60.0 / (2.0 * pi));
    az.step(0.01);
    drive.set("Shaft.e", az.get("output_torque"));
  }
  // After 20 tau the shaft is at the inverse-thrust-law speed: thrust within 1e-6 of the command.
  EXPECT_NEAR(az.get("output_thrust"), 30e3, 30e3 * 1e-6);
  // Electrical power = w Q / efficiency.
  EXPECT_NEAR(drive.get("P_el"), drive.get("Shaft.f") * az.get("output_torque") / 0.95, 1.0);
  EXPECT_NEAR(drive.get("P_demand"), drive.get("P_el"), 1e-4 * drive.get("P_el"));
  // A thrust factor of 0.25 from the power plant gives a quarter of the thrust.
  drive.set("power_limit_factor", 0.25);
  for (int k = 0; k < 2000; ++k) {
    drive.step(0.01);
    az.set("input_act_revs", drive.get("Shaft.f") * 60.0 / (2.0 * pi));
    az.step(0.01);
  }
  EXPECT_NEAR(az.get("output_thrust"), 7.5e3, 7.5e3 * 1e-6);
}

TEST(ThrusterDrive, SpeedCommandModeClipsAtMaxSpeed) {
  Harness drive("ThrusterDrive");
  drive.set("command_mode", 1);
  drive.set("max_shaft_speed", 20.0);
  drive.initialize();
  EXPECT_DOUBLE_EQ(drive.get("Shaft.f"), 0.0);
  drive.set("ThrustCom", 50.0);
  drive.step(0.01);
  EXPECT_DOUBLE_EQ(drive.get("shaft_speed_ref"), 20.0);
}

}  // namespace
