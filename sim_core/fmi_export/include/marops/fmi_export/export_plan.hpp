#pragma once
// What goes into an exported FMU, from a component whose parameters and inputs hold the values to export (set up by
// a scenario, or created and set by the caller): the description with those values as start values, the spec of
// resources/marops_component.json (every parameter and input with its value) and modelDescription.xml.
#include <optional>
#include <string>

#include "marops/core/component.hpp"
#include "marops/fmi_export/component_spec.hpp"
#include "marops/fmi_export/model_description_writer.hpp"

namespace marops::fmi_export {

struct Experiment {
  std::optional<double> start_time_s, stop_time_s, step_size_s, tolerance;
  std::uint64_t seed = 0;  // the scenario's seed (the instance's is mixed with its name, component_spec.hpp)
};

struct ExportPlan {
  ModelDescription description;  // start values: the component's current values
  ComponentSpec spec;
  ExportedModel model;
  std::string model_description;  // the XML text
};

// The guid hashes the type, every exported value (as exact text) and the marops version. file_values: the values of
// string parameters that name files, replaced (in the spec and the XML) by the given text, e.g. the name the file has
// under resources/.
ExportPlan plan_export(const Component& component, const Experiment& experiment,
                       const std::vector<std::pair<std::string, std::string>>& file_values = {});

}  // namespace marops::fmi_export
