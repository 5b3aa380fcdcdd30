// The ship motion over a macro step as the crane sees it: the third-order extrapolation (ship_motion_extrapolation)
// against the second-order one, the fitted tip motion against the exact derivative, and what either does to the
// payload's CVODE (docs/models/crane.md, "Motion transfer").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "crane_harness.hpp"

using crane_test::Harness;
using crane_test::make_crane;

namespace {

double statistic(Harness& h, const std::string& name) {
  const auto statistics = h.component().statistics();
  EXPECT_TRUE(std::any_of(statistics.begin(), statistics.end(), [&](const auto& s) { return s.first == name; }))
      << "no statistic " << name;
  return marops::statistic(statistics, name);
}

// A roll that is a cubic in time: phi = r0 + r1 t + r2 t^2 + r3 t^3 (0.05 rad after 2 s).
struct CubicRoll {
  double r0 = 0.01, r1 = 0.01, r2 = 0.004, r3 = 0.002;
  double angle(double t) const { return r0 + t * (r1 + t * (r2 + t * r3)); }
  double rate(double t) const { return r1 + t * (2 * r2 + 3 * r3 * t); }
  double acceleration(double t) const { return 2 * r2 + 6 * r3 * t; }
};

struct TipErrors {
  double position = 0.0, velocity = 0.0;
};

// Largest error of the tip's NED position and velocity at the step ends over 2 s of the cubic roll, against the exact
// rotation of the lever: p = R_x(phi) r, v = phi' e_x x p (no translation; pitch and yaw 0).
TipErrors cubic_roll_errors(int order) {
  Harness h(make_crane(), 1e-6);
  h.set("ship_motion_extrapolation", order);
  const CubicRoll roll;
  auto apply = [&](double t) {
    h.set("shipMotionRoll", roll.angle(t));
    h.set("shipMotionRollSpeed", roll.rate(t));
    h.set("shipMotionRollAcceleration", roll.acceleration(t));
  };
  apply(0.0);
  h.initialize();
  TipErrors e;
  for (int i = 0; i < 200; ++i) {
    apply(h.time_s());
    h.step();
    const double t = h.time_s();
    const Eigen::Vector3d ship(h.get("tipPositionShipFrame[1]"), h.get("tipPositionShipFrame[2]"),
                               h.get("tipPositionShipFrame[3]"));
    const Eigen::Vector3d lever(ship.x() - 15.56, ship.y() - 0.0, -(ship.z() - 2.79));  // body axes from the CG
    const Eigen::Vector3d p = Eigen::AngleAxisd(roll.angle(t), Eigen::Vector3d::UnitX()) * lever;
    const Eigen::Vector3d v = roll.rate(t) * Eigen::Vector3d::UnitX().cross(p);
    const Eigen::Vector3d tip(h.get("tipPosition[1]"), h.get("tipPosition[2]"), h.get("tipPosition[3]"));
    const Eigen::Vector3d tip_v(h.get("tipVelocity[1]"), h.get("tipVelocity[2]"), h.get("tipVelocity[3]"));
    if (i > 0) {  // the first step has no previous acceleration: second order
      e.position = std::max(e.position, (tip - p).norm());
      e.velocity = std::max(e.velocity, (tip_v - v).norm());
    }
  }
  return e;
}

}  // namespace

TEST(CraneShipMotion, ThirdOrderExtrapolationFollowsACubicRollExactly) {
  // The lever is about 10 m. Second order misses r3 h^3 of the angle over a step (2e-9 rad: 2e-8 m at the tip) and
  // 3 r3 h^2 of the rate (6e-7 rad/s: 6e-6 m/s). Third order takes the jerk 6 r3 from two acceleration samples, exact
  // for a cubic, so what is left is rounding and the fit of the lever's motion (degree 4 in tau; the rotation of
  // a cubic angle has fifth derivatives of order |r| phi'^5 ~ 1e-10 m/s^5 here: far below rounding).
  const TipErrors second = cubic_roll_errors(2);
  const TipErrors third = cubic_roll_errors(3);
  EXPECT_GT(second.position, 5e-9);
  EXPECT_LT(second.position, 5e-8);
  EXPECT_GT(second.velocity, 1e-6);
  EXPECT_LT(third.position, 1e-11);
  EXPECT_LT(third.velocity, 1e-10);
}

namespace {

struct WaveRun {
  std::vector<double> tension;        // at every 0.01 s
  double steps_per_macro = 0.0, failures_per_macro = 0.0;
};

// The crane on a hull heaving and rolling at wave frequencies (as gunnerus_crane's vessel in its sea), 60 s, base
// step step_s, CVODE Adams at the scenario default tolerance 1e-6. The ship's accelerations are given exactly.
WaveRun wave_run(int order, double step_s) {
  Harness h(make_crane(), 1e-6, step_s);
  h.set("ship_motion_extrapolation", order);
  h.set("wire_initial_length", 6.0);
  const double heave = 0.3, wh = 0.9, roll = 0.02, wr = 1.1, pitch = 0.01, wp = 0.8;
  auto apply = [&](double t) {
    h.set("shipMotionDown", heave * std::sin(wh * t));
    h.set("shipMotionDownSpeed", heave * wh * std::cos(wh * t));
    h.set("shipMotionHeaveAcceleration", -heave * wh * wh * std::sin(wh * t));
    h.set("shipMotionRoll", roll * std::sin(wr * t));
    h.set("shipMotionRollSpeed", roll * wr * std::cos(wr * t));
    h.set("shipMotionRollAcceleration", -roll * wr * wr * std::sin(wr * t));
    h.set("shipMotionPitch", pitch * std::cos(wp * t));
    h.set("shipMotionPitchSpeed", -pitch * wp * std::sin(wp * t));
    h.set("shipMotionPitchAcceleration", -pitch * wp * wp * std::cos(wp * t));
  };
  apply(0.0);
  h.initialize();
  WaveRun r;
  const int per_record = static_cast<int>(std::lround(0.01 / step_s));
  const int n = static_cast<int>(std::lround(60.0 / step_s));
  double steps0 = 0.0, failures0 = 0.0;
  for (int i = 1; i <= n; ++i) {
    apply(h.time_s());
    h.step();
    if (i == n / 6) {  // after the start transient (10 s)
      steps0 = statistic(h, "steps");
      failures0 = statistic(h, "error_test_failures");
    }
    if (i % per_record == 0) r.tension.push_back(h.get("wireTension"));
  }
  const double macro = n - n / 6;
  r.steps_per_macro = (statistic(h, "steps") - steps0) / macro;
  r.failures_per_macro = (statistic(h, "error_test_failures") - failures0) / macro;
  return r;
}

double worst_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (std::size_t i = 1000; i < std::min(a.size(), b.size()); ++i) worst = std::max(worst, std::fabs(a[i] - b[i]));
  return worst;
}

}  // namespace

TEST(CraneShipMotion, ThirdOrderKeepsCvodeToOneStepPerMacroStepAndTheTensionCloserToTheFineStep) {
  // Second order: the tip acceleration jumps by about h times the jerk at every boundary (here 0.3 m * 0.9^3 rad^3/s^3
  // * 0.01 s = 2 mm/s^2 and the roll's lever part); third order: the jump is O(h^2). On this smooth prescribed motion
  // CVODE passes its error test either way (in the coupled scenario, where the hull's accelerations also change with
  // the crane's and thrusters' forces every step, second order failed it at 0.53 per macro step and third order at
  // 0.014: docs/models/crane.md); what this test pins is one step per macro step and the tension's accuracy. The reference is the same run at a 1 ms base step, where the extrapolation error is 1000 (second
  // order) or 10^4 (third) times smaller; the tension's deviation from it must shrink with the higher order.
  const WaveRun second = wave_run(2, 0.01);
  const WaveRun third = wave_run(3, 0.01);
  const WaveRun reference = wave_run(3, 0.001);
  EXPECT_LT(third.steps_per_macro, 1.5);
  EXPECT_LT(third.failures_per_macro, 0.1);
  EXPECT_LE(third.failures_per_macro, second.failures_per_macro);
  const double e2 = worst_difference(second.tension, reference.tension);
  const double e3 = worst_difference(third.tension, reference.tension);
  EXPECT_LT(e3, 0.5 * e2);
  std::printf("steps/macro %.3f -> %.3f, failures/macro %.4f -> %.4f, tension vs 1 ms: %.4f N -> %.4f N\n",
              second.steps_per_macro, third.steps_per_macro, second.failures_per_macro, third.failures_per_macro, e2,
              e3);
}
