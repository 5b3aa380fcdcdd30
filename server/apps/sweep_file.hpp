#pragma once
// Sweep files (`marops sweep SWEEP.json`, docs/scenarios.md and docs/campaigns.md): the scenario to run, the factors and
// their levels, random samples, replications over seeds, the fixed values, the statistics and their time window.
// Errors name the file, the JSON path, the value and what was expected.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "marops/config/json_reader.hpp"
#include "marops/config/scenario.hpp"

namespace marops::app {

// What a factor or a sampled variable sets: a name, the scenario variables it sets and the scale of its values.
struct SweepTarget {
  std::string name;
  std::vector<std::string> variables;
  std::vector<std::string> origins;  // where each variable is named in the sweep file, for error messages
  double scale = 1.0;  // applied to every value (e.g. degrees -> rad)
};

struct Factor : SweepTarget {
  std::vector<std::pair<std::string, std::vector<double>>> levels;
};

// A distribution to sample from, in the unit the sweep file writes (the variable gets the value times the scale).
struct Distribution {
  enum class Kind { uniform, normal, lognormal, discrete };
  Kind kind = Kind::uniform;
  double a = 0, b = 1;  // uniform: min, max; normal: mean, std; lognormal: mu, sigma of ln x
  std::optional<double> lower, upper;  // truncation of normal and lognormal (min, max)
  std::vector<double> values, weights;  // discrete (weights normalized to sum 1)
};

struct SampledVariable : SweepTarget {
  Distribution distribution;
};

struct Sampling {
  enum class Method { monte_carlo, latin_hypercube };
  Method method = Method::monte_carlo;
  std::size_t samples = 0;
  std::vector<SampledVariable> variables;
};

// One entry of `statistics`: a variable name (or pattern); given as an object it adds quantiles, the extremes
// (zero up-crossing rate, significant value, most probable maximum) and per limit the exceedance and up-crossing rate.
struct StatisticSpec {
  std::string variable;
  bool extended = false;
  std::vector<double> quantiles;
  std::vector<std::string> quantile_labels;  // "p95", "p99.9"
  std::vector<double> limits;
  std::vector<std::string> limit_labels;     // the limit as written
  std::optional<double> duration_s;          // the duration of the most probable maximum (default: the window)
};

// What every run of a campaign has in common, from a sweep file or an operation file: the scenario (relative to the
// campaign file's folder, resolved), the duration and base step that override the scenario's, the start of the
// statistics window, the fixed values, the replications over seeds and the confidence of the interval over them.
struct CampaignRuns {
  std::string file;
  std::string scenario;
  std::optional<double> duration_s;
  std::optional<double> base_step_s;  // not a sweep file field: set by an operation file (marops operability)
  double statistics_from_s = 0.0;
  std::string statistics_from_where;  // file and JSON path of statistics_from_s, for its errors
  std::vector<ValueOverride> fixed_sets;
  std::vector<std::uint64_t> seeds;  // replications: one run per seed (empty: the scenario's seed, no seed column)
  double confidence = 0.95;          // of the interval over seeds
};

// How boxplot.svg arranges the cases (the sweep file's `plot` block, docs/campaigns.md "Box plot"): the factor whose
// levels are the groups along the x axis and the factors whose levels give a box its colour. Without the block (or
// either key): the first factor along the axis, the others as colours. Indices into Sweep::factors.
struct SweepPlot {
  std::optional<std::size_t> group_by;  // none for a sweep without factors: one box per case
  std::vector<std::size_t> colour_by;
};

// A sweep file as read: every level scaled, every field checked for shape (the variables are checked when the scenario
// is loaded).
struct Sweep : CampaignRuns {
  std::vector<StatisticSpec> statistics;
  std::vector<Factor> factors;
  std::optional<Sampling> sampling;
  std::uint64_t seed = 0;  // the sweep's own seed: draws the samples
  SweepPlot plot;
  std::string text;  // the file's text as read (for report.html)
};

// Reads and checks a sweep file; the scenario path is made relative to the file's folder. Throws config::JsonError
// (Error config) for a refused field, Error(io) when the file cannot be read.
Sweep read_sweep(const std::string& path);
// The same from the text of a sweep file, path naming it in messages and anchoring the scenario path.
Sweep parse_sweep(std::string_view text, const std::string& path);

// The parts of a sweep file other files share (operation files): `seeds` (a count N for seeds 0 to N-1, or an array of
// distinct seeds) and `set` (an object variable -> number or boolean, each override named by its JSON path).
std::vector<std::uint64_t> read_seeds(const config::OrderedJsonReader& seeds);
std::vector<ValueOverride> read_fixed_sets(const config::OrderedJsonReader& set);

// The largest numbers of samples and of seeds a sweep file may ask for.
constexpr std::size_t max_sweep_samples = 1000000;
constexpr std::size_t max_sweep_seeds = 1000000;

}  // namespace marops::app
