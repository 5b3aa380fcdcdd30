#pragma once
// Scenario files (JSON; the format is documented in docs/scenarios.md): name, base step, duration, seed, components
// (instance name, type, parameter sets and parameters, step size, integrator), connections, events, recording,
// operator inputs, the environment map, alarms and the scene (the hull to draw). A component's "parameter_set" names
// a JSON file (relative to the scenario) whose values the component's "parameters" override; "extends" starts from
// another scenario. Errors name the file, the JSON path and what was expected:
//   scenarios/x.json: /components/2/parameters/m: expected a number, got string "heavy"
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "marops/core/scenario_sections.hpp"
#include "marops/core/execution.hpp"
#include "marops/core/registry.hpp"

namespace marops {

// One value given from outside the scenario file for a parameter or input, applied before initialization.
struct ValueOverride {
  ValueOverride(std::string variable_, std::string text_, std::string origin_ = {})
      : variable(std::move(variable_)), text(std::move(text_)), origin(std::move(origin_)) {}
  std::string variable;  // "instance.variable"
  std::string text;      // value text: "1.5", "true", "3", or a string variable's text
  std::string origin;    // where it came from, the prefix of its errors (default: the variable name)
};

struct ScenarioOverrides {
  std::optional<double> duration_s;
  std::optional<double> base_step_s;
  std::optional<std::uint64_t> seed;
  std::vector<ValueOverride> sets;  // applied in order, after the file's parameters
  std::vector<std::string> record;  // replaces the scenario's recording variables when given
  // FMU components that name no "isolation" run in a child process (marops serve) rather than in this one.
  bool isolate_fmus = false;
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
  std::vector<std::string> operator_inputs;       // patterns of inputs an operator may set
  std::vector<EnvironmentBinding> environment;    // environment field -> the variable it sets
  std::vector<AlarmSpec> alarms;
  std::optional<SceneHull> hull;                  // scene.hull: the mesh the server serves for drawing
  std::optional<SceneCrane> crane;                // scene.crane: the crane the server draws
  std::unique_ptr<Execution> execution;      // set up, parameters applied, events added; not yet initialized
  // Where each value given before initialization came from, by "instance.variable" (array elements "name[2]"): the
  // file and JSON path of the scenario or parameter set entry, or the origin of an override; later sources win.
  std::map<std::string, std::string> value_origins;
  std::map<std::string, std::string> instance_origins;  // instance -> file and JSON path of its component entry
  struct EventTime {
    time_ns time;
    std::string origin;  // file and JSON path of the event's time_s
  };
  std::vector<EventTime> event_times;
};

// Loads, validates and assembles. Throws Error(config) with file and JSON path, Error(io) when a file is unreadable.
Scenario load_scenario(const std::string& path, const ComponentRegistry& registry,
                       const ScenarioOverrides& overrides = {});
// The same from an already parsed document (file is used for messages and relative paths).
Scenario load_scenario_json(const nlohmann::json& document, const std::string& file,
                            const ComponentRegistry& registry, const ScenarioOverrides& overrides = {});
// The same from the text of a scenario: parsed as load_scenario parses a file (syntax errors and the nesting limit as
// config::parse_json), file naming it in messages and anchoring relative paths; the file itself is never read.
Scenario load_scenario_text(std::string_view text, const std::string& file, const ComponentRegistry& registry,
                            const ScenarioOverrides& overrides = {});

// Initializes the scenario's execution. A parameter a model refuses (ParameterError) becomes Error(config) led by where
// its value was set, "<file>: /components/0/parameters/m: msd (MassSpringDamper): parameter 'm' must be >= 1e-12 kg,
// got -1" (an override's origin, or the component entry for a parameter left at the model's default).
void initialize_scenario(Scenario& scenario);

// For runs of a fixed length (marops run, marops sweep; the server runs open-ended): refuses, as Error(config) naming
// file, JSON path and time, an event that starts at or after start + duration, where it would never take effect.
void check_events_before_end(const Scenario& scenario);

// Reads a scenario file and resolves "extends" (docs/scenarios.md): the returned document stands alone and can be
// edited and passed to load_scenario_json with the same file name. The registry tells which parameters name files
// (rewritten relative to the file). Throws like load_scenario.
nlohmann::json read_scenario_document(const std::string& path, const ComponentRegistry& registry);

// Parses a value text for a variable of the given type ("1.5", "true", "3", "text"). Throws Error(config)
// "<what>: expected ..., got '<text>'".
double parse_value_text(const std::string& text, VariableType type, const std::string& what);

}  // namespace marops
