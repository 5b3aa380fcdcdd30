#pragma once
// What `marops export-fmu` and `marops export-ssp --fmus` share: the FMU binary and the export of one instance of a
// loaded scenario as an FMU (its values, its step, the scenario's times, tolerance and seed).
#include <cstddef>
#include <filesystem>
#include <string>

#include "marops/config/scenario.hpp"
#include "marops/fmi_export/export_plan.hpp"

namespace marops::app {

// The FMU's binary: marops_fmu.so next to the running program, or the file MAROPS_FMU_BINARY names. Throws Error(io)
// when it is not there.
std::filesystem::path fmu_binary();

// Writes the FMU `out` of the scenario's instance `index` (a native component). data_directory: the folder its
// relative file parameters are relative to.
fmi_export::ExportPlan export_instance_fmu(const Scenario& scenario, std::size_t index, const std::string& data_directory,
                                           const std::string& out);

}  // namespace marops::app
