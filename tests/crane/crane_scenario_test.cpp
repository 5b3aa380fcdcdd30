// The crane's example scenarios load through the scenario loader and do what they say.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "marops/config/scenario.hpp"
#include "marops/models/register.hpp"

namespace {

constexpr double pi = 3.14159265358979323846;

double value(marops::Execution& e, const std::string& name) { return e.get_real(e.system().resolve(name)); }

}  // namespace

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
