#include "values.hpp"

#include <cmath>

#include "marops/core/exact_integer.hpp"

namespace marops {

double parse_value_text(const std::string& text, VariableType type, const std::string& what) {
  switch (type) {
    case VariableType::boolean:
      if (text == "true" || text == "1") return 1.0;
      if (text == "false" || text == "0") return 0.0;
      throw_config(what + ": expected true or false, got '" + text + "'");
    case VariableType::integer:
    case VariableType::real: {
      std::size_t used = 0;
      double v = 0;
      try {
        v = std::stod(text, &used);
      } catch (...) {
        used = 0;
      }
      if (used != text.size() || text.empty() || !std::isfinite(v)) {
        throw_config(what + ": expected a finite number, got '" + text + "'");
      }
      if (type == VariableType::integer && !is_exact_integer(v)) {
        throw_config(what + ": expected an integer of magnitude at most 2^53, got '" + text + "'");
      }
      return v;
    }
    case VariableType::string: return 0.0;
  }
  return 0.0;
}

}  // namespace marops

namespace marops::config {

namespace {

// Applies one JSON value to variable `name` of component c, before initialization.
void apply_value(Component& c, const std::string& instance, const std::string& name, const JsonReader& value) {
  const auto& d = c.description();
  const VariableDescription* v = d.find(name);
  if (!v) {
    std::vector<std::string> names;
    for (const auto& var : d.variables) {
      if (var.causality == Causality::parameter || var.causality == Causality::input) names.push_back(var.name);
    }
    const auto close = closest_names(name, names);
    std::string hint;
    for (std::size_t i = 0; i < close.size(); ++i) hint += (i ? ", " : "") + close[i];
    value.fail("'" + instance + "' (" + d.type_name + ") has no variable '" + name + "'" +
               (hint.empty() ? "" : " (did you mean: " + hint + "?)"));
  }
  if (v->causality != Causality::parameter && v->causality != Causality::input) {
    value.fail("'" + instance + "." + name + "' is " + to_string(v->causality) + "; only parameters and inputs can be set");
  }
  const value_ref r = v->reference;
  switch (v->type) {
    case VariableType::real: {
      const double x = value.number();
      c.set_real(&r, 1, &x);
      break;
    }
    case VariableType::integer: {
      const std::int64_t x = value.integer("an integer for '" + name + "'");
      c.set_integer(&r, 1, &x);
      break;
    }
    case VariableType::boolean: {
      const bool x = value.boolean();
      c.set_boolean(&r, 1, &x);
      break;
    }
    case VariableType::string: {
      const std::string x = value.string();
      c.set_string(&r, 1, &x);
      break;
    }
  }
}

}  // namespace

void apply_parameters(Component& c, const std::string& instance, const JsonReader& parameters) {
  for (const auto& [key, n] : parameters.members()) {
    if (n.json().is_array()) {
      for (std::size_t i = 0; i < n.size(); ++i) apply_value(c, instance, key + "[" + std::to_string(i + 1) + "]", n.at(i));
    } else {
      apply_value(c, instance, key, n);
    }
  }
}

nlohmann::json apply_override(System& system, const ValueOverride& value) {
  const std::string& what = value.origin.empty() ? value.variable : value.origin;
  VariableHandle h;
  try {
    h = system.resolve(value.variable);
  } catch (const Error& e) {
    throw_config(what + ": " + e.what());
  }
  const auto& v = system.variable(h);
  if (h.causality != Causality::parameter && h.causality != Causality::input) {
    throw_config(what + ": the variable is " + to_string(h.causality) + "; only parameters and inputs can be set");
  }
  Component& comp = system.component(h.instance);
  if (v.type == VariableType::string) {
    comp.set_string(&h.reference, 1, &value.text);
    return value.text;
  }
  const double x = parse_value_text(value.text, v.type, what);
  if (v.type == VariableType::real) {
    comp.set_real(&h.reference, 1, &x);
    return x;
  }
  if (v.type == VariableType::integer) {
    const std::int64_t k = saturating_int64(x);  // exact: parse_value_text refused |x| > 2^53
    comp.set_integer(&h.reference, 1, &k);
    return k;
  }
  const bool b = x != 0.0;
  comp.set_boolean(&h.reference, 1, &b);
  return b;
}

}  // namespace marops::config
