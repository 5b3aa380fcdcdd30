#include "marops/fmi_export/export_plan.hpp"

#include <cstdio>

#include "marops/core/version.hpp"
#include "marops/fmi_export/export_guid.hpp"

namespace marops::fmi_export {

namespace {

std::string exact_text(const ParameterValue& p) {
  char text[32];
  switch (p.type) {
    case VariableType::real: std::snprintf(text, sizeof text, "%.17g", p.real); return text;
    case VariableType::integer:
    case VariableType::boolean: return std::to_string(p.integer);
    case VariableType::string: return p.text;
  }
  return {};
}

}  // namespace

ExportPlan plan_export(const Component& component, const Experiment& experiment,
                       const std::vector<std::pair<std::string, std::string>>& file_values) {
  ExportPlan plan;
  plan.description = component.description();
  plan.spec.type = plan.description.type_name;
  plan.spec.seed = experiment.seed;
  std::vector<std::pair<std::string, std::string>> hashed;
  for (VariableDescription& v : plan.description.variables) {
    if (v.causality != Causality::parameter && v.causality != Causality::input) continue;
    ParameterValue p;
    p.name = v.name;
    p.type = v.type;
    const value_ref ref = v.reference;
    switch (v.type) {
      case VariableType::real:
        component.get_real(&ref, 1, &p.real);
        v.start_real = p.real;
        break;
      case VariableType::integer:
        component.get_integer(&ref, 1, &p.integer);
        v.start_real = static_cast<double>(p.integer);
        break;
      case VariableType::boolean: {
        bool b = false;
        component.get_boolean(&ref, 1, &b);
        p.integer = b ? 1 : 0;
        v.start_real = b ? 1.0 : 0.0;
        break;
      }
      case VariableType::string:
        component.get_string(&ref, 1, &p.text);
        for (const auto& [name, text] : file_values) {
          if (name == v.name) p.text = text;
        }
        v.start_string = p.text;
        break;
    }
    hashed.emplace_back(p.name, exact_text(p));
    plan.spec.parameters.push_back(p);
  }
  plan.spec.guid = export_guid(plan.spec.type, hashed, version_string);
  plan.model.model_identifier = model_identifier_of(plan.spec.type);
  plan.model.guid = plan.spec.guid;
  plan.model.start_time_s = experiment.start_time_s;
  plan.model.stop_time_s = experiment.stop_time_s;
  plan.model.step_size_s = experiment.step_size_s;
  plan.model.tolerance = experiment.tolerance;
  plan.model_description = model_description_xml(plan.description, plan.model);
  return plan;
}

}  // namespace marops::fmi_export
