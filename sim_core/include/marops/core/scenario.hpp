#pragma once
// Scenario files (JSON; the format is documented in docs/scenarios.md): name, base step, duration, seed, components
// (instance name, type, parameter sets and parameters, step size, integrator), connections, events, recording and
// operator inputs. A component's "parameter_set" names a JSON file (relative to the scenario) whose values the
// component's "parameters" override. Errors name the file, the JSON path and what was expected:
//   scenarios/x.json: /components/2/parameters/m: expected a number, got "heavy"
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "marops/core/execution.hpp"
#include "marops/core/registry.hpp"
#include "marops/core/scenario_sections.hpp"

namespace marops {

struct ScenarioOverrides {
  std::optional<double> duration_s;
  std::optional<double> base_step_s;
  std::optional<std::uint64_t> seed;
  std::vector<std::pair<std::string, std::string>> sets;  // "instance.variable" = value text, before initialization
  std::vector<std::string> record;                        // replaces the scenario's recording variables when given
};

struct Scenario {
  std::string file;          // path as given
  std::string name;
  std::string description;
  nlohmann::json resolved;   // the scenario with parameter sets merged and overrides applied
  time_ns base_step = 0;
  time_ns start_time = 0;
  time_ns duration = 0;
  std::uint64_t seed = 0;
  double tolerance = 1e-6;
  std::vector<std::string> record_patterns;
  int record_decimation = 1;
  std::vector<std::string> operator_inputs;  // patterns of inputs an operator may set (server)
  std::vector<EnvironmentBinding> environment;
  std::vector<AlarmSpec> alarms;
  std::unique_ptr<Execution> execution;      // set up, parameters applied, events added; not yet initialized
};

// Loads, validates and assembles. Throws Error(config) with file and JSON path, Error(io) when a file is unreadable.
Scenario load_scenario(const std::string& path, const ComponentRegistry& registry,
                       const ScenarioOverrides& overrides = {});
// The same from an already parsed document (file is used for messages and relative paths).
Scenario load_scenario_json(const nlohmann::json& document, const std::string& file,
                            const ComponentRegistry& registry, const ScenarioOverrides& overrides = {});

// Reads a scenario file and resolves "extends" (docs/scenarios.md): the returned document stands alone and can be
// edited and passed to load_scenario_json with the same file name. Throws like load_scenario.
nlohmann::json read_scenario_document(const std::string& path);

// Parses a value text for a variable of the given type ("1.5", "true", "3", "text"). Throws Error(config).
double parse_value_text(const std::string& text, VariableType type, const std::string& what);

}  // namespace marops
