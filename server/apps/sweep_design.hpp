#pragma once
// The runs of a sweep (docs/campaigns.md): the full factorial product of the factors' levels (outermost, in the order
// written), times the random samples (Monte Carlo or Latin hypercube, drawn from the sweep's own seed), times the
// replications over seeds (innermost). The same sweep file gives the same cases on every machine: the draws use
// std::mt19937_64 and the project's own transforms (the standard library's distributions differ between libraries).
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "marops/config/scenario.hpp"
#include "sweep_file.hpp"

namespace marops::app {

struct Case {
  std::vector<std::size_t> level_index;  // per factor
  std::size_t sample = 0;                // row of SweepDesign::samples (0 without sampling)
  std::size_t seed_index = 0;            // into Sweep::seeds (0 without seeds)
  std::size_t point = 0;                 // the case without its seed: the group the statistics over seeds are of
  std::string label;        // "sea_state=slight direction_deg=45 seed=3"
  std::string short_label;  // "slight/45/3", under the boxes
};

struct SweepDesign {
  std::vector<std::vector<double>> samples;  // [sample][sampled variable], in the sweep file's unit (before scale)
  std::vector<Case> cases;
  std::size_t points = 0;  // cases / seeds
};

SweepDesign design_sweep(const Sweep& sweep);

// The samples alone: samples x variables, each in its distribution's unit. A Latin hypercube puts exactly one sample
// in each of the `samples` equal-probability strata of every variable.
std::vector<std::vector<double>> draw_samples(const Sampling& sampling, std::uint64_t seed);

// x with F(x) = u for u in (0, 1), F the distribution's CDF (truncated when bounds are given).
double distribution_quantile(const Distribution& d, double u);

// The overrides of one case: the sweep's duration and fixed values, each factor's level, each sampled value, the seed.
ScenarioOverrides case_overrides(const Sweep& sweep, const SweepDesign& design, const Case& c);

}  // namespace marops::app
