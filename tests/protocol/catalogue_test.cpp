// Scenario-dependent checks: selections, set-point validation (operator input, type, finite, min/max), environment
// mapping; on a hand-built catalogue and on one built from a real System.
#include <gtest/gtest.h>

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
