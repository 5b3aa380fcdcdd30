#pragma once
// The `parameters` capability of marops serve's foxglove.websocket.v1 side (docs/foxglove.md, "Parameters"), without
// sockets. The parameters are what a marops.v1 client may set, with the catalogue's names, units and ranges
// (welcome.variables, welcome.environment):
//   - every operator input, named by its variable ("crane.craneSetPoint1[1]", SI units);
//   - every environment field the scenario binds, named by the field ("wave_height_m", "wave_direction": SI,
//     directions in rad), read from and set into the variable it is bound to.
// getParameters answers the values of the last published step. setParameters is not applied here: it is split into the
// marops.v1 messages that carry it (one `setpoint` with the operator inputs, one `environment` with the environment
// fields), which the session handles as a marops.v1 client's (foxglove_session.hpp): the lease, the type and range
// checks of the catalogue, the dead-man of set-points.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "marops/core/variable.hpp"
#include "marops/protocol/catalogue.hpp"

namespace marops::server::foxglove {

struct Parameter {
  std::string name;
  std::size_t index = 0;  // catalogue index of the variable it reads (and sets)
  VariableType type = VariableType::real;
  std::string environment_field;  // its field of the marops.v1 environment message; empty: an operator input
};

class ParameterTable {
 public:
  ParameterTable() = default;
  // The catalogue's operator inputs, then its environment bindings; values start at the variables' start values.
  explicit ParameterTable(const protocol::Catalogue& catalogue);

  const std::vector<Parameter>& parameters() const { return parameters_; }
  const Parameter* find(const std::string& name) const;
  // The values of a published step (indexed like the catalogue).
  void update(const std::vector<double>& values);
  // A value just set (applied from the next step on).
  void assume(const std::string& name, const nlohmann::json& value);
  // {"op": "parameterValues", "parameters": [{"name", "value"[, "type": "float64"]}, ..][, "id"]} for the names that
  // are parameters (all of them when `names` is empty); the id only when it is a string.
  std::string values_message(const std::vector<std::string>& names, const nlohmann::json& id) const;

  struct Split {
    nlohmann::json setpoint;             // the marops.v1 setpoint message, or null (no operator input named)
    nlohmann::json environment;          // the marops.v1 environment message, or null
    std::vector<std::string> names;      // every parameter named, in the request's order
    std::vector<std::string> problems;   // entries left out before any message: the sentence for each
  };
  // A setParameters request. A name that is no environment field goes into the setpoint, so the catalogue's checks
  // answer for it (unknown_variable with the close names, not_operator_input). Throws std::invalid_argument when
  // "parameters" is not an array.
  Split split(const nlohmann::json& request) const;

 private:
  nlohmann::json value_json(std::size_t k) const;
  std::vector<Parameter> parameters_;
  std::vector<double> values_;  // by parameter
};

}  // namespace marops::server::foxglove
