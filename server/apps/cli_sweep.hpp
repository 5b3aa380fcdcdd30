#pragma once
// `marops sweep SWEEP.json`: runs a scenario once per case (a full factorial design of factor levels, times random
// samples, times seeds), collects statistics of chosen outputs over a time window, and writes sweep.csv, sweep_seeds.csv
// and a box plot (boxplot.svg); `--shard K/N` and `marops sweep merge` split it over jobs, `--mpi` over MPI ranks
// (docs/campaigns.md). This is how the seed paper's case study 1 (roll in eight directions x three sea states) is
// configured rather than coded.
#include <CLI/CLI.hpp>

namespace marops::app {
void add_sweep_command(CLI::App& app, int& exit_code);
}  // namespace marops::app
