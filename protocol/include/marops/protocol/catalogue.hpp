#pragma once
// The variable catalogue a server announces (welcome.variables) and the scenario-dependent checks of client messages:
// set-points only for operator inputs, of the right type, finite and within min/max; subscription patterns that match;
// environment fields mapped to the vessel's inputs. Built once per loaded scenario, immutable afterwards (shared by
// the network thread without locks).
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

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
  std::optional<double> min, max;
  double start = 0.0;
  std::string description;
  bool operator_input = false;
  VariableHandle handle;  // in the system the catalogue was built from
};

class Catalogue {
 public:
  Catalogue() = default;
  // Every non-string variable of the system; operator inputs from the scenario's patterns (expanded by the caller
  // or here with glob matching).
  Catalogue(const System& system, const std::vector<std::string>& operator_input_patterns);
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
  // not_operator_input, wrong_type, out_of_range) with field "values/<name>".
  std::size_t check_setpoint(const SetpointValue& value) const;
  // The (catalogue index, SI value) pairs an environment message sets. Throws ProtocolError unsupported naming the
  // field when the scenario has no such variable, out_of_range for a value outside the variable's min/max.
  std::vector<std::pair<std::size_t, double>> environment_assignments(const Environment& environment) const;

  nlohmann::json variables_json() const;

 private:
  void build_index();
  std::vector<VariableInfo> variables_;
  std::vector<std::string> operator_inputs_;
  std::unordered_map<std::string, std::size_t> index_;
};

// The vessel instance and input names environment fields map to (docs/protocol.md).
inline constexpr const char* environment_instance = "vesselModel";

}  // namespace marops::protocol
