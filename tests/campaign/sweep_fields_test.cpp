// The sweep file's new fields (seeds, seed, sampling, statistics objects, confidence): read, and refused naming the
// file, the JSON path, the value and what was expected.
#include <gtest/gtest.h>

#include <string>

#include "../common/error_message.hpp"
#include "marops/core/error.hpp"
#include "sweep_file.hpp"

namespace marops::app {
namespace {

std::string error_of(const std::string& text) {
  return test_support::error_message([&] { parse_sweep(text, "s.json"); }, ErrorCategory::config);
}

const std::string head = R"({"scenario": "x.json", "statistics": ["a.b"], )";

TEST(SweepFields, SeedsSamplingAndStatisticObjectsAreRead) {
  const Sweep s = parse_sweep(head + R"("seeds": 3, "seed": 9, "confidence": 0.9,
      "sampling": {"method": "latin_hypercube", "samples": 4, "variables": [
        {"name": "hs", "set": ["a.h"], "distribution": "uniform", "min": 1, "max": 2},
        {"name": "d", "set": ["a.d"], "scale": 2, "distribution": "discrete", "values": [0, 90], "weights": [1, 3]}]}})",
                              "s.json");
  EXPECT_EQ(s.seeds, (std::vector<std::uint64_t>{0, 1, 2}));
  EXPECT_EQ(s.seed, 9u);
  EXPECT_EQ(s.confidence, 0.9);
  ASSERT_TRUE(s.sampling);
  EXPECT_EQ(s.sampling->samples, 4u);
  EXPECT_EQ(s.sampling->variables[1].distribution.weights, (std::vector<double>{0.25, 0.75}));
  EXPECT_TRUE(s.factors.empty());  // sampling and seeds make factors optional
  const Sweep t = parse_sweep(R"({"scenario": "x.json", "seeds": [5, 7],
      "statistics": [{"variable": "a.b", "quantiles": [0.95, 0.999], "limits": [0.1], "duration_s": 3600}]})", "s.json");
  EXPECT_EQ(t.seeds, (std::vector<std::uint64_t>{5, 7}));
  ASSERT_EQ(t.statistics.size(), 1u);
  EXPECT_EQ(t.statistics[0].quantile_labels, (std::vector<std::string>{"p95", "p99.9"}));
  EXPECT_EQ(t.statistics[0].limit_labels, (std::vector<std::string>{"0.1"}));
  EXPECT_EQ(*t.statistics[0].duration_s, 3600.0);
}

TEST(SweepFields, RefusalsNameFilePathValueAndExpectation) {
  EXPECT_EQ(error_of(head + R"("seeds": 0})"),
            "s.json: /seeds: expected a number of replications from 1 to 1000000 (seeds 0 to N-1) or a non-empty array "
            "of distinct seeds (integers >= 0), got number 0");
  EXPECT_EQ(error_of(head + R"("seeds": [1, 1]})"), "s.json: /seeds/1: expected a seed not given before, got number 1");
  EXPECT_EQ(error_of(head + R"("seeds": 2, "confidence": 1.5})"),
            "s.json: /confidence: expected a confidence level between 0 and 1 (e.g. 0.95), got number 1.5");
  EXPECT_EQ(error_of(head + R"("sampling": {"method": "sobol", "samples": 2, "variables": []}})"),
            "s.json: /sampling/method: expected monte_carlo or latin_hypercube, got string \"sobol\"");
  EXPECT_EQ(error_of(head + R"("sampling": {"method": "monte_carlo", "samples": 0, "variables": []}})"),
            "s.json: /sampling/samples: expected a number of samples from 1 to 1000000, got number 0");
  EXPECT_EQ(error_of(head + R"("sampling": {"method": "monte_carlo", "samples": 2, "variables": [
      {"name": "h", "set": ["a.h"], "distribution": "uniform", "min": 2, "max": 1}]}})"),
            "s.json: /sampling/variables/0/max: expected a number above min (2), got number 1");
  EXPECT_EQ(error_of(head + R"("sampling": {"method": "monte_carlo", "samples": 2, "variables": [
      {"name": "h", "set": ["a.h"], "distribution": "normal", "mean": 1, "std": -1}]}})"),
            "s.json: /sampling/variables/0/std: expected a positive standard deviation, got number -1");
  EXPECT_EQ(error_of(head + R"("sampling": {"method": "monte_carlo", "samples": 2, "variables": [
      {"name": "h", "set": ["a.h"], "distribution": "discrete", "values": [1, 2], "weights": [1]}]}})"),
            "s.json: /sampling/variables/0/weights: expected an array of 2 weights (one per value), got an array");
  EXPECT_EQ(error_of(head + R"("sampling": {"method": "monte_carlo", "samples": 2, "variables": [
      {"name": "h", "set": ["a.h"], "distribution": "gamma"}]}})"),
            "s.json: /sampling/variables/0/distribution: expected uniform, normal, lognormal or discrete, got string \"gamma\"");
  EXPECT_EQ(error_of(R"({"scenario": "x.json", "seeds": 2, "statistics": [{"variable": "a.b", "quantiles": [2]}]})"),
            "s.json: /statistics/0/quantiles/0: expected a fraction from 0 to 1, got number 2");
  EXPECT_EQ(error_of(R"({"scenario": "x.json", "statistics": ["a.b"]})"), "s.json: /: missing required key \"factors\"");
}

}  // namespace
}  // namespace marops::app
