#include "sections.hpp"

#include "marops/core/observer.hpp"

namespace marops::config {

namespace {

VariableHandle resolve_at(const JsonReader& at, const System& system, const std::string& name) {
  try {
    return system.resolve(name);
  } catch (const Error& e) {
    at.fail(e.what());
  }
}

}  // namespace

Settability settability(const System& system, const VariableHandle& h) {
  const auto& v = system.variable(h);
  const bool settable = h.causality == Causality::input ||
                        (h.causality == Causality::parameter && v.variability == Variability::tunable);
  if (!settable) return Settability::not_an_input;
  for (const auto& c : system.resolved_connections()) {
    if (c.to.instance == h.instance && c.to.type == h.type && c.to.reference == h.reference) {
      return Settability::driven_by_connection;
    }
  }
  return Settability::settable;
}

std::vector<std::string> parse_operator_inputs(const JsonReader& section, const System& system) {
  std::vector<std::string> patterns;
  for (const auto& p : section.elements()) {
    patterns.push_back(p.string("a variable name or pattern"));
    std::vector<std::string> names;
    try {
      names = expand_patterns(system, {patterns.back()});
    } catch (const Error& e) {
      p.fail(e.what());
    }
    for (const auto& n : names) {
      const VariableHandle h = system.resolve(n);
      switch (settability(system, h)) {
        case Settability::settable: break;
        case Settability::not_an_input:
          p.fail("operator input '" + n + "' is " + to_string(h.causality) + ", expected an input");
        case Settability::driven_by_connection:
          p.fail("operator input '" + n + "' is driven by a connection; an operator cannot set it");
      }
    }
  }
  return patterns;
}

std::vector<EnvironmentBinding> parse_environment(const JsonReader& section, const System& system) {
  std::vector<EnvironmentBinding> out;
  for (const auto& [field, value] : section.members()) {
    if (field.empty()) value.fail("an environment field needs a name");
    EnvironmentBinding b{field, value.string("a variable name (instance.variable)")};
    const VariableHandle h = resolve_at(value, system, b.variable);
    if (h.type != VariableType::real) value.fail("'" + b.variable + "' is " + to_string(h.type) + ", expected a real input");
    switch (settability(system, h)) {
      case Settability::settable: break;
      case Settability::not_an_input:
        value.fail("'" + b.variable + "' is " + to_string(h.causality) + ", expected an input");
      case Settability::driven_by_connection:
        value.fail("'" + b.variable + "' is driven by a connection; the environment cannot set it");
    }
    out.push_back(std::move(b));
  }
  return out;
}

namespace {

AlarmSpec parse_alarm(const JsonReader& a, const System& system) {
  a.allow_keys({"name", "variables", "measure", "condition", "threshold", "hysteresis", "unit", "message", "description"});
  AlarmSpec s;
  s.name = a.at("name").string("an alarm name");
  if (s.name.empty()) a.at("name").expected("a non-empty alarm name", JsonProblem::out_of_range);
  if (const auto m = a.find("measure")) {
    const std::string measure = m->string("\"value\", \"abs\" or \"distance\"");
    if (measure == "value") s.measure = AlarmSpec::Measure::value;
    else if (measure == "abs") s.measure = AlarmSpec::Measure::abs;
    else if (measure == "distance") s.measure = AlarmSpec::Measure::distance;
    else m->expected("\"value\", \"abs\" or \"distance\"", JsonProblem::out_of_range);
  }
  if (const auto c = a.find("condition")) {
    const std::string condition = c->string("\"above\" or \"below\"");
    if (condition == "above") s.condition = AlarmSpec::Condition::above;
    else if (condition == "below") s.condition = AlarmSpec::Condition::below;
    else c->expected("\"above\" or \"below\"", JsonProblem::out_of_range);
  }
  const JsonReader vars = a.at("variables");
  s.variables = vars.strings("a variable name (instance.variable)");
  const std::size_t wanted = s.measure == AlarmSpec::Measure::distance ? 4 : 1;
  if (s.variables.size() != wanted) {
    vars.fail("expected " + std::string(wanted == 4 ? "4 variables (x1, y1, x2, y2) for measure \"distance\""
                                                     : "1 variable for measure \"value\" or \"abs\"") +
              ", got " + std::to_string(s.variables.size()), JsonProblem::out_of_range);
  }
  for (std::size_t i = 0; i < s.variables.size(); ++i) {
    const VariableHandle h = resolve_at(vars.at(i), system, s.variables[i]);
    if (h.type == VariableType::string) vars.at(i).fail("'" + s.variables[i] + "' is a string, expected a number");
  }
  s.threshold = a.at("threshold").number();
  if (const auto h = a.find("hysteresis")) s.hysteresis = h->non_negative();
  s.unit = a.at("unit").string("a unit (\"1\" for none)");
  s.message = a.at("message").string("a message for people");
  return s;
}

}  // namespace

std::vector<AlarmSpec> parse_alarms(const JsonReader& section, const System& system) {
  std::vector<AlarmSpec> out;
  for (const auto& a : section.elements()) {
    AlarmSpec s = parse_alarm(a, system);
    for (const auto& earlier : out) {
      if (earlier.name == s.name) a.at("name").fail("alarm '" + s.name + "' is defined twice");
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace marops::config
