#include "operability_search.hpp"

#include <cmath>
#include <limits>

#include "marops/core/enum_names.hpp"
#include "sweep_statistics.hpp"

namespace marops::app {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

const Evaluation* evaluation_at(const SearchResult& r, double hs) {
  if (std::isnan(hs)) return nullptr;
  for (const auto& e : r.evaluations) {
    if (e.hs_m == hs) return &e;
  }
  return nullptr;
}
}  // namespace

Verdict judge(const std::vector<Criterion>& criteria, const std::vector<std::vector<double>>& values,
              std::size_t failed_runs, Decision decision, double confidence) {
  Verdict v;
  v.failed_runs = failed_runs;
  v.runs = failed_runs + (values.empty() ? 0 : values.front().size());
  v.holds = failed_runs == 0;
  for (std::size_t k = 0; k < criteria.size(); ++k) {
    const Criterion& c = criteria[k];
    const SeedSummary s = seed_summary(values[k], confidence);
    CriterionValue cv;
    cv.mean = s.mean;
    cv.half_width = s.half_width;
    if (decision == Decision::mean) cv.decided = s.mean;
    else cv.decided = c.at_most ? s.mean + s.half_width : s.mean - s.half_width;
    cv.holds = c.at_most ? cv.decided <= c.limit : cv.decided >= c.limit;  // false for NaN
    v.holds = v.holds && cv.holds;
    v.criteria.push_back(cv);
  }
  return v;
}

std::string failing_criteria(const std::vector<Criterion>& criteria, const Verdict& v) {
  std::string names;
  if (v.failed_runs > 0) names = "failed run";
  for (std::size_t k = 0; k < criteria.size() && k < v.criteria.size(); ++k) {
    if (!v.criteria[k].holds) names += (names.empty() ? "" : ";") + criteria[k].name;
  }
  return names;
}

const EnumNames<SearchOutcome, 3> search_outcome_names{{{SearchOutcome::bracketed, "bracketed"},
                                                          {SearchOutcome::below_range, "below_range"},
                                                          {SearchOutcome::above_range, "above_range"}}};

const char* to_string(SearchOutcome o) { return name_of(search_outcome_names, o); }

const Evaluation* SearchResult::at_low() const { return evaluation_at(*this, low_m); }
const Evaluation* SearchResult::at_high() const { return evaluation_at(*this, high_m); }

SearchResult find_limiting_hs(const HsRange& range, const std::function<Verdict(double hs_m)>& evaluate) {
  SearchResult r;
  const auto at = [&](double hs) -> const Verdict& {
    r.evaluations.push_back({hs, evaluate(hs)});
    return r.evaluations.back().verdict;
  };
  if (!at(range.min_m).holds) {
    r.outcome = SearchOutcome::below_range;
    r.limiting_hs_m = r.low_m = nan;
    r.high_m = range.min_m;
    return r;
  }
  if (at(range.max_m).holds) {
    r.outcome = SearchOutcome::above_range;
    r.limiting_hs_m = r.low_m = range.max_m;
    r.high_m = nan;
    return r;
  }
  double low = range.min_m, high = range.max_m;
  while (high - low > range.tolerance_m) {
    const double mid = low + (high - low) / 2;
    if (mid <= low || mid >= high) break;  // the bracket is as narrow as doubles go
    (at(mid).holds ? low : high) = mid;
  }
  r.outcome = SearchOutcome::bracketed;
  r.limiting_hs_m = r.low_m = low;
  r.high_m = high;
  return r;
}

double hs_seed_half_width(const std::vector<Criterion>& criteria, const SearchResult& r) {
  const Evaluation* lo = r.at_low();
  const Evaluation* hi = r.at_high();
  if (r.outcome != SearchOutcome::bracketed || !lo || !hi || hi->verdict.failed_runs > 0) return nan;
  for (std::size_t k = 0; k < criteria.size(); ++k) {
    if (hi->verdict.criteria[k].holds) continue;
    const double slope = (hi->verdict.criteria[k].mean - lo->verdict.criteria[k].mean) / (hi->hs_m - lo->hs_m);
    const double towards_limit = criteria[k].at_most ? slope : -slope;
    if (!(towards_limit > 0)) return nan;
    return lo->verdict.criteria[k].half_width / towards_limit;  // NaN with one seed
  }
  return nan;
}

}  // namespace marops::app
