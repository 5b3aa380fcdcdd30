#pragma once
// The search of `marops operability` (docs/campaigns.md, "Operability"), apart from any run: the verdict of the
// criteria at one significant wave height from the statistics of its replications, and the bisection over Hs that
// finds the limiting Hs of one (Tp, heading). The evaluation is a function, so the search is tested on synthetic
// criteria without simulations.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "operability_file.hpp"

namespace marops::app {

// One criterion at one Hs: the statistic over the seeds and what is compared with the limit.
struct CriterionValue {
  double mean = 0;        // over the seeds that gave a value (NaN when none did)
  double half_width = 0;  // of the Student t interval at the operation's confidence (NaN with fewer than two values)
  double decided = 0;     // mean, or mean +- half width (towards the limit's side) for Decision::confidence_bound
  bool holds = false;     // decided within the limit (false when decided is NaN: an undefined statistic fails)
};

struct Verdict {
  bool holds = false;                   // every criterion holds and no run failed
  std::vector<CriterionValue> criteria;  // per criterion of the operation
  std::size_t runs = 0, failed_runs = 0;
  std::string failure;  // the first failed run's message
};

// The verdict from values[criterion][seed] (the statistic of every run that did not fail) and the number of runs
// that failed.
Verdict judge(const std::vector<Criterion>& criteria, const std::vector<std::vector<double>>& values,
              std::size_t failed_runs, Decision decision, double confidence);

// The criteria that do not hold, by name ("roll;tip_heave_velocity"; "failed run" when a run failed).
std::string failing_criteria(const std::vector<Criterion>& criteria, const Verdict& v);

struct Evaluation {
  double hs_m = 0;
  Verdict verdict;
};

enum class SearchOutcome {
  bracketed,    // holds at low_m, not at high_m, high_m - low_m <= tolerance
  below_range,  // does not hold at the range's minimum
  above_range,  // holds at the range's maximum
};
const char* to_string(SearchOutcome o);

struct SearchResult {
  SearchOutcome outcome = SearchOutcome::bracketed;
  double limiting_hs_m = 0;  // the largest Hs shown to hold: low_m (NaN below the range)
  double low_m = 0, high_m = 0;  // the bracket; NaN for an end that was not found (low below, high above the range)
  std::vector<Evaluation> evaluations;  // in the order run
  const Evaluation* at_low() const;     // the evaluation at low_m (nullptr when NaN)
  const Evaluation* at_high() const;
};

// The bisection: evaluate at the range's minimum (not holding there ends the search below the range), at its maximum
// (holding there ends it above), then at the midpoint of the bracket [holds, does not hold] until its width is at most
// the tolerance. Assumes the verdict monotone in Hs (holds below a limit, not above); evaluate runs the replications.
// 2 + ceil(log2((max - min) / tolerance)) evaluations at most.
SearchResult find_limiting_hs(const HsRange& range, const std::function<Verdict(double hs_m)>& evaluate);

// The spread of the limiting Hs over the seeds, in m: for the first criterion that fails at the bracket's high end, the
// half width of its interval at the low end divided by the slope of its mean across the bracket (a linear estimate
// of how far the limit moves when the statistic moves by its seed spread). NaN when not bracketed, when a run failed
// or when the mean does not move towards the limit across the bracket.
double hs_seed_half_width(const std::vector<Criterion>& criteria, const SearchResult& r);

}  // namespace marops::app
