#include "marops/core/variable.hpp"

#include "marops/core/find_by_name.hpp"

namespace marops {

const EnumNames<VariableType, 4> variable_type_names{{{VariableType::real, "real"},
                                                      {VariableType::integer, "integer"},
                                                      {VariableType::boolean, "boolean"},
                                                      {VariableType::string, "string"}}};
const EnumNames<Causality, 4> causality_names{{{Causality::parameter, "parameter"},
                                               {Causality::input, "input"},
                                               {Causality::output, "output"},
                                               {Causality::local, "local"}}};
const EnumNames<Variability, 5> variability_names{{{Variability::constant, "constant"},
                                                   {Variability::fixed, "fixed"},
                                                   {Variability::tunable, "tunable"},
                                                   {Variability::discrete, "discrete"},
                                                   {Variability::continuous, "continuous"}}};

const char* to_string(VariableType t) { return name_of(variable_type_names, t); }
const char* to_string(Causality c) { return name_of(causality_names, c); }
const char* to_string(Variability v) { return name_of(variability_names, v); }

const VariableDescription* ModelDescription::find(const std::string& name) const {
  return find_by_name<VariableDescription>(variables, name);
}

}  // namespace marops
