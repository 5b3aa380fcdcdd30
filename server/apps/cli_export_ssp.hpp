#pragma once
#include <CLI/CLI.hpp>

namespace marops::app {
// `marops export-ssp SCENARIO --out X.ssp`: a scenario written as an SSP 1.0 System Structure Package (or an .ssd with
// its files in resources/ beside it); `--fmus` exports its native instances as FMUs into it (docs/fmi.md, "Exporting
// SSP").
void add_export_ssp_command(CLI::App& app, int& exit_code);
}  // namespace marops::app
