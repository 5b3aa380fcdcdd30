// Scenario-dependent checks: selections, set-point validation (operator input, type, finite, min/max), environment
// mapping; on a hand-built catalogue and on one built from a real System.
#include <gtest/gtest.h>

#include <cmath>

#include "marops/config/scenario.hpp"
#include "marops/models/register.hpp"
#include "marops/protocol/catalogue.hpp"

using namespace marops::protocol;
using marops::Causality;
using marops::VariableType;

namespace {
VariableInfo info(const std::string& name, VariableType type, bool op, std::optional<double> lo = {},
                  std::optional<double> hi = {}) {
  VariableInfo v;
  v.name = name;
  v.type = type;
  v.causality = op ? Causality::input : Causality::output;
  v.operator_input = op;
  v.min = lo;
  v.max = hi;
  return v;
}

Catalogue catalogue() {
  return Catalogue({info("crane.craneSetPoint1[1]", VariableType::real, true, -1.0, 1.0),
                    info("crane.craneSetPoint1[2]", VariableType::real, true, -1.0, 1.0),
                    info("crane.overload", VariableType::boolean, false),
                    info("dp.enable", VariableType::boolean, true),
                    info("dp.mode", VariableType::integer, true, 0.0, 3.0),
                    info("vesselModel.wave_height", VariableType::real, false, 0.0, 20.0),
                    info("vesselModel.wave_direction", VariableType::real, false)});
}

ErrorCode setpoint_error(const Catalogue& c, SetpointValue v, std::string* field = nullptr) {
  try {
    c.check_setpoint(v);
  } catch (const ProtocolError& e) {
    if (field) *field = e.field();
    return e.code();
  }
  return ErrorCode::internal;  // no error: the caller's expectation fails
}
}  // namespace

TEST(Catalogue, OperatorInputsListed) {
  const auto c = catalogue();
  EXPECT_EQ(c.operator_inputs(), (std::vector<std::string>{"crane.craneSetPoint1[1]", "crane.craneSetPoint1[2]", "dp.enable", "dp.mode"}));
  EXPECT_EQ(c.find("dp.mode"), 4);
  EXPECT_EQ(c.find("nope"), -1);
}

TEST(Catalogue, SelectionExpandsPatternsWithoutDuplicates) {
  const auto c = catalogue();
  const auto s = c.resolve_selection({"crane.craneSetPoint1[2]", "crane.*"});
  EXPECT_EQ(s, (std::vector<std::size_t>{1, 0, 2}));
  try {
    c.resolve_selection({"crane.*", "crane.craneSetPont1[1]"});
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.code(), ErrorCode::unknown_variable);
    EXPECT_EQ(e.field(), "variables/1");
    EXPECT_NE(std::string(e.what()).find("crane.craneSetPoint1[1]"), std::string::npos);  // suggestion
  }
}

TEST(Catalogue, SetpointChecks) {
  const auto c = catalogue();
  EXPECT_EQ(c.check_setpoint({"crane.craneSetPoint1[1]", 0.5, false}), 0u);
  EXPECT_EQ(c.check_setpoint({"dp.enable", 1.0, true}), 3u);
  EXPECT_EQ(c.check_setpoint({"dp.enable", 0.0, false}), 3u);
  EXPECT_EQ(c.check_setpoint({"dp.mode", 2.0, false}), 4u);
  std::string field;
  EXPECT_EQ(setpoint_error(c, {"crane.craneSetPoint1[1]", 1.5, false}, &field), ErrorCode::out_of_range);
  EXPECT_EQ(field, "values/crane.craneSetPoint1[1]");
  EXPECT_EQ(setpoint_error(c, {"crane.craneSetPoint1[1]", -1.01, false}), ErrorCode::out_of_range);
  EXPECT_EQ(setpoint_error(c, {"crane.overload", 1.0, true}), ErrorCode::not_operator_input);
  EXPECT_EQ(setpoint_error(c, {"crane.nothing", 1.0, false}), ErrorCode::unknown_variable);
  EXPECT_EQ(setpoint_error(c, {"crane.craneSetPoint1[1]", std::nan(""), false}), ErrorCode::not_finite);
  EXPECT_EQ(setpoint_error(c, {"crane.craneSetPoint1[1]", 1.0, true}), ErrorCode::wrong_type);
  EXPECT_EQ(setpoint_error(c, {"dp.mode", 1.5, false}), ErrorCode::wrong_type);
  EXPECT_EQ(setpoint_error(c, {"dp.enable", 0.5, false}), ErrorCode::wrong_type);
}

TEST(Catalogue, EnvironmentMapsFieldsToTheScenarioBindings) {
  auto c = catalogue();
  c.set_environment({{"wave_height_m", "vesselModel.wave_height"}, {"wave_direction", "vesselModel.wave_direction"}});
  EXPECT_EQ(c.environment().size(), 2u);
  Environment e;
  e.wave_height_m = 2.0;
  e.wave_direction_rad = 1.0;
  const auto a = c.environment_assignments(e);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(c.variables()[a[0].first].name, "vesselModel.wave_height");
  EXPECT_EQ(a[1].second, 1.0);
  e.wave_height_m = 25.0;  // above the variable's max
  EXPECT_THROW(c.environment_assignments(e), ProtocolError);
  Environment wind;
  wind.wind_speed_m_per_s = 10.0;
  try {
    c.environment_assignments(wind);
    FAIL();
  } catch (const ProtocolError& err) {
    EXPECT_EQ(err.code(), ErrorCode::unsupported);
    EXPECT_EQ(err.field(), "wind_speed_m_per_s");
  }
  // A binding to a variable the scenario lacks, or to a field the message does not have, is refused.
  EXPECT_THROW(c.set_environment({{"wave_height_m", "ship.wave_height"}}), ProtocolError);
  EXPECT_THROW(c.set_environment({{"wave_height", "vesselModel.wave_height"}}), ProtocolError);
  EXPECT_TRUE(Catalogue(catalogue().variables()).environment().empty());  // no bindings: no environment support
}

TEST(Catalogue, FromARealSystem) {
  const nlohmann::json doc = nlohmann::json::parse(R"({
    "name": "t", "base_step_s": 0.01,
    "components": [{"name": "msd", "type": "MassSpringDamper"}, {"name": "gen", "type": "SignalGenerator"}],
    "operator_inputs": ["msd.force", "gen.offset"]})");
  const auto scenario = marops::load_scenario_json(doc, "t.json", marops::models::builtin_registry());
  const Catalogue c(scenario.execution->system(), scenario.operator_inputs);
  EXPECT_EQ(c.operator_inputs(), (std::vector<std::string>{"msd.force", "gen.offset"}));
  const long m = c.find("msd.m");
  ASSERT_GE(m, 0);
  EXPECT_EQ(c.variables()[static_cast<std::size_t>(m)].unit, "kg");
  EXPECT_TRUE(c.variables()[static_cast<std::size_t>(m)].min.has_value());
  const long kind = c.find("gen.kind");
  ASSERT_GE(kind, 0);
  EXPECT_EQ(c.variables()[static_cast<std::size_t>(kind)].type, VariableType::integer);
  // The handle addresses the same variable in the system.
  const auto h = scenario.execution->system().resolve("msd.force");
  const auto& force = c.variables()[static_cast<std::size_t>(c.find("msd.force"))];
  EXPECT_EQ(force.handle.instance, h.instance);
  EXPECT_EQ(force.handle.reference, h.reference);
  EXPECT_EQ(setpoint_error(c, {"msd.x", 1.0, false}), ErrorCode::not_operator_input);
}

// A 60 000-character name is refused before any lookup or suggestion search: the suggester's comparison counter does
// not move, the error names the field and the limit, and its message does not echo the whole name.
TEST(Catalogue, OverlongNamesAreRefusedBeforeAnySearch) {
  const auto c = catalogue();
  const std::string huge(60000, 'z');
  const auto before = marops::suggestion_work();
  try {
    c.resolve_selection({"crane.*", huge});
    FAIL() << "an overlong pattern was accepted";
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.code(), ErrorCode::out_of_range);
    EXPECT_EQ(e.field(), "variables/1");
    EXPECT_NE(std::string(e.what()).find("256"), std::string::npos) << e.what();
    EXPECT_LT(std::string(e.what()).size(), 400u);
  }
  std::string field;
  EXPECT_EQ(setpoint_error(c, SetpointValue{huge, 1.0, false}, &field), ErrorCode::out_of_range);
  EXPECT_EQ(field, "values");
  const auto after = marops::suggestion_work();
  EXPECT_EQ(after.comparisons, before.comparisons);
  EXPECT_EQ(after.cells, before.cells);
  // A name at the limit is looked up (and searched) as before.
  EXPECT_EQ(setpoint_error(c, SetpointValue{std::string(256, 'z'), 1.0, false}), ErrorCode::unknown_variable);
}

namespace {
std::string message_of(const Catalogue& c, SetpointValue v) {
  try {
    c.check_setpoint(v);
  } catch (const ProtocolError& e) {
    return std::string(to_string(e.code())) + ": " + e.what();
  }
  return "accepted";
}
std::string environment_message(const Catalogue& c, const Environment& e) {
  try {
    c.environment_assignments(e);
  } catch (const ProtocolError& x) {
    return std::string(to_string(x.code())) + ": " + x.what();
  }
  return "accepted";
}
}  // namespace

// Every operator input and every environment variable of the shipped scenarios declares min and max (booleans
// are 0/1 by type); integers that choose declare their choices.
TEST(Catalogue, ShippedScenariosDeclareTheRangeOfEveryOperatorInput) {
  const std::string root = std::string(MAROPS_SOURCE_DIR) + "/scenarios/";
  for (const char* file : {"gunnerus_crane.json", "gunnerus_dp.json", "examples/crane_slew.json",
                           "examples/crane_heave_compensation.json", "examples/mass_spring_damper.json",
                           "examples/vessel_beam_sea.json", "examples/two_seas.json"}) {
    const auto scenario = marops::load_scenario(root + file, marops::models::builtin_registry());
    const Catalogue c(scenario.execution->system(), scenario.operator_inputs, scenario.environment);
    std::vector<std::string> names = c.operator_inputs();
    for (const auto& b : c.environment()) names.push_back(b.variable);
    EXPECT_FALSE(names.empty()) << file;
    for (const auto& name : names) {
      const VariableInfo& v = c.variables()[static_cast<std::size_t>(c.find(name))];
      if (v.type == VariableType::boolean) continue;
      ASSERT_TRUE(v.min && v.max) << file << ": " << name << " declares no range";
      EXPECT_TRUE(std::isfinite(*v.min) && std::isfinite(*v.max) && *v.min < *v.max) << file << ": " << name;
      if (v.type == VariableType::integer && name.find("wave_spectrum") != std::string::npos) {
        EXPECT_EQ(v.choices.size(), 8u) << name;  // 0..7
      }
      if (v.type == VariableType::integer && name.find("wave2_spectrum") != std::string::npos) {
        EXPECT_EQ(v.choices.size(), 6u) << name;  // 0..6 but 5 (a measured record is system 1's)
      }
    }
  }
}

// The two_seas example binds the second wave system's fields (merged into the base's seven): an environment message
// sets vesselModel.wave2_* within their declared ranges.
TEST(Catalogue, TwoSeasBindsTheSecondWaveSystem) {
  const auto scenario = marops::load_scenario(std::string(MAROPS_SOURCE_DIR) + "/scenarios/examples/two_seas.json",
                                              marops::models::builtin_registry());
  const Catalogue c(scenario.execution->system(), scenario.operator_inputs, scenario.environment);
  EXPECT_EQ(c.environment().size(), 10u);
  Environment e;
  e.wave2_height_m = 0.8;
  e.wave2_direction_rad = 1.0;
  const auto assignments = c.environment_assignments(e);
  ASSERT_EQ(assignments.size(), 2u);
  EXPECT_EQ(c.variables()[assignments[0].first].name, "vesselModel.wave2_height");
  EXPECT_EQ(c.variables()[assignments[1].first].name, "vesselModel.wave2_direction");
  Environment too_high;
  too_high.wave2_height_m = 31.0;
  EXPECT_EQ(environment_message(c, too_high).rfind("out_of_range", 0), 0u);
}

// The crane's set-point ranges are its own speed-limit parameters, read from the loaded scenario (so a parameter
// set with other limits gives other ranges); refusals name the field, the value, min and max; the vessel's
// environment inputs refuse what would fail the run (wave_height 1e308, wave_spectrum 1e300).
TEST(Catalogue, RangesComeFromTheModelAndRefuseWhatWouldFailTheRun) {
  const auto scenario = marops::load_scenario(std::string(MAROPS_SOURCE_DIR) + "/scenarios/gunnerus_crane.json",
                                              marops::models::builtin_registry());
  const auto& system = scenario.execution->system();
  const Catalogue c(system, scenario.operator_inputs, scenario.environment);
  const auto parameter = [&](const std::string& name) { return scenario.execution->get_real(system.resolve(name)); };
  const auto& slew = c.variables()[static_cast<std::size_t>(c.find("crane.craneSetPoint1[1]"))];
  EXPECT_EQ(slew.unit, "rad/s");
  EXPECT_EQ(*slew.max, parameter("crane.slew_speed_max"));
  EXPECT_EQ(*slew.min, -parameter("crane.slew_speed_max"));
  for (int k = 1; k <= 3; ++k) {
    const auto& cyl = c.variables()[static_cast<std::size_t>(c.find("crane.craneSetPoint1[" + std::to_string(k + 1) + "]"))];
    EXPECT_EQ(cyl.unit, "m/s");
    EXPECT_EQ(*cyl.max, parameter("crane.cylinder_speed_max[" + std::to_string(k) + "]"));
  }
  const auto& winch = c.variables()[static_cast<std::size_t>(c.find("crane.winchSetPoint"))];
  EXPECT_EQ(*winch.max, parameter("crane.winch_speed_max"));

  const std::string three = message_of(c, {"crane.craneSetPoint1[1]", 3.0, false});
  EXPECT_EQ(three, "out_of_range: crane.craneSetPoint1[1] = 3 is outside its range [-0.2, 0.2] rad/s");
  EXPECT_EQ(message_of(c, {"crane.craneSetPoint1[1]", 1e308, false}).rfind("out_of_range", 0), 0u);
  EXPECT_EQ(message_of(c, {"crane.craneSetPoint1[1]", 0.2, false}), "accepted");
  EXPECT_EQ(message_of(c, {"vesselModel.wave_spectrum", 1e300, false}).rfind("out_of_range", 0), 0u);
  const std::string eight = message_of(c, {"vesselModel.wave_spectrum", 8.0, false});
  EXPECT_NE(eight.find("[0, 7]"), std::string::npos) << eight;
  EXPECT_EQ(message_of(c, {"vesselModel.wave_spectrum", 2.0, false}), "accepted");
  EXPECT_EQ(message_of(c, {"vesselModel.wave_height", 1e308, false}).rfind("out_of_range", 0), 0u);

  Environment e;
  e.wave_height_m = 1e308;
  e.wind_speed_m_per_s = 5.0;
  const std::string huge = environment_message(c, e);
  EXPECT_EQ(huge, "out_of_range: 'wave_height_m' = 1e+308 is outside the range [0, 30] m of vesselModel.wave_height");
  Environment ok;
  ok.wave_height_m = 3.0;
  EXPECT_EQ(c.environment_assignments(ok).size(), 1u);
  // The catalogue shows the choices of an enumeration with their names.
  const auto json = c.variables_json();
  bool found = false;
  for (const auto& v : json) {
    if (v["name"] != "vesselModel.wave_spectrum") continue;
    found = true;
    EXPECT_EQ(v["choices"][1]["name"], "jonswap");
    EXPECT_EQ(v["choices"][1]["value"], 1);
  }
  EXPECT_TRUE(found);
}
