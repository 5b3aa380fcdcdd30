#pragma once
// Writes the FMU of a component (what `marops export-fmu` writes, docs/fmi.md "Exporting"): modelDescription.xml and
// resources/marops_component.json from plan_export, the binary, and the files its string parameters name (copied into
// resources/ under their own names, the parameters then naming them by that name).
#include <string>

#include "marops/fmi_export/export_plan.hpp"

namespace marops::fmi_export {

// data_directory: the folder a relative file parameter is relative to (the scenario's). binary: the module
// marops_fmu. Throws Error(io) for a named file that is not there or an FMU that cannot be written.
ExportPlan export_fmu(const Component& component, const Experiment& experiment, const std::string& data_directory,
                      const std::string& binary, const std::string& out);

}  // namespace marops::fmi_export
