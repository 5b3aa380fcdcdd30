#include "core_description.hpp"

#include <algorithm>
#include <cstdlib>

namespace marops::fmi {

namespace {

Causality causality_of(const std::string& c) {
  if (c == "parameter" || c == "structuralParameter") return Causality::parameter;
  if (c == "input") return Causality::input;
  if (c == "output") return Causality::output;
  return Causality::local;  // local, calculatedParameter
}

Variability variability_of(const std::string& v) {
  if (v == "constant") return Variability::constant;
  if (v == "fixed") return Variability::fixed;
  if (v == "tunable") return Variability::tunable;
  if (v == "discrete") return Variability::discrete;
  return Variability::continuous;
}

std::string element_name(const FmiVariable& v, std::size_t e) {
  return v.count > 1 ? v.name + "[" + std::to_string(e + 1) + "]" : v.name;
}

}  // namespace

ModelDescription core_description(const FmuDescription& fmu) {
  ModelDescription description;
  description.type_name = fmu.model_name;
  description.description = fmu.description;
  std::size_t per_type[4] = {0, 0, 0, 0};
  for (const FmiVariable& v : fmu.variables) {
    if (v.causality == "independent") continue;
    const VariableType type = core_type(v.type);
    for (std::size_t e = 0; e < v.count; ++e) {
      VariableDescription d;
      d.name = element_name(v, e);
      d.reference = static_cast<value_ref>(per_type[static_cast<int>(type)]++);
      d.type = type;
      d.causality = v.sets_dimension ? Causality::local : causality_of(v.causality);
      d.variability = variability_of(v.variability);
      d.unit = v.unit;
      d.min = v.min;
      d.max = v.max;
      d.choices = v.choices;
      d.description = v.description;
      if (e < v.start.size()) {
        const std::string& s = v.start[e];
        if (type == VariableType::string) d.start_string = s;
        else if (type == VariableType::boolean) d.start_real = (s == "true" || s == "1") ? 1.0 : 0.0;
        else d.start_real = std::strtod(s.c_str(), nullptr);
      }
      if (d.causality == Causality::output) {
        for (std::size_t k = 0; k < fmu.variables.size(); ++k) {
          const FmiVariable& in = fmu.variables[k];
          const bool listed = std::find(v.dependencies.begin(), v.dependencies.end(), k) != v.dependencies.end();
          if (in.causality != "input" || (v.dependencies_given && !listed)) continue;
          for (std::size_t j = 0; j < in.count; ++j) d.direct_dependencies.push_back(element_name(in, j));
        }
      }
      description.variables.push_back(std::move(d));
    }
  }
  return description;
}

}  // namespace marops::fmi
