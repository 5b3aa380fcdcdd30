#pragma once
#include <CLI/CLI.hpp>

namespace marops::app {
// `marops run SCENARIO ...`: batch run, results.csv + scenario.json in --out, a printed summary.
void add_run_command(CLI::App& app, int& exit_code);
}  // namespace marops::app
