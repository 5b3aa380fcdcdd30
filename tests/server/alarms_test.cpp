// Alarms configured by scenario data: the raise/clear rule with hysteresis, and the observer on a real execution.
#include <gtest/gtest.h>

#include <cmath>

#include "alarms.hpp"
#include "marops/core/error.hpp"
#include "marops/config/scenario.hpp"
#include "marops/models/register.hpp"

namespace marops::server {
namespace {

AlarmSpec spec(AlarmSpec::Condition condition, double threshold, double hysteresis) {
  AlarmSpec s;
  s.name = "a";
  s.variables = {"msd.x"};
  s.condition = condition;
  s.threshold = threshold;
  s.hysteresis = hysteresis;
  return s;
}

TEST(Alarms, AboveRaisesPastThresholdAndClearsBelowTheHysteresisBand) {
  const AlarmSpec s = spec(AlarmSpec::Condition::above, 1.0, 0.1);
  EXPECT_FALSE(alarm_state(s, false, 1.0));  // at the threshold: not past it
  EXPECT_TRUE(alarm_state(s, false, 1.01));
  EXPECT_TRUE(alarm_state(s, true, 0.95));  // inside the band: stays raised
  EXPECT_TRUE(alarm_state(s, true, 0.9));   // at threshold - hysteresis: not yet back past it
  EXPECT_FALSE(alarm_state(s, true, 0.89));
  EXPECT_TRUE(alarm_state(s, true, std::nan("")));  // no measure: no change
  EXPECT_FALSE(alarm_state(s, false, std::nan("")));
}

TEST(Alarms, BelowIsTheMirrorImage) {
  const AlarmSpec s = spec(AlarmSpec::Condition::below, 0.999, 0.001);  // e.g. a power-limit factor below 1 - 1e-3
  EXPECT_FALSE(alarm_state(s, false, 1.0));
  EXPECT_TRUE(alarm_state(s, false, 0.5));
  EXPECT_TRUE(alarm_state(s, true, 0.9995));
  EXPECT_FALSE(alarm_state(s, true, 1.0001));
}

TEST(Alarms, VariableCountMustFitTheMeasure) {
  AlarmSpec d = spec(AlarmSpec::Condition::above, 1.0, 0.0);
  d.measure = AlarmSpec::Measure::distance;  // needs x1, y1, x2, y2
  EXPECT_THROW(AlarmMonitor({d}), Error);
}

TEST(Alarms, MonitorRaisesAndClearsOnADecayingOscillation) {
  // scenarios/examples/mass_spring_damper.json: x(0) = 1, decaying (zeta = 0.1) around 0. |x| above 0.8 with a 0.1
  // band: raised at the first step, cleared once |x| < 0.7, raised again near the next extremes (|x| there is
  // exp(-zeta wn t) > 0.8 for t < 1.1 s, i.e. the first trough near t = pi / wd = 1.58 s has |x| = 0.73: no raise).
  Scenario sc = load_scenario(std::string(MAROPS_SOURCE_DIR) + "/scenarios/examples/mass_spring_damper.json",
                              models::builtin_registry());
  AlarmSpec s = spec(AlarmSpec::Condition::above, 0.8, 0.1);
  s.measure = AlarmSpec::Measure::abs;
  s.message = "x beyond 0.8 m";
  auto monitor = std::make_shared<AlarmMonitor>(std::vector<AlarmSpec>{s});
  sc.execution->add_observer(monitor);
  sc.execution->initialize();
  std::vector<AlarmEvent> all, step;
  while (sc.execution->time() < from_seconds(10.0)) {
    sc.execution->step();
    monitor->take_events(step);
    all.insert(all.end(), step.begin(), step.end());
  }
  ASSERT_EQ(all.size(), 2u);
  EXPECT_TRUE(all[0].raised);
  EXPECT_GT(all[0].value, 0.8);
  EXPECT_EQ(all[0].message, "x beyond 0.8 m");
  EXPECT_FALSE(all[1].raised);
  EXPECT_LT(all[1].value, 0.7);
  EXPECT_GT(all[1].t, all[0].t);
}

}  // namespace
}  // namespace marops::server
