#include "marops/core/variable.hpp"

#include "marops/core/find_by_name.hpp"

namespace marops {

const char* to_string(VariableType t) {
  switch (t) {
    case VariableType::real: return "real";
    case VariableType::integer: return "integer";
    case VariableType::boolean: return "boolean";
    case VariableType::string: return "string";
  }
  return "?";
}

const char* to_string(Causality c) {
  switch (c) {
    case Causality::parameter: return "parameter";
    case Causality::input: return "input";
    case Causality::output: return "output";
    case Causality::local: return "local";
  }
  return "?";
}

const char* to_string(Variability v) {
  switch (v) {
    case Variability::constant: return "constant";
    case Variability::fixed: return "fixed";
    case Variability::tunable: return "tunable";
    case Variability::discrete: return "discrete";
    case Variability::continuous: return "continuous";
  }
  return "?";
}

const VariableDescription* ModelDescription::find(const std::string& name) const {
  return find_by_name<VariableDescription>(variables, name);
}

}  // namespace marops
