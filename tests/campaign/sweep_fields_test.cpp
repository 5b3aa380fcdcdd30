// The sweep file's new fields (seeds, seed, sampling, statistics objects, confidence): read, and refused naming the
// file, the JSON path, the value and what was expected.
#include <gtest/gtest.h>

#include <string>

#include "../common/error_message.hpp"
#include "marops/core/error.hpp"
#include "sweep_box_plot.hpp"
#include "sweep_design.hpp"
#include "sweep_file.hpp"

namespace marops::app {
namespace {

std::string sweep_error_of(const std::string& text) {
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
  EXPECT_EQ(sweep_error_of(head + R"("seeds": 0})"),
            "s.json: /seeds: expected a number of replications from 1 to 1000000 (seeds 0 to N-1) or a non-empty array "
            "of distinct seeds (integers >= 0), got number 0");
  EXPECT_EQ(sweep_error_of(head + R"("seeds": [1, 1]})"), "s.json: /seeds/1: expected a seed not given before, got number 1");
  EXPECT_EQ(sweep_error_of(head + R"("seeds": 2, "confidence": 1.5})"),
            "s.json: /confidence: expected a confidence level between 0 and 1 (e.g. 0.95), got number 1.5");
  EXPECT_EQ(sweep_error_of(head + R"("sampling": {"method": "sobol", "samples": 2, "variables": []}})"),
            "s.json: /sampling/method: expected monte_carlo or latin_hypercube, got string \"sobol\"");
  EXPECT_EQ(sweep_error_of(head + R"("sampling": {"method": "monte_carlo", "samples": 0, "variables": []}})"),
            "s.json: /sampling/samples: expected a number of samples from 1 to 1000000, got number 0");
  EXPECT_EQ(sweep_error_of(head + R"("sampling": {"method": "monte_carlo", "samples": 2, "variables": [
      {"name": "h", "set": ["a.h"], "distribution": "uniform", "min": 2, "max": 1}]}})"),
            "s.json: /sampling/variables/0/max: expected a number above min (2), got number 1");
  EXPECT_EQ(sweep_error_of(head + R"("sampling": {"method": "monte_carlo", "samples": 2, "variables": [
      {"name": "h", "set": ["a.h"], "distribution": "normal", "mean": 1, "std": -1}]}})"),
            "s.json: /sampling/variables/0/std: expected a positive standard deviation, got number -1");
  EXPECT_EQ(sweep_error_of(head + R"("sampling": {"method": "monte_carlo", "samples": 2, "variables": [
      {"name": "h", "set": ["a.h"], "distribution": "discrete", "values": [1, 2], "weights": [1]}]}})"),
            "s.json: /sampling/variables/0/weights: expected an array of 2 weights (one per value), got an array");
  EXPECT_EQ(sweep_error_of(head + R"("sampling": {"method": "monte_carlo", "samples": 2, "variables": [
      {"name": "h", "set": ["a.h"], "distribution": "gamma"}]}})"),
            "s.json: /sampling/variables/0/distribution: expected uniform, normal, lognormal or discrete, got string \"gamma\"");
  EXPECT_EQ(sweep_error_of(R"({"scenario": "x.json", "seeds": 2, "statistics": [{"variable": "a.b", "quantiles": [2]}]})"),
            "s.json: /statistics/0/quantiles/0: expected a fraction from 0 to 1, got number 2");
  EXPECT_EQ(sweep_error_of(R"({"scenario": "x.json", "statistics": ["a.b"]})"), "s.json: /: missing required key \"factors\"");
}

const std::string two_factors = R"({"scenario": "x.json", "statistics": ["a.b"],
    "factors": [{"name": "sea", "set": ["a.h"], "levels": {"slight": 1, "tough": 2}},
                {"name": "dir", "set": ["a.d"], "levels": {"0": 0, "90": 90, "180": 180}},
                {"name": "wind", "set": ["a.w"], "levels": {"calm": 0, "gale": 20}}])";

TEST(SweepFields, PlotBlockChoosesTheAxisAndTheColours) {
  const Sweep by_default = parse_sweep(two_factors + "}", "s.json");
  ASSERT_TRUE(by_default.plot.group_by);
  EXPECT_EQ(*by_default.plot.group_by, 0u);  // the first factor along the axis, the others as colours
  EXPECT_EQ(by_default.plot.colour_by, (std::vector<std::size_t>{1, 2}));
  const Sweep chosen = parse_sweep(two_factors + R"(, "plot": {"group_by": "dir", "colour_by": ["sea"]}})", "s.json");
  EXPECT_EQ(*chosen.plot.group_by, 1u);
  EXPECT_EQ(chosen.plot.colour_by, (std::vector<std::size_t>{0}));
  EXPECT_EQ(parse_sweep(two_factors + R"(, "plot": {"group_by": "wind"}})", "s.json").plot.colour_by,
            (std::vector<std::size_t>{0, 1}));
  const Sweep no_factors = parse_sweep(head + R"("seeds": 2})", "s.json");
  EXPECT_FALSE(no_factors.plot.group_by);
  EXPECT_TRUE(no_factors.plot.colour_by.empty());
  EXPECT_EQ(chosen.text, two_factors + R"(, "plot": {"group_by": "dir", "colour_by": ["sea"]}})");
}

TEST(SweepFields, PlotBlockRefusesUnknownAndRepeatedFactors) {
  EXPECT_EQ(sweep_error_of(two_factors + R"(, "plot": {"group_by": "direction"}})"),
            "s.json: /plot/group_by: expected the name of a factor (sea, dir, wind), got string \"direction\"");
  EXPECT_EQ(sweep_error_of(two_factors + R"(, "plot": {"group_by": "dir", "colour_by": ["sea", "dir"]}})"),
            "s.json: /plot/colour_by/1: expected a factor other than group_by's, got string \"dir\"");
  EXPECT_EQ(sweep_error_of(two_factors + R"(, "plot": {"colour_by": ["wind", "wind"]}})"),
            "s.json: /plot/colour_by/1: expected a factor not named before, got string \"wind\"");
  EXPECT_NE(sweep_error_of(two_factors + R"(, "plot": {"group": "dir"}})").find("unknown key \"group\""), std::string::npos);
  EXPECT_EQ(sweep_error_of(head + R"("seeds": 2, "plot": {"group_by": "x"}})"),
            "s.json: /plot/group_by: expected no factor (this sweep has none), got string \"x\"");
}

// Cases of known samples: the figure groups them by the group_by factor and colours them by the colour_by levels.
TEST(SweepFields, BoxPlotGroupsByOneFactorAndColoursByTheOthers) {
  const Sweep sweep = parse_sweep(two_factors + R"(, "plot": {"group_by": "dir", "colour_by": ["sea", "wind"]}})", "s.json");
  const SweepDesign design = design_sweep(sweep);
  ASSERT_EQ(design.cases.size(), 12u);
  SweepLayout layout{{"a.b"}, {0}, {"rad"}};
  std::vector<CaseResult> results(design.cases.size());
  for (std::size_t c = 0; c < results.size(); ++c) {
    results[c].done = true;
    results[c].boxes.push_back(plot::tukey_box({0.0, 0.01 * double(c), 0.02}, 50));
  }
  results[5].error = "diverged";
  const plot::BoxPlot p = sweep_box_plot(sweep, design, layout, results);
  EXPECT_EQ(p.group_caption, "dir");
  EXPECT_EQ(p.groups, (std::vector<std::string>{"0", "90", "180"}));
  EXPECT_EQ(p.colour_caption, "sea, wind");
  EXPECT_EQ(p.colours, (std::vector<std::string>{"slight, calm", "slight, gale", "tough, calm", "tough, gale"}));
  EXPECT_EQ(p.panels, (std::vector<std::string>{"a.b [deg]"}));  // angles in degrees
  ASSERT_EQ(p.cases.size(), 12u);
  for (std::size_t c = 0; c < 12; ++c) {
    const auto& lv = design.cases[c].level_index;  // sea, dir, wind
    EXPECT_EQ(p.cases[c].group, lv[1]) << c;
    EXPECT_EQ(p.cases[c].colour, lv[0] * 2 + lv[2]) << c;
    EXPECT_EQ(p.cases[c].boxes.empty(), c == 5) << c;  // a failed case keeps its place without a box
  }
  EXPECT_NEAR(p.cases[1].boxes[0].median, 0.01 * 180 / 3.141592653589793, 1e-12);  // {0, 0.01, 0.02} rad
}

}  // namespace
}  // namespace marops::app
