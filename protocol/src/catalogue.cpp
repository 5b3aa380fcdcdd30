#include "marops/protocol/catalogue.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "marops/core/exact_integer.hpp"
#include "marops/core/suggest.hpp"

namespace marops::protocol {

using nlohmann::json;

namespace {
// A name longer than any suggestion would search is refused before any lookup or search (bounded time per message).
void check_name_length(const std::string& name, const std::string& field) {
  if (name.size() <= max_suggestion_name_length) return;
  throw ProtocolError(ErrorCode::out_of_range,
                      "'" + quoted_name(name) + "': a variable name or pattern has at most " +
                          std::to_string(max_suggestion_name_length) + " characters",
                      field);
}

std::string number_text(double x) {
  std::ostringstream s;
  s.precision(12);
  s << x;
  return s.str();
}

// "[-0.2, 0.2] rad/s", a missing side as -inf/inf.
std::string range_text(const VariableInfo& v) {
  return "[" + (v.min ? number_text(*v.min) : std::string("-inf")) + ", " + (v.max ? number_text(*v.max) : std::string("inf")) +
         "]" + (v.unit.empty() ? "" : " " + v.unit);
}

std::string choices_text(const VariableInfo& v) {
  std::string out;
  for (const auto& c : v.choices) out += (out.empty() ? "" : ", ") + std::to_string(c.value) + " " + c.name;
  return out;
}

// The value of a parameter bound (VariableDescription::ParameterBound) of component i.
std::optional<double> parameter_bound(const System& system, std::size_t i,
                                      const std::optional<VariableDescription::ParameterBound>& bound,
                                      const std::string& variable) {
  if (!bound) return std::nullopt;
  const VariableDescription* p = system.component(i).description().find(bound->parameter);
  if (!p || p->type != VariableType::real) {
    throw ProtocolError(ErrorCode::internal, system.name(i) + "." + variable + ": its bound names '" + bound->parameter +
                                                 "', which is not a real variable of " + system.name(i));
  }
  double value = 0.0;
  system.component(i).get_real(&p->reference, 1, &value);
  return bound->factor * value;
}
}  // namespace

Catalogue::Catalogue(const System& system, const std::vector<std::string>& operator_input_patterns,
                     const std::vector<EnvironmentBinding>& environment) {
  // An input driven by a connection is never an operator input (the execution refuses to set it).
  const auto connected = [&system](std::size_t instance, const VariableDescription& v) {
    for (const auto& c : system.resolved_connections()) {
      if (c.to.instance == instance && c.to.type == v.type && c.to.reference == v.reference) return true;
    }
    return false;
  };
  for (std::size_t i = 0; i < system.size(); ++i) {
    const auto& description = system.component(i).description();
    for (const auto& v : description.variables) {
      if (v.type == VariableType::string) continue;
      VariableInfo info;
      info.name = system.name(i) + "." + v.name;
      info.type = v.type;
      info.causality = v.causality;
      info.variability = v.variability;
      info.unit = v.unit;
      info.min = v.min;
      info.max = v.max;
      if (const auto lo = parameter_bound(system, i, v.min_from, v.name)) info.min = info.min ? std::max(*info.min, *lo) : *lo;
      if (const auto hi = parameter_bound(system, i, v.max_from, v.name)) info.max = info.max ? std::min(*info.max, *hi) : *hi;
      info.choices = v.choices;
      info.start = v.start_real;
      info.description = v.description;
      info.handle = VariableHandle{i, v.type, v.reference, v.causality};
      for (const auto& p : operator_input_patterns) info.operator_input = info.operator_input || glob_match(p, info.name);
      if (info.operator_input && v.causality == Causality::input && connected(i, v)) info.operator_input = false;
      variables_.push_back(std::move(info));
    }
  }
  build_index();
  set_environment(environment);
}

const std::vector<std::string>& environment_fields() {
  static const std::vector<std::string> fields{"wave_height_m",         "peak_period_s",      "wave_direction",
                                               "current_speed_m_per_s", "current_direction",  "wind_speed_m_per_s",
                                               "wind_direction",        "wave2_height_m",     "wave2_peak_period_s",
                                               "wave2_direction"};
  return fields;
}

void Catalogue::set_environment(const std::vector<EnvironmentBinding>& environment) {
  std::vector<std::size_t> indices;
  for (const auto& b : environment) {
    const auto& fields = environment_fields();
    if (std::find(fields.begin(), fields.end(), b.field) == fields.end()) {
      throw ProtocolError(ErrorCode::unsupported, "'" + b.field + "' is not an environment field", b.field);
    }
    const long i = find(b.variable);
    if (i < 0) throw ProtocolError(ErrorCode::unsupported, "'" + b.field + "': this scenario has no " + b.variable, b.field);
    indices.push_back(static_cast<std::size_t>(i));
  }
  environment_ = environment;
  environment_index_ = std::move(indices);
}

Catalogue::Catalogue(std::vector<VariableInfo> variables) : variables_(std::move(variables)) { build_index(); }

void Catalogue::build_index() {
  index_.clear();
  operator_inputs_.clear();
  for (std::size_t i = 0; i < variables_.size(); ++i) {
    index_.emplace(variables_[i].name, i);
    if (variables_[i].operator_input) operator_inputs_.push_back(variables_[i].name);
  }
}

long Catalogue::find(const std::string& name) const {
  const auto it = index_.find(name);
  return it == index_.end() ? -1 : static_cast<long>(it->second);
}

std::vector<std::size_t> Catalogue::resolve_selection(const std::vector<std::string>& patterns) const {
  std::vector<std::size_t> out;
  std::vector<char> taken(variables_.size(), 0);
  for (std::size_t p = 0; p < patterns.size(); ++p) {
    const std::string& pattern = patterns[p];
    check_name_length(pattern, "variables/" + std::to_string(p));
    bool matched = false;
    const bool is_pattern = pattern.find_first_of("*?") != std::string::npos;
    if (!is_pattern) {
      const long i = find(pattern);
      if (i >= 0) {
        matched = true;
        if (!taken[static_cast<std::size_t>(i)]) {
          taken[static_cast<std::size_t>(i)] = 1;
          out.push_back(static_cast<std::size_t>(i));
        }
      }
    } else {
      for (std::size_t i = 0; i < variables_.size(); ++i) {
        if (!glob_match(pattern, variables_[i].name)) continue;
        matched = true;
        if (!taken[i]) {
          taken[i] = 1;
          out.push_back(i);
        }
      }
    }
    if (!matched) {
      std::vector<std::string> names;
      names.reserve(variables_.size());
      for (const auto& v : variables_) names.push_back(v.name);
      const auto close = closest_names(pattern, names);
      std::string hint;
      for (std::size_t i = 0; i < close.size(); ++i) hint += (i ? ", " : "") + close[i];
      throw ProtocolError(ErrorCode::unknown_variable,
                          "'" + pattern + "' matches no variable" + (hint.empty() ? "" : " (did you mean: " + hint + "?)"),
                          "variables/" + std::to_string(p));
    }
  }
  return out;
}

std::size_t Catalogue::check_setpoint(const SetpointValue& value) const {
  check_name_length(value.variable, "values");
  const std::string field = "values/" + value.variable;
  const long i = find(value.variable);
  if (i < 0) {
    const auto close = closest_names(value.variable, operator_inputs_);
    std::string hint;
    for (std::size_t k = 0; k < close.size(); ++k) hint += (k ? ", " : "") + close[k];
    throw ProtocolError(ErrorCode::unknown_variable,
                        "'" + value.variable + "' is not a variable of this scenario" +
                            (hint.empty() ? "" : " (operator inputs close to it: " + hint + ")"),
                        field);
  }
  const VariableInfo& v = variables_[static_cast<std::size_t>(i)];
  if (!v.operator_input) {
    throw ProtocolError(ErrorCode::not_operator_input,
                        "'" + v.name + "' is not an operator input of this scenario (see welcome.operator_inputs)", field);
  }
  if (!std::isfinite(value.value)) throw ProtocolError(ErrorCode::not_finite, v.name + ": the value must be finite", field);
  if (value.was_boolean && v.type != VariableType::boolean) {
    throw ProtocolError(ErrorCode::wrong_type, v.name + " is " + to_string(v.type) + ", got a boolean", field);
  }
  if (v.type == VariableType::integer && value.value != std::floor(value.value)) {
    throw ProtocolError(ErrorCode::wrong_type, v.name + " is an integer, got " + number_text(value.value), field);
  }
  if (v.type == VariableType::boolean && value.value != 0.0 && value.value != 1.0) {
    throw ProtocolError(ErrorCode::wrong_type, v.name + " is a boolean: give true/false or 0/1, got " + number_text(value.value), field);
  }
  if ((v.min && value.value < *v.min) || (v.max && value.value > *v.max) ||
      (v.type == VariableType::integer && std::fabs(value.value) > max_exact_integer)) {
    throw ProtocolError(ErrorCode::out_of_range,
                        v.name + " = " + number_text(value.value) + " is outside its range " + range_text(v), field);
  }
  if (!v.choices.empty() && std::none_of(v.choices.begin(), v.choices.end(),
                                         [&](const auto& c) { return static_cast<double>(c.value) == value.value; })) {
    throw ProtocolError(ErrorCode::out_of_range,
                        v.name + " = " + number_text(value.value) + " is not one of " + choices_text(v), field);
  }
  return static_cast<std::size_t>(i);
}

std::vector<std::pair<std::size_t, double>> Catalogue::environment_assignments(const Environment& e) const {
  std::vector<std::pair<std::size_t, double>> out;
  const auto add = [&](const std::optional<double>& value, const std::string& field) {
    if (!value) return;
    std::size_t k = 0;
    while (k < environment_.size() && environment_[k].field != field) ++k;
    if (k == environment_.size()) {
      throw ProtocolError(ErrorCode::unsupported, "'" + field + "': this scenario binds no variable to it", field);
    }
    const VariableInfo& v = variables_[environment_index_[k]];
    if (!std::isfinite(*value) || (v.min && *value < *v.min) || (v.max && *value > *v.max)) {
      throw ProtocolError(ErrorCode::out_of_range,
                          "'" + field + "' = " + number_text(*value) + " is outside the range " + range_text(v) + " of " +
                              v.name,
                          field);
    }
    out.emplace_back(environment_index_[k], *value);
  };
  const auto& f = environment_fields();
  add(e.wave_height_m, f[0]);
  add(e.peak_period_s, f[1]);
  add(e.wave_direction_rad, f[2]);
  add(e.current_speed_m_per_s, f[3]);
  add(e.current_direction_rad, f[4]);
  add(e.wind_speed_m_per_s, f[5]);
  add(e.wind_direction_rad, f[6]);
  add(e.wave2_height_m, f[7]);
  add(e.wave2_peak_period_s, f[8]);
  add(e.wave2_direction_rad, f[9]);
  return out;
}

json Catalogue::variables_json() const {
  json out = json::array();
  for (const auto& v : variables_) {
    json j;
    j["name"] = v.name;
    j["type"] = to_string(v.type);
    j["causality"] = to_string(v.causality);
    j["variability"] = to_string(v.variability);
    j["unit"] = v.unit;
    if (v.min) j["min"] = *v.min;
    if (v.max) j["max"] = *v.max;
    if (std::isfinite(v.start)) j["start"] = v.start;
    if (!v.choices.empty()) {
      json choices = json::array();
      for (const auto& c : v.choices) choices.push_back(json{{"value", c.value}, {"name", c.name}});
      j["choices"] = std::move(choices);
    }
    if (!v.description.empty()) j["description"] = v.description;
    j["operator_input"] = v.operator_input;
    out.push_back(std::move(j));
  }
  return out;
}

}  // namespace marops::protocol
