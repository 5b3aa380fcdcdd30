#pragma once
// Running an operability study (docs/campaigns.md, "Operability"): for every (Tp, heading) of the grid, the bisection
// over Hs (operability_search) with each evaluation's replications run by the sweep's runner (sweep_run: one case per
// seed of a sweep built in memory from the operation). Grid points run in parallel, and the seeds of one evaluation
// when there are more jobs than points; every point's search depends on its own runs alone, so the results do not
// depend on the number of jobs.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "operability_file.hpp"
#include "operability_search.hpp"
#include "sweep_file.hpp"

namespace marops::app {

struct GridPoint {
  std::size_t tp_index = 0, heading_index = 0;
  double tp_s = 0, heading_deg = 0;
};

// The grid in output order: every heading of the first Tp, then of the next.
std::vector<GridPoint> operability_grid(const Operation& op);

struct PointResult {
  GridPoint point;
  SearchResult search;
};

// Called (from any worker, one call at a time) after each evaluation and after each finished point.
struct OperabilityProgress {
  std::function<void(const GridPoint&, const Evaluation&)> evaluated;
  std::function<void(const PointResult&, std::size_t finished, std::size_t total)> finished;
};

// The sweep one evaluation runs: the operation's scenario, duration, step, window and fixed values, the sea state
// (Hs, the point's Tp and heading in rad) and the operation's seeds; one statistics entry per criterion variable.
Sweep evaluation_sweep(const Operation& op, const GridPoint& point, double hs_m);

// Checks the operation against its scenario (the first point at the range's minimum: names, values, window, each
// criterion variable a single recorded variable) before any run, then runs every point's search with jobs threads.
// Throws Error(config) for a configuration error.
std::vector<PointResult> run_operability(const Operation& op, int jobs, const OperabilityProgress& progress);

}  // namespace marops::app
