#pragma once
// sweep.h5 (docs/results.md) as a format-neutral table: the columns of sweep.csv with their units and descriptions
// (case, each factor's level and the values it sets, the sample and its values, the seed, every statistic of every
// variable, the error), read from the scenario's variables.
#include <vector>

#include "result_table.hpp"
#include "sweep_design.hpp"
#include "sweep_file.hpp"
#include "sweep_results.hpp"

namespace marops::app {

// Loads the sweep's scenario (with the first case's overrides, as check_sweep does) for the variables' units and
// descriptions. A failed case has NaN statistics and its message in `error`, as in sweep.csv.
ResultTable sweep_table(const Sweep& sweep, const SweepDesign& design, const SweepLayout& layout,
                        const std::vector<CaseResult>& results);

}  // namespace marops::app
