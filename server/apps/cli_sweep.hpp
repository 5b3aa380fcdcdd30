#pragma once
// `marops sweep SWEEP.json`: runs a scenario once per combination of factor levels (a full factorial design), collects
// statistics of chosen outputs over a time window, and writes sweep.csv and a box plot (boxplot.svg). This is how the
// seed paper's case study 1 (roll in eight directions x three sea states) is configured rather than coded.
#include <CLI/CLI.hpp>

namespace marops::app {
void add_sweep_command(CLI::App& app, int& exit_code);
}  // namespace marops::app
