#pragma once
// The variable catalogue a server announces (welcome.variables) and the scenario-dependent checks of client messages:
// set-points only for operator inputs, of the right type, finite and within min/max; subscription patterns that match;
// environment fields mapped to the variables the scenario binds them to (Scenario::environment). Built once per loaded scenario, immutable afterwards (shared by
// the network thread without locks).
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "marops/core/scenario_sections.hpp"
#include "marops/core/system.hpp"
#include "marops/core/variable.hpp"
#include "marops/protocol/client_messages.hpp"

namespace marops::protocol {

struct VariableInfo {
  std::string name;  // "instance.variable"
  VariableType type = VariableType::real;
  Causality causality = Causality::local;
  Variability variability = Variability::continuous;
  std::string unit;
  std::optional<double> min, max;  // declared, or read from the parameter the model names (VariableDescription)
  std::vector<VariableDescription::Choice> choices;  // integers that choose among named alternatives
  double start = 0.0;
  std::string description;
  bool operator_input = false;
  VariableHandle handle;  // in the system the catalogue was built from
};

class Catalogue {
 public:
  Catalogue() = default;
  // Every non-string variable of the system, with its min/max (a bound the model takes from a parameter is read from
  // that parameter's current value); operator inputs from the scenario's patterns (expanded by the caller
  // or here with glob matching); the environment fields the scenario binds (a binding to a variable the system lacks
  // throws ProtocolError unsupported naming it: the scenario loader checks names first).
  Catalogue(const System& system, const std::vector<std::string>& operator_input_patterns,
            const std::vector<EnvironmentBinding>& environment = {});
  // From explicit entries (tests).
  explicit Catalogue(std::vector<VariableInfo> variables);

  const std::vector<VariableInfo>& variables() const { return variables_; }
  const std::vector<std::string>& operator_inputs() const { return operator_inputs_; }
  // Index in variables(), or -1.
  long find(const std::string& name) const;
  // Expands names and patterns to indices (order of the request, then catalogue order within a pattern, without
  // duplicates). Throws ProtocolError unknown_variable naming the pattern (field "variables/<i>") with close names.
  std::vector<std::size_t> resolve_selection(const std::vector<std::string>& patterns) const;
  // Checks one set-point value; returns the catalogue index. Throws ProtocolError (unknown_variable,
  // not_operator_input, wrong_type, out_of_range: the message names the variable, the value, min and max, or the
  // allowed choices) with field "values/<name>"; an integer beyond +-2^53 is out_of_range whatever it declares.
  std::size_t check_setpoint(const SetpointValue& value) const;
  // Binds environment fields to catalogue variables (replaces earlier bindings). Throws like the constructor.
  void set_environment(const std::vector<EnvironmentBinding>& environment);
  // The environment fields this scenario supports, with the variables they set (welcome.environment).
  const std::vector<EnvironmentBinding>& environment() const { return environment_; }
  // The (catalogue index, SI value) pairs an environment message sets. Throws ProtocolError unsupported naming the
  // field when the scenario binds no variable to it, out_of_range for a value outside the variable's min/max.
  std::vector<std::pair<std::size_t, double>> environment_assignments(const Environment& environment) const;

  nlohmann::json variables_json() const;

 private:
  void build_index();
  std::vector<VariableInfo> variables_;
  std::vector<std::string> operator_inputs_;
  std::unordered_map<std::string, std::size_t> index_;
  std::vector<EnvironmentBinding> environment_;
  std::vector<std::size_t> environment_index_;  // catalogue index of each binding's variable
};

// The field names of the environment message (what EnvironmentBinding::field may be; directions in rad).
const std::vector<std::string>& environment_fields();

}  // namespace marops::protocol
