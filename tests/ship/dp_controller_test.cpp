// DPController on an independent 3-DOF surrogate; reference-model step response against its closed form.
#include <cmath>

#include <gtest/gtest.h>

#include "harness.hpp"
#include "surrogate.hpp"

using marops::test::Harness;
using marops::test::Surrogate3Dof;

namespace {
constexpr double deg = 3.14159265358979323846 / 180.0;

void feed(Harness& c, const Surrogate3Dof& s) {
  c.set("sensor.northPosition", s.x[0]);
  c.set("sensor.eastPosition", s.x[1]);
  c.set("sensor.headingAngle", s.x[2]);
  c.set("sensor.surgeVelocity", s.x[3]);
  c.set("sensor.swayVelocity", s.x[4]);
  c.set("sensor.yawVelocity", s.x[5]);
}

TEST(DPController, ReferenceModelFollowsTheThirdOrderStepResponse) {
  Harness c("DPController");
  c.set("ref.max_speed", 100.0);  // speed limit out of the way
  c.initialize();
  c.set("enable", 1.0);
  c.set("ref.north", 10.0);
  const double w = 0.1;
  for (int k = 1; k <= 6000; ++k) {
    c.step(0.01);
    if (k % 500 == 0) {
      const double t = 0.01 * k;
      // zeta = 1: x_d / r = w^3 / (s + w)^3, step response 1 - e^-wt (1 + wt + (wt)^2 / 2).
      const double expected = 10.0 * (1.0 - std::exp(-w * t) * (1.0 + w * t + 0.5 * w * w * t * t));
      // Euler at h = 0.01 s on w = 0.1 rad/s: error O(w h) = 1e-3 of the step.
      EXPECT_NEAR(c.get("desired.north"), expected, 1e-2) << "t = " << t;
    }
  }
}

TEST(DPController, ReferenceSpeedIsLimited) {
  Harness c("DPController");
  c.set("ref.max_speed", 0.2);
  c.initialize();
  c.set("enable", 1.0);
  c.set("ref.north", 100.0);
  c.set("ref.east", 100.0);
  double max_speed = 0.0;
  for (int k = 0; k < 20000; ++k) {
    c.step(0.01);
    max_speed = std::max(max_speed, std::hypot(c.get("desired.north.vel"), c.get("desired.east.vel")));
  }
  EXPECT_NEAR(max_speed, 0.2, 1e-9);
}

TEST(DPController, BringsTheSurrogateBackAndRejectsAConstantDisturbance) {
  Harness c("DPController");
  c.initialize();
  Surrogate3Dof ship;
  ship.x = {10.0, -5.0, 10.0 * deg, 0.0, 0.0, 0.0};
  ship.w = {20e3, -10e3, 5e4};  // current-and-wind-like mean load: needs the integral action
  c.set("ref.north", 0.0);
  c.set("ref.east", 0.0);
  c.set("ref.psi", 0.0);
  c.set("enable", 1.0);
  feed(c, ship);
  for (int k = 0; k < 60000; ++k) {  // 600 s
    c.step(0.01);
    ship.tau = {c.get("cmd.force.x"), c.get("cmd.force.y"), c.get("cmd.force.psi")};
    ship.step(0.01);
    feed(c, ship);
  }
  // With integral action the static error vanishes; after 600 s the remaining transient is a few cm at
  // the closed-loop time constants (~ 10 / w_n = 100 s for the integral mode).
  EXPECT_LT(std::hypot(ship.x[0], ship.x[1]), 0.1);
  EXPECT_LT(std::fabs(ship.x[2]), 0.1 * deg);
  // The commanded force balances the disturbance (in body axes at psi ~ 0): 2 %.
  EXPECT_NEAR(c.get("cmd.force.x"), -20e3, 400.0);
  EXPECT_NEAR(c.get("cmd.force.y"), 10e3, 200.0);
}

TEST(DPController, CommandsNothingDuringTheTwoStepWarmUp) {
  Harness c("DPController");
  c.initialize();
  c.set("enable", 1.0);
  c.set("sensor.northPosition", 5.0);  // the observer's first estimate, arriving late
  c.step(0.01);
  EXPECT_EQ(c.get("cmd.force.x"), 0.0);
  EXPECT_EQ(c.get("desired.north"), 5.0);  // the reference model starts at the vessel, not at 0
}

TEST(DPController, DisableZeroesAndResetsTheIntegrator) {
  Harness c("DPController");
  c.initialize();
  c.set("enable", 1.0);
  c.set("sensor.northPosition", 0.0);
  c.step(0.01);
  c.step(0.01);  // the two warm-up steps of the Jacobi chain
  c.set("sensor.northPosition", 2.0);  // a constant error of 2 m against a reference at 0
  for (int k = 0; k < 1000; ++k) c.step(0.01);
  EXPECT_LT(c.get("cmd.force.x"), -6.15e3 * 1.5);  // P plus accumulated integral
  c.set("enable", 0.0);
  c.step(0.01);
  EXPECT_EQ(c.get("cmd.force.x"), 0.0);
  EXPECT_EQ(c.get("cmd.force.psi"), 0.0);
  // Re-enabled at the same position: the reference model restarts at the vessel, so no jump: the first output is the
  // reference model's first 10 ms of motion towards 0 (~0.02 N), against 12 kN that the P term alone gave for 2 m.
  c.set("enable", 1.0);
  c.step(0.01);
  EXPECT_NEAR(c.get("cmd.force.x"), 0.0, 1.0);
}

TEST(DPController, AntiWindupClipsTheIntegralAndTheOutput) {
  Harness c("DPController");
  c.set("max_force.surge", 50e3);
  c.initialize();
  c.set("enable", 1.0);
  c.step(0.01);
  c.step(0.01);  // warm-up
  c.set("sensor.northPosition", 100.0);  // huge error: P alone saturates
  for (int k = 0; k < 10000; ++k) c.step(0.01);
  EXPECT_DOUBLE_EQ(c.get("cmd.force.x"), -50e3);
  // Back to zero error: without windup the output leaves saturation at once, at most the clipped integral remains.
  c.set("sensor.northPosition", c.get("desired.north"));
  c.step(0.01);
  EXPECT_LE(std::fabs(c.get("cmd.force.x")), 0.5 * 50e3 + 1.0);
}

}  // namespace
