#pragma once
#include <CLI/CLI.hpp>

namespace marops::app {
// `marops export-fmu TYPE --out X.fmu`: a native component type packaged as an FMI 2.0 Co-Simulation FMU for
// linux64 (docs/fmi.md, "Exporting").
void add_export_fmu_command(CLI::App& app, int& exit_code);
}  // namespace marops::app
