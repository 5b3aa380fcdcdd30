#pragma once
// What `marops operability` writes (docs/campaigns.md, "Operability"): operability.csv (one row per grid point: the
// limiting Hs, its bracket, its seed spread, the runs and the limiting criteria), operability_evaluations.csv (every
// evaluation of the search), best_heading.csv (per Tp the heading with the largest limiting Hs) and
// operability_polar.svg (limiting Hs against heading, one curve per Tp), report.html (operability_report.hpp); and the
// summary printed.
#include <string>
#include <vector>

#include "operability_file.hpp"
#include "operability_run.hpp"

namespace marops::app {

// Writes the five files into out_dir and, unless quiet, prints the table and the best headings.
void write_operability_outputs(const Operation& op, const std::vector<PointResult>& results, const std::string& out_dir,
                               bool quiet);

// The best heading per Tp: the index (into results) of the point with the largest limiting Hs, the first in the
// file's order on a tie; a Tp whose every point is below the range has none (results.size()).
std::vector<std::size_t> best_headings(const Operation& op, const std::vector<PointResult>& results);

}  // namespace marops::app
