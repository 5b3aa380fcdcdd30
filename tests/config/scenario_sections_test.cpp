// The scenario sections that name variables of the assembled system: the environment map and alarms. Parsing,
// validation messages (file, JSON path, value, close names) and how "extends" merges them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "marops/config/scenario.hpp"
#include "marops/core/error.hpp"
#include "marops/models/register.hpp"
#include "scenario_fixture.hpp"

namespace marops {

namespace fs = std::filesystem;

namespace {

class Sections : public test_support::ScenarioFixture {
 protected:
  Sections() : ScenarioFixture("sections_test") {}
  // A scenario of a mass-spring-damper and a signal generator with the given extra top-level keys.
  std::string scenario(const std::string& name, const std::string& extra) {
    return write(name, R"({"name": "t", "base_step_s": 0.01, "duration_s": 1,
      "components": [{"name": "msd", "type": "MassSpringDamper"}, {"name": "gen", "type": "SignalGenerator"}])" +
                           (extra.empty() ? "" : ", " + extra) + "}");
  }
};

const char* roll_alarm = R"({"name": "big_x", "variables": ["msd.x"], "measure": "abs", "condition": "above",
  "threshold": 0.5, "hysteresis": 0.05, "unit": "m", "message": "x beyond 0.5 m"})";

TEST_F(Sections, EnvironmentMapsFieldsToInputs) {
  const Scenario s = load_scenario(
      scenario("ok.json", R"("environment": {"wind_speed_m_per_s": "msd.force", "wave_height_m": "gen.offset"})"),
      models::builtin_registry());
  ASSERT_EQ(s.environment.size(), 2u);
  // nlohmann::json keeps object keys sorted.
  EXPECT_EQ(s.environment[0].field, "wave_height_m");
  EXPECT_EQ(s.environment[0].variable, "gen.offset");
  EXPECT_EQ(s.environment[1].field, "wind_speed_m_per_s");
  EXPECT_EQ(s.environment[1].variable, "msd.force");
}

TEST_F(Sections, EnvironmentErrorsNameFileFieldAndCloseNames) {
  std::string p = scenario("a.json", R"("environment": {"wave_height_m": "msd.forse"})");
  EXPECT_EQ(error_of(p), p + ": /environment/wave_height_m: unknown variable 'forse' in instance 'msd' (MassSpringDamper)"
                             " (did you mean: force?)");
  p = scenario("b.json", R"("environment": {"wave_height_m": "msd.x"})");
  EXPECT_EQ(error_of(p), p + ": /environment/wave_height_m: 'msd.x' is output, expected an input");
  p = scenario("c.json", R"("environment": {"wave_height_m": 2.5})");
  EXPECT_EQ(error_of(p), p + ": /environment/wave_height_m: expected a variable name (instance.variable), got number 2.5");
  p = scenario("d.json", R"("connections": [{"from": "gen.y", "to": "msd.force"}],
                            "environment": {"wind_speed_m_per_s": "msd.force"})");
  EXPECT_EQ(error_of(p),
            p + ": /environment/wind_speed_m_per_s: 'msd.force' is driven by a connection; the environment cannot set it");
  p = scenario("e.json", R"("environment": ["msd.force"])");
  EXPECT_EQ(error_of(p), p + ": /environment: expected an object, got an array");
}

TEST_F(Sections, AlarmsAreParsedWithDefaults) {
  const Scenario s = load_scenario(
      scenario("ok.json", std::string(R"("alarms": [)") + roll_alarm + R"(,
        {"name": "far", "variables": ["msd.x", "msd.v", "gen.y", "gen.offset"], "measure": "distance",
         "threshold": 2, "unit": "m", "message": "far"},
        {"name": "low", "variables": ["msd.v"], "condition": "below", "threshold": -1, "unit": "m/s", "message": "slow"}])"),
      models::builtin_registry());
  ASSERT_EQ(s.alarms.size(), 3u);
  const AlarmSpec& a = s.alarms[0];
  EXPECT_EQ(a.name, "big_x");
  EXPECT_EQ(a.variables, std::vector<std::string>{"msd.x"});
  EXPECT_EQ(a.measure, AlarmSpec::Measure::abs);
  EXPECT_EQ(a.condition, AlarmSpec::Condition::above);
  EXPECT_EQ(a.threshold, 0.5);
  EXPECT_EQ(a.hysteresis, 0.05);
  EXPECT_EQ(a.unit, "m");
  EXPECT_EQ(a.message, "x beyond 0.5 m");
  EXPECT_EQ(s.alarms[1].measure, AlarmSpec::Measure::distance);
  EXPECT_EQ(s.alarms[1].condition, AlarmSpec::Condition::above);  // the default
  EXPECT_EQ(s.alarms[1].hysteresis, 0.0);                         // the default
  EXPECT_EQ(s.alarms[1].variables.size(), 4u);
  EXPECT_EQ(s.alarms[2].measure, AlarmSpec::Measure::value);  // the default
  EXPECT_EQ(s.alarms[2].condition, AlarmSpec::Condition::below);
}

TEST_F(Sections, AlarmErrorsNameFilePathAndValue) {
  const auto with = [&](const std::string& name, const std::string& alarm) {
    return scenario(name, "\"alarms\": [" + alarm + "]");
  };
  std::string p = with("a.json", R"({"name": "x", "variables": ["msd.xx"], "threshold": 1, "unit": "m", "message": "m"})");
  EXPECT_EQ(error_of(p), p + ": /alarms/0/variables/0: unknown variable 'xx' in instance 'msd' (MassSpringDamper)"
                             " (did you mean: x0, x, m?)");
  p = with("b.json", R"({"name": "x", "variables": ["msd.x"], "measure": "distance", "threshold": 1, "unit": "m", "message": "m"})");
  EXPECT_EQ(error_of(p), p + ": /alarms/0/variables: expected 4 variables (x1, y1, x2, y2) for measure \"distance\", got 1");
  p = with("c.json", R"({"name": "x", "variables": ["msd.x"], "measure": "rms", "threshold": 1, "unit": "m", "message": "m"})");
  EXPECT_EQ(error_of(p), p + ": /alarms/0/measure: expected \"value\", \"abs\" or \"distance\", got string \"rms\"");
  p = with("d.json", R"({"name": "x", "variables": ["msd.x"], "threshold": 1, "hysteresis": -0.1, "unit": "m", "message": "m"})");
  EXPECT_EQ(error_of(p), p + ": /alarms/0/hysteresis: expected a number >= 0, got number -0.1");
  p = with("e.json", R"({"name": "x", "variables": ["msd.x"], "treshold": 1, "unit": "m", "message": "m"})");
  EXPECT_EQ(error_of(p), p + ": /alarms/0/treshold: unknown key \"treshold\" (did you mean: threshold?)");
  p = with("f.json", R"({"name": "x", "variables": ["msd.x"], "unit": "m", "message": "m"})");
  EXPECT_EQ(error_of(p), p + ": /alarms/0: missing required key \"threshold\"");
  p = with("g.json", std::string(roll_alarm) + ", " + roll_alarm);
  EXPECT_EQ(error_of(p), p + ": /alarms/1/name: alarm 'big_x' is defined twice");
  p = with("h.json", R"({"name": "x", "variables": ["msd.x"], "condition": "over", "threshold": 1, "unit": "m", "message": "m"})");
  EXPECT_EQ(error_of(p), p + ": /alarms/0/condition: expected \"above\" or \"below\", got string \"over\"");
}

TEST_F(Sections, ExtendsMergesEnvironmentByFieldAndAlarmsByName) {
  scenario("base.json", std::string(R"("environment": {"wave_height_m": "gen.offset", "wind_speed_m_per_s": "msd.force"},
    "alarms": [)") + roll_alarm + R"(, {"name": "fast", "variables": ["msd.v"], "threshold": 3, "unit": "m/s", "message": "fast"}])");
  const std::string child = write("child.json", R"({"extends": "base.json", "name": "child",
    "environment": {"wave_height_m": "msd.force", "current_speed_m_per_s": "gen.offset"},
    "alarms": [{"name": "big_x", "variables": ["msd.x"], "threshold": 0.8, "unit": "m", "message": "x beyond 0.8 m"},
               {"name": "deep", "variables": ["msd.a"], "threshold": 10, "unit": "m/s2", "message": "hard"}]})");
  const Scenario s = load_scenario(child, models::builtin_registry());
  ASSERT_EQ(s.environment.size(), 3u);
  EXPECT_EQ(s.environment[0].field, "current_speed_m_per_s");  // added by the child
  EXPECT_EQ(s.environment[0].variable, "gen.offset");
  EXPECT_EQ(s.environment[1].field, "wave_height_m");  // replaced by the child
  EXPECT_EQ(s.environment[1].variable, "msd.force");
  EXPECT_EQ(s.environment[2].field, "wind_speed_m_per_s");  // kept from the base
  EXPECT_EQ(s.environment[2].variable, "msd.force");
  ASSERT_EQ(s.alarms.size(), 3u);
  EXPECT_EQ(s.alarms[0].name, "big_x");  // replaced in place, as a whole
  EXPECT_EQ(s.alarms[0].threshold, 0.8);
  EXPECT_EQ(s.alarms[0].measure, AlarmSpec::Measure::value);
  EXPECT_EQ(s.alarms[1].name, "fast");  // kept from the base
  EXPECT_EQ(s.alarms[2].name, "deep");  // appended
}

TEST(GunnerusSections, ScenariosDeclareTodaysEnvironmentAndAlarms) {
  const std::string dir = std::string(MAROPS_SOURCE_DIR) + "/scenarios/";
  const Scenario dp = load_scenario(dir + "gunnerus_dp.json", models::builtin_registry());
  const Scenario crane = load_scenario(dir + "gunnerus_crane.json", models::builtin_registry());
  for (const Scenario* s : {&dp, &crane}) {
    ASSERT_EQ(s->environment.size(), 7u) << s->name;
    for (const auto& b : s->environment) EXPECT_EQ(b.variable.rfind("vesselModel.", 0), 0u) << b.field;
  }
  std::vector<std::string> names;
  for (const auto& a : crane.alarms) names.push_back(a.name);
  EXPECT_EQ(names, (std::vector<std::string>{"roll_limit", "dp_drift", "power_limit", "overload"}));
  EXPECT_EQ(dp.alarms.size(), 3u);  // no crane: no overload alarm
  // The limits the server had built in: roll 5 deg, DP drift 2 m, thrust factor below 1 - 1e-3, overload flag set.
  EXPECT_DOUBLE_EQ(crane.alarms[0].threshold, 5.0 * M_PI / 180.0);
  EXPECT_EQ(crane.alarms[0].measure, AlarmSpec::Measure::abs);
  EXPECT_EQ(crane.alarms[1].threshold, 2.0);
  EXPECT_EQ(crane.alarms[1].measure, AlarmSpec::Measure::distance);
  EXPECT_DOUBLE_EQ(crane.alarms[2].threshold, 1.0 - 1e-3);
  EXPECT_EQ(crane.alarms[2].condition, AlarmSpec::Condition::below);
  EXPECT_EQ(crane.alarms[3].variables, std::vector<std::string>{"crane.overload"});
  EXPECT_EQ(crane.alarms[3].threshold, 0.5);
}

}  // namespace

}  // namespace marops
