#include "foxglove_parameters.hpp"

#include <cmath>
#include <stdexcept>

#include "marops/core/exact_integer.hpp"

namespace marops::server::foxglove {

using nlohmann::json;

namespace {

// The environment message names a direction with its unit ("wave_direction_rad"); the other fields carry theirs.
std::string message_field(const std::string& field) {
  const std::string direction = "direction";
  const bool is_direction =
      field.size() >= direction.size() && field.compare(field.size() - direction.size(), direction.size(), direction) == 0;
  return is_direction ? field + "_rad" : field;
}

}  // namespace

ParameterTable::ParameterTable(const protocol::Catalogue& catalogue) {
  const auto& variables = catalogue.variables();
  const auto add = [&](const std::string& name, const std::string& variable, const std::string& field) {
    const long i = catalogue.find(variable);
    if (i < 0) return;
    const auto& v = variables[static_cast<std::size_t>(i)];
    parameters_.push_back(Parameter{name, static_cast<std::size_t>(i), v.type, field});
    values_.push_back(v.start);
  };
  for (const auto& name : catalogue.operator_inputs()) add(name, name, "");
  for (const auto& b : catalogue.environment()) add(b.field, b.variable, message_field(b.field));
}

const Parameter* ParameterTable::find(const std::string& name) const {
  for (const auto& p : parameters_) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

void ParameterTable::update(const std::vector<double>& values) {
  for (std::size_t k = 0; k < parameters_.size(); ++k) {
    if (parameters_[k].index < values.size()) values_[k] = values[parameters_[k].index];
  }
}

void ParameterTable::assume(const std::string& name, const json& value) {
  for (std::size_t k = 0; k < parameters_.size(); ++k) {
    if (parameters_[k].name != name) continue;
    if (value.is_boolean()) values_[k] = value.get<bool>() ? 1.0 : 0.0;
    else if (value.is_number()) values_[k] = value.get<double>();
  }
}

json ParameterTable::value_json(std::size_t k) const {
  const Parameter& p = parameters_[k];
  const double v = values_[k];
  json entry{{"name", p.name}};
  if (p.type == VariableType::boolean) {
    entry["value"] = v != 0.0;
  } else if (p.type == VariableType::integer && std::isfinite(v)) {
    entry["value"] = saturating_int64(v);
  } else {
    entry["value"] = std::isfinite(v) ? json(v) : json(nullptr);
    entry["type"] = "float64";  // 0 stays a real number in the client's editor
  }
  return entry;
}

std::string ParameterTable::values_message(const std::vector<std::string>& names, const json& id) const {
  json list = json::array();
  for (std::size_t k = 0; k < parameters_.size(); ++k) {
    bool wanted = names.empty();
    for (const auto& n : names) wanted = wanted || n == parameters_[k].name;
    if (wanted) list.push_back(value_json(k));
  }
  json m{{"op", "parameterValues"}, {"parameters", std::move(list)}};
  if (id.is_string()) m["id"] = id;
  return m.dump();
}

ParameterTable::Split ParameterTable::split(const json& request) const {
  const auto list = request.find("parameters");
  if (list == request.end() || !list->is_array()) {
    throw std::invalid_argument("setParameters: expected \"parameters\": [{\"name\", \"value\"}, ..]");
  }
  Split s;
  json values = json::object(), environment = json::object();
  for (const auto& entry : *list) {
    if (!entry.is_object() || !entry.contains("name") || !entry["name"].is_string()) {
      s.problems.push_back("setParameters: each parameter needs a string \"name\"");
      continue;
    }
    const std::string name = entry["name"];
    const auto value = entry.find("value");
    if (value == entry.end() || value->is_null()) {
      s.problems.push_back("setParameters: " + name + " cannot be unset; give a value");
      continue;
    }
    if (entry.contains("type") && entry["type"] != "float64") {
      s.problems.push_back("setParameters: " + name + ": type " + entry["type"].dump() +
                           " is not offered (a number, float64, or a boolean)");
      continue;
    }
    s.names.push_back(name);
    const Parameter* p = find(name);
    if (p && !p->environment_field.empty()) environment[p->environment_field] = *value;
    else values[name] = *value;
  }
  if (!values.empty()) s.setpoint = json{{"type", "setpoint"}, {"values", std::move(values)}};
  if (!environment.empty()) {
    environment["type"] = "environment";
    s.environment = std::move(environment);
  }
  return s;
}

}  // namespace marops::server::foxglove
