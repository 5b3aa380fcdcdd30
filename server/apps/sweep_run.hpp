#pragma once
// Running a sweep's cases (the part every mode shares: local threads, a shard, an MPI rank): the check of the first
// case before any run, and one case from its overrides to its statistics (and, kept, its time series).
#include <cstddef>
#include <string>

#include "sweep_design.hpp"
#include "sweep_file.hpp"
#include "sweep_results.hpp"

namespace marops::app {

// Loads the first case completely (names, values, events, the statistics window, parameters at initialization) and
// returns the statistic columns' layout: a configuration error is one error, not a failure of every case.
SweepLayout check_sweep(const Sweep& sweep, const SweepDesign& design);

// Runs case c; a failure is recorded in the result, not thrown. With keep_dir non-empty, the case's time series
// (the scenario's recording list, every variable when it has none, as marops run), its variables.json and its
// resolved scenario.json are written into keep_dir.
CaseResult run_case(const Sweep& sweep, const SweepDesign& design, const SweepLayout& layout, std::size_t c,
                    const std::string& keep_dir);

// "runs/case_N": where --keep-runs puts case N, relative to the output folder.
std::string kept_run_folder(std::size_t c);

}  // namespace marops::app
