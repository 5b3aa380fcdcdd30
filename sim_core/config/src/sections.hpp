#pragma once
// The scenario sections that name variables of the assembled system: operator inputs, the environment map and
// alarms (docs/scenarios.md). Each name is checked against the system; unknown names list the close valid ones.
#include <string>
#include <vector>

#include "marops/config/json_reader.hpp"
#include "marops/core/scenario_sections.hpp"
#include "marops/core/system.hpp"

namespace marops::config {

// Whether a variable can be set from outside while the system runs: an input no connection drives, or a tunable
// parameter.
enum class Settability { settable, not_an_input, driven_by_connection };
Settability settability(const System& system, const VariableHandle& handle);

// "operator_inputs": patterns of inputs an operator may set.
std::vector<std::string> parse_operator_inputs(const JsonReader& section, const System& system);
// "environment": field name -> variable.
std::vector<EnvironmentBinding> parse_environment(const JsonReader& section, const System& system);
// "alarms": an array of alarm objects.
std::vector<AlarmSpec> parse_alarms(const JsonReader& section, const System& system);

}  // namespace marops::config
