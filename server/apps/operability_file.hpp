#pragma once
// Operation files (`marops operability OPERATION.json`, docs/campaigns.md "Operability"): the scenario of the operation
// (posture, payload, DP), its fixed values, the variables the sea state sets, the grid of peak periods and headings,
// the replications, the criteria and the search range of the significant wave height. Errors name the file, the JSON
// path, the value and what was expected, as the sweep file reader's do.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "marops/config/scenario.hpp"
#include "sweep_file.hpp"

namespace marops::app {

// One limit on one statistic of one recorded variable: the statistic (a column of the sweep statistics) must stay at
// most (or at least) the limit. Values in SI, after the criterion's scale.
struct Criterion {
  std::string name;       // in the outputs ("roll", "tip_heave_velocity")
  std::string variable;   // one scenario variable name
  std::string statistic;  // one of criterion_statistics
  std::optional<double> quantile;  // for statistic "quantile" (a fraction)
  std::optional<double> level;     // for "exceed" and "up_rate_above": the level, SI
  std::optional<double> mpm_duration_s;  // for "mpm": the duration of the most probable maximum (default the window)
  bool at_most = true;    // the statistic must be <= limit (false: >= limit)
  double limit = 0;       // SI
  double scale = 1;       // multiplies limit and level as written (e.g. degrees -> rad)
  std::string where;      // file and JSON path of the criterion, for messages
};

// The statistics a criterion may name (docs/campaigns.md, "Statistics"): the sweep's columns, "quantile" with a
// fraction, "exceed" (the fraction of samples above a level) and "up_rate_above" (up-crossings of a level per second).
extern const std::vector<std::string> criterion_statistics;

// How the statistic over the seeds is compared with the limit.
enum class Decision {
  mean,              // the mean over the seeds
  confidence_bound,  // the mean plus (for an at-most limit) or minus the half width of its Student t interval
};
Decision decision_from_text(const std::string& text);  // "mean" or "confidence_bound"; throws Error(usage) otherwise
const char* to_string(Decision d);

struct HsRange {
  double min_m = 0, max_m = 0, tolerance_m = 0;
};

struct Operation : CampaignRuns {
  std::vector<std::string> hs_variables, tp_variables, heading_variables;  // set together, per sea-state quantity
  std::vector<std::string> hs_origins, tp_origins, heading_origins;
  std::vector<double> tp_s;          // the grid's peak periods
  std::vector<double> headings_deg;  // the grid's headings, as written
  Decision decision = Decision::mean;
  HsRange hs;
  std::vector<Criterion> criteria;
};

// Reads and checks an operation file. Throws config::JsonError (Error config) for a refused field, Error(io) when the
// file cannot be read.
Operation read_operation(const std::string& path);
Operation parse_operation(std::string_view text, const std::string& path);

// The largest grid an operation file may ask for (per axis).
constexpr std::size_t max_operability_grid = 1000;

}  // namespace marops::app
