// The crane's example scenarios load through the scenario loader and do what they say.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "crane_harness.hpp"
#include "marops/config/scenario.hpp"
#include "marops/core/math/constants.hpp"
#include "marops/models/register.hpp"

using crane_test::value;
using marops::math::pi;

TEST(CraneScenario, SlewExampleTurnsThirtyDegreesAndExtends) {
  auto s = marops::load_scenario(std::string(MAROPS_SOURCE_DIR) + "/scenarios/examples/crane_slew.json",
                                 marops::models::builtin_registry());
  auto& e = *s.execution;
  e.initialize();
  const double start = value(e, "crane.slewAngle");
  e.run_until(marops::from_seconds(66.0));
  // 60 s at 0.5 deg/s less the lag of the slew drive (omega tau = 0.1 deg).
  EXPECT_NEAR((value(e, "crane.slewAngle") - start) * 180.0 / pi, 30.0, 0.15);
  e.run_until(s.duration);
  EXPECT_NEAR(value(e, "crane.state[4]"), 1.5 + 0.2 * 22.0, 0.05);  // telescope out 22 s at 0.2 m/s, less lag
  EXPECT_NEAR(value(e, "crane.wireLength"), 3.0 + 0.5 * 10.0, 0.05);
  EXPECT_GT(value(e, "crane.outreach"), 5.0);
  EXPECT_FALSE(e.failed());
}

TEST(CraneScenario, HeaveCompensationExampleCancelsThePayloadHeave) {
  auto s = marops::load_scenario(std::string(MAROPS_SOURCE_DIR) + "/scenarios/examples/crane_heave_compensation.json",
                                 marops::models::builtin_registry());
  auto& e = *s.execution;
  e.initialize();
  auto range_over = [&](double until) {
    double lo = 1e9, hi = -1e9;
    while (marops::to_seconds(e.time()) < until) {
      e.step();
      const double d = value(e, "crane.loadPosition[3]");
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    return hi - lo;
  };
  range_over(20.0);
  const double off = range_over(60.0);
  range_over(80.0);
  const double on = range_over(120.0);
  ASSERT_GT(off, 0.8);  // 2 x 0.5 m heave
  // AHC on: the 80 % reduction asked for by the issue (the winch lag leaves ~5 %).
  EXPECT_LT(on, 0.2 * off) << "off " << off << " on " << on;
}

namespace {

struct CraneSolverLoad {
  double steps_per_macro = 0.0;
  double failures_per_macro = 0.0;
};

// The crane's CVODE in the full ship chain of gunnerus_crane.json (vessel in 100 wave components, DP on at 50 s, the
// crane taking the ship's motion and loading it): internal steps and error-test failures per macro step over the
// first `duration_s` (the counters are deterministic, so this is not a timing test).
CraneSolverLoad coupled_crane_solver_load(double duration_s, const std::string& extrapolation_order,
                                          const std::string& scenario = "gunnerus_crane.json") {
  marops::ScenarioOverrides overrides;
  overrides.duration_s = duration_s;
  overrides.sets.emplace_back("crane.ship_motion_extrapolation", extrapolation_order, "test");
  auto s = marops::load_scenario(std::string(MAROPS_SOURCE_DIR) + "/scenarios/" + scenario,
                                 marops::models::builtin_registry(), overrides);
  auto& e = *s.execution;
  e.initialize();
  e.run_until(s.start_time + s.duration);
  EXPECT_FALSE(e.failed()) << e.failure_message();
  const auto& crane = e.system().component(e.system().resolve("crane.wireTension").instance);
  const auto statistics = crane.statistics();
  const double macro = static_cast<double>(e.step_count());
  return {marops::statistic(statistics, "steps") / macro, marops::statistic(statistics, "error_test_failures") / macro};
}

}  // namespace

// Issue 12's bound: in the coupled system the crane's CVODE takes under 1.5 internal steps and under 0.1 error-test
// failures per macro step. A discontinuous payload right-hand side (the tip acceleration jumping at each macro-step
// boundary) makes Adams fail its error test at about every second boundary: 2.2 steps and 0.58 failures per macro
// step were measured with the second-order ship-motion extrapolation, whose acceleration jumps by h times the hull's
// jerk; the third-order one (the default) jumps by O(h^2) (docs/models/crane.md "Motion transfer"). 120 s take in
// DP switching on at 50 s and the payload's start transient.
TEST(CraneScenario, CoupledCraneSolverStaysUnderIssue12StepAndFailureBounds) {
  const CraneSolverLoad third = coupled_crane_solver_load(120.0, "3");
  EXPECT_LT(third.steps_per_macro, 1.5);
  EXPECT_LT(third.failures_per_macro, 0.1);
  // The same bound is not met with the boundary jump of the second-order extrapolation: the test sees the jump.
  const CraneSolverLoad second = coupled_crane_solver_load(120.0, "2");
  EXPECT_GT(second.failures_per_macro, 0.1) << "steps " << second.steps_per_macro;
  EXPECT_GT(second.failures_per_macro, 5.0 * third.failures_per_macro);
}

// The same bounds in the trial's day (scenarios/examples/two_seas.json: two spread seas, boom out to starboard). The
// wave-frequency yaw there renews the vessel's RAO look-up about twice a second; before the look-up carried its
// heading derivatives, every renewal made the wave load jump (docs/models/vessel.md, "First-order wave forces") and
// the payload's Adams method failed its error test there: 1.75 internal steps and 0.124 failures per macro step over
// 600 s. Measured now: 1.01 and 0.001.
TEST(CraneScenario, CoupledCraneSolverStaysUnderIssue12BoundsInTwoSpreadSeas) {
  const CraneSolverLoad load = coupled_crane_solver_load(120.0, "3", "examples/two_seas.json");
  EXPECT_LT(load.steps_per_macro, 1.5);
  EXPECT_LT(load.failures_per_macro, 0.1);
  std::printf("two_seas: %.4f internal steps, %.5f error-test failures per macro step\n", load.steps_per_macro,
              load.failures_per_macro);
}
