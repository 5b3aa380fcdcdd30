// The search of `marops operability` without simulations (server/apps/operability_search): the verdict of criteria
// over seeds, and the bisection over Hs on synthetic criteria whose limit is known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "operability_search.hpp"

namespace marops::app {
namespace {

Criterion at_most(const std::string& name, double limit) {
  Criterion c;
  c.name = name;
  c.limit = limit;
  c.at_most = true;
  return c;
}

// A response linear in Hs, as a linear sea-keeping model gives: value = gain * Hs (+ a per-seed offset).
Verdict linear_response(const std::vector<Criterion>& criteria, const std::vector<double>& gains, double hs,
                        const std::vector<double>& seed_offsets, Decision decision) {
  std::vector<std::vector<double>> values(criteria.size());
  for (std::size_t k = 0; k < criteria.size(); ++k) {
    for (double offset : seed_offsets) values[k].push_back(gains[k] * hs + offset);
  }
  return judge(criteria, values, 0, decision, 0.95);
}

TEST(OperabilitySearch, BisectionFindsAKnownLimitWithinTheTolerance) {
  // Two criteria: a = 0.4 Hs <= 1 (limit Hs 2.5 m) and b = 0.3 Hs <= 1.2 (limit 4 m): a limits, at Hs = 2.5 m.
  const std::vector<Criterion> criteria = {at_most("a", 1.0), at_most("b", 1.2)};
  const HsRange range{0.5, 6.0, 0.01};
  std::size_t calls = 0;
  const SearchResult r = find_limiting_hs(range, [&](double hs) {
    ++calls;
    return linear_response(criteria, {0.4, 0.3}, hs, {0.0}, Decision::mean);
  });
  ASSERT_EQ(r.outcome, SearchOutcome::bracketed);
  EXPECT_LE(r.low_m, 2.5);
  EXPECT_GT(r.high_m, 2.5);
  EXPECT_LE(r.high_m - r.low_m, range.tolerance_m);
  EXPECT_EQ(r.limiting_hs_m, r.low_m);  // the largest Hs shown to hold
  // 2 ends + ceil(log2(5.5 / 0.01)) = 2 + 10 midpoints.
  EXPECT_EQ(calls, 12u);
  EXPECT_EQ(r.evaluations.size(), calls);
  ASSERT_NE(r.at_high(), nullptr);
  EXPECT_EQ(failing_criteria(criteria, r.at_high()->verdict), "a");
  EXPECT_TRUE(r.at_low()->verdict.holds);
}

TEST(OperabilitySearch, OutsideTheRangeStopsAtTheEnds) {
  const std::vector<Criterion> criteria = {at_most("a", 1.0)};
  const HsRange range{1.0, 3.0, 0.1};
  // Limit 0.5 m: fails at the minimum, one evaluation.
  const SearchResult below = find_limiting_hs(range, [&](double hs) {
    return linear_response(criteria, {2.0}, hs, {0.0}, Decision::mean);
  });
  EXPECT_EQ(below.outcome, SearchOutcome::below_range);
  EXPECT_TRUE(std::isnan(below.limiting_hs_m));
  EXPECT_EQ(below.high_m, 1.0);
  EXPECT_EQ(below.evaluations.size(), 1u);
  // Limit 10 m: holds at the maximum, two evaluations.
  const SearchResult above = find_limiting_hs(range, [&](double hs) {
    return linear_response(criteria, {0.1}, hs, {0.0}, Decision::mean);
  });
  EXPECT_EQ(above.outcome, SearchOutcome::above_range);
  EXPECT_EQ(above.limiting_hs_m, 3.0);
  EXPECT_TRUE(std::isnan(above.high_m));
  EXPECT_EQ(above.evaluations.size(), 2u);
}

TEST(OperabilitySearch, ConfidenceBoundIsMoreConservativeThanTheMean) {
  // Seeds at +-0.1 around 0.8 Hs <= 2: the mean's limit is 2.5 m; with 2 seeds s = 0.1414, t(0.95, 1) = 12.706, half
  // width 12.706 * 0.1414 / sqrt(2) = 1.2706, so the bound 0.8 Hs + 1.2706 <= 2 gives Hs <= 0.9117 m. The tolerances
  // are the bisection's (1e-4 m) and the t quantile's accuracy (its closed sums are exact to ~1e-9 here).
  const HsRange range{0.0, 10.0, 1e-4};
  const auto search = [&](Decision d) {
    return find_limiting_hs(range, [&](double hs) { return linear_response({at_most("a", 2.0)}, {0.8}, hs, {-0.1, 0.1}, d); });
  };
  const SearchResult mean = search(Decision::mean), bound = search(Decision::confidence_bound);
  ASSERT_EQ(mean.outcome, SearchOutcome::bracketed);
  ASSERT_EQ(bound.outcome, SearchOutcome::bracketed);
  EXPECT_NEAR(mean.limiting_hs_m, 2.5, 1e-4);
  const double half_width = 12.706204736174707 * std::sqrt(0.02) / std::sqrt(2.0);
  EXPECT_NEAR(bound.limiting_hs_m, (2.0 - half_width) / 0.8, 2e-4);
  // The seed spread of the limit: half width / slope = 0.12706 / 0.8 at the mean's bracket.
  EXPECT_NEAR(hs_seed_half_width({at_most("a", 2.0)}, mean), half_width / 0.8, 1e-6);
}

TEST(OperabilitySearch, JudgeComparesEachSideAndFailsUndefinedOrFailedRuns) {
  Criterion low = at_most("slack", 1000);
  low.at_most = false;  // at least 1000
  const std::vector<Criterion> criteria = {at_most("a", 1.0), low};
  Verdict v = judge(criteria, {{0.5, 0.7}, {1500, 1200}}, 0, Decision::mean, 0.95);
  EXPECT_TRUE(v.holds);
  EXPECT_EQ(v.runs, 2u);
  EXPECT_DOUBLE_EQ(v.criteria[0].mean, 0.6);
  // The lower confidence bound of the at-least criterion: 1350 - 12.706 * 212.13 / sqrt(2) < 1000.
  v = judge(criteria, {{0.5, 0.7}, {1500, 1200}}, 0, Decision::confidence_bound, 0.95);
  EXPECT_FALSE(v.criteria[1].holds);
  EXPECT_LT(v.criteria[1].decided, v.criteria[1].mean);
  EXPECT_EQ(failing_criteria(criteria, v), "a;slack");  // a's upper bound 0.6 + 1.27 > 1 as well
  const double nan = std::numeric_limits<double>::quiet_NaN();
  v = judge(criteria, {{nan, nan}, {1500, 1200}}, 0, Decision::mean, 0.95);
  EXPECT_FALSE(v.holds);  // an undefined statistic (e.g. no up-crossing for the mpm) does not hold
  v = judge(criteria, {{0.5}, {1500}}, 1, Decision::mean, 0.95);
  EXPECT_FALSE(v.holds);
  EXPECT_EQ(v.runs, 2u);
  EXPECT_EQ(failing_criteria(criteria, v), "failed run");
}

}  // namespace
}  // namespace marops::app
