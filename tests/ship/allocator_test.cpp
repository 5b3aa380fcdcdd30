// Allocator: feasible demands reproduced, infeasible demands scaled in the demanded direction, rate limits respected.
#include <cmath>

#include <gtest/gtest.h>

#include "harness.hpp"

using marops::test::Harness;

namespace {

void demand(Harness& a, double x, double y, double n) {
  a.set("desiredGenForce.north", x);
  a.set("desiredGenForce.east", y);
  a.set("desiredGenForce.yaw", n);
}

Harness make_allocator() {
  Harness a("Allocator");
  a.initialize();
  a.set("enable", 1.0);
  a.set("vessel.cg_x_rel_ap", 15.56);
  a.set("vessel.cg_y_rel_cl", 0.0);
  return a;
}

TEST(Allocator, FeasibleDemandIsReproducedOnceTheAzimuthsHaveTurned) {
  Harness a = make_allocator();
  const double x = 40e3, y = 15e3, n = 2e5;
  demand(a, x, y, n);
  for (int k = 0; k < 2000; ++k) a.step(0.01);  // 20 s: any turn of <= pi at 0.4 rad/s is done in 8 s
  EXPECT_EQ(a.get("saturation_scale"), 1.0);
  // The requirement is 1 %; once the angles have converged the achieved force is B u = tau to rounding.
  EXPECT_NEAR(a.get("alloc.force.north"), x, 0.01 * std::fabs(x));
  EXPECT_NEAR(a.get("alloc.force.east"), y, 0.01 * std::fabs(y));
  EXPECT_NEAR(a.get("alloc.torque.yaw"), n, 0.01 * std::fabs(n));
  // Independent check of the moment from the outputs: positions from physics.md, CG 15.56 m forward of the AP.
  double fx = 0, fy = 0, mz = 0;
  const double xs[2] = {1.5, 1.5}, ys[2] = {-2.0, 2.0};
  for (int i = 0; i < 2; ++i) {
    const std::string p = "azimuth" + std::to_string(i);
    const double f = a.get(p + ".force"), ang = a.get(p + ".angle");
    fx += f * std::cos(ang);
    fy += f * std::sin(ang);
    mz += (xs[i] - 15.56) * f * std::sin(ang) - ys[i] * f * std::cos(ang);
  }
  fy += a.get("tunnel.force");
  mz += (30.0 - 15.56) * a.get("tunnel.force");
  EXPECT_NEAR(fx, x, 0.01 * x);
  EXPECT_NEAR(fy, y, 0.01 * y);
  EXPECT_NEAR(mz, n, 0.01 * n);
}

TEST(Allocator, InfeasibleDemandSaturatesInTheDemandedDirection) {
  Harness a = make_allocator();
  const double x = 1e6, y = -4e5, n = 3e6;  // far beyond 2 x 75 kN + 28 kN
  demand(a, x, y, n);
  for (int k = 0; k < 2000; ++k) a.step(0.01);
  const double s = a.get("saturation_scale");
  EXPECT_GT(s, 0.0);
  EXPECT_LT(s, 1.0);
  for (const char* name : {"azimuth0.force", "azimuth1.force", "tunnel.force", "alloc.force.north", "alloc.torque.yaw"}) {
    EXPECT_TRUE(std::isfinite(a.get(name))) << name;
  }
  EXPECT_LE(std::fabs(a.get("azimuth0.force")), 75e3 * (1 + 1e-12));
  EXPECT_LE(std::fabs(a.get("azimuth1.force")), 75e3 * (1 + 1e-12));
  EXPECT_LE(std::fabs(a.get("tunnel.force")), 28e3 * (1 + 1e-12));
  // At least one thruster is at its limit (the scale is the largest feasible one).
  const double use = std::max({std::fabs(a.get("azimuth0.force")) / 75e3, std::fabs(a.get("azimuth1.force")) / 75e3,
                               std::fabs(a.get("tunnel.force")) / 28e3});
  EXPECT_NEAR(use, 1.0, 1e-6);  // bisection to 2^-40 on s
  // Best-effort direction: the achieved force is s * tau in every component (1 %).
  EXPECT_NEAR(a.get("alloc.force.north"), s * x, 0.01 * s * std::fabs(x));
  EXPECT_NEAR(a.get("alloc.force.east"), s * y, 0.01 * s * std::fabs(y));
  EXPECT_NEAR(a.get("alloc.torque.yaw"), s * n, 0.01 * s * std::fabs(n));
}

TEST(Allocator, NonFiniteDemandGivesNoNaN) {
  Harness a = make_allocator();
  demand(a, std::nan(""), 1e4, 0.0);
  a.step(0.01);
  EXPECT_TRUE(std::isfinite(a.get("azimuth0.force")));
  EXPECT_TRUE(std::isfinite(a.get("azimuth0.angle")));
}

TEST(Allocator, AzimuthTurningRateIsLimited) {
  Harness a = make_allocator();
  demand(a, 60e3, 0.0, 0.0);
  for (int k = 0; k < 100; ++k) a.step(0.01);
  EXPECT_NEAR(a.get("azimuth0.angle"), 0.0, 1e-9);
  // Now a pure sway demand: the azimuths must turn by about pi/2 (or reverse); 0.4 rad/s at most.
  demand(a, 0.0, 60e3, 0.0);
  const double rate = 0.4, dt = 0.01;
  double previous[2] = {a.get("azimuth0.angle"), a.get("azimuth1.angle")};
  double max_step = 0.0;
  int steps_turning = 0;
  for (int k = 0; k < 1000; ++k) {
    a.step(dt);
    for (int i = 0; i < 2; ++i) {
      const double now = a.get("azimuth" + std::to_string(i) + ".angle");
      const double delta = std::fabs(std::remainder(now - previous[i], 2.0 * 3.14159265358979323846));
      max_step = std::max(max_step, delta);
      if (i == 0 && delta > 1e-12) ++steps_turning;
      previous[i] = now;
    }
  }
  EXPECT_LE(max_step, rate * dt * (1 + 1e-9));
  EXPECT_NEAR(max_step, rate * dt, 1e-9);  // the limit was reached, so the test could fail
  EXPECT_GT(steps_turning, 100);           // the turn took more than 1 s (it is ~ 1 rad or more at 0.4 rad/s)
  EXPECT_NEAR(a.get("alloc.force.east"), 60e3, 600.0);
  // Feasible only by redistribution: the least-norm solution puts 29.5 kN on the 28 kN tunnel, and scaling the whole
  // vector would have given 95 % of the demand.
  EXPECT_EQ(a.get("saturation_scale"), 1.0);
  EXPECT_NEAR(std::fabs(a.get("tunnel.force")), 28e3, 1e-6);
}

TEST(Allocator, DisabledGivesZeroForce) {
  Harness a = make_allocator();
  demand(a, 60e3, 10e3, 1e5);
  a.step(0.01);
  a.set("enable", 0.0);
  a.step(0.01);
  EXPECT_EQ(a.get("azimuth0.force"), 0.0);
  EXPECT_EQ(a.get("tunnel.force"), 0.0);
  EXPECT_EQ(a.get("alloc.force.north"), 0.0);
}

}  // namespace
