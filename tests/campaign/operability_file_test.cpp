// Operation files (`marops operability`, docs/campaigns.md "Operability"): read, and refused naming the file, the
// JSON path, the value and what was expected.
#include <gtest/gtest.h>

#include <string>

#include "../common/error_message.hpp"
#include "marops/core/error.hpp"
#include "operability_file.hpp"

namespace marops::app {
namespace {

// A valid operation with one field replaced: key -> JSON text (the key removed when the text is empty).
std::string operation(const std::string& key = "", const std::string& value = "") {
  std::vector<std::pair<std::string, std::string>> fields = {
      {"scenario", R"("../x.json")"},
      {"duration_s", "60"},
      {"statistics_from_s", "20"},
      {"set", R"({"dp.enable": true})"},
      {"sea_state", R"({"hs": ["v.hs"], "tp": ["v.tp"], "heading": ["v.dir", "w.dir"]})"},
      {"grid", R"({"tp_s": [6, 9], "headings_deg": [0, 90, 180]})"},
      {"seeds", "3"},
      {"decide_on", R"("confidence_bound")"},
      {"hs_search", R"({"min_m": 0.5, "max_m": 4, "tolerance_m": 0.25})"},
      {"criteria", R"([{"name": "roll", "variable": "v.roll", "statistic": "mpm", "at_most": 4, "scale": 0.5,
                        "duration_s": 600},
                       {"name": "slack", "variable": "c.T", "statistic": "min", "at_least": 2000},
                       {"name": "above", "variable": "v.roll", "statistic": "exceed", "level": 2, "scale": 0.5,
                        "at_most": 0.1},
                       {"name": "q", "variable": "c.T", "statistic": "quantile", "quantile": 0.99, "at_most": 1e5}])"}};
  std::string text = "{";
  bool found = key.empty();
  for (auto& [k, v] : fields) {
    if (k == key) {
      found = true;
      if (value.empty()) continue;
      v = value;
    }
    text += (text.size() > 1 ? ", " : "") + ("\"" + k + "\": " + v);
  }
  if (!found) text += ", \"" + key + "\": " + value;
  return text + "}";
}

std::string operation_error_of(const std::string& text) {
  return test_support::error_message([&] { parse_operation(text, "op/side.json"); }, ErrorCategory::config);
}

#define EXPECT_CONTAINS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST(OperabilityFile, AValidOperationIsRead) {
  const Operation op = parse_operation(operation(), "op/side.json");
  EXPECT_EQ(op.scenario, "op/../x.json");
  EXPECT_EQ(op.duration_s, 60.0);
  EXPECT_EQ(op.statistics_from_s, 20.0);
  ASSERT_EQ(op.fixed_sets.size(), 1u);
  EXPECT_EQ(op.fixed_sets[0].text, "true");
  EXPECT_EQ(op.heading_variables, (std::vector<std::string>{"v.dir", "w.dir"}));
  EXPECT_EQ(op.heading_origins[1], "op/side.json: /sea_state/heading/1");
  EXPECT_EQ(op.tp_s, (std::vector<double>{6, 9}));
  EXPECT_EQ(op.headings_deg, (std::vector<double>{0, 90, 180}));
  EXPECT_EQ(op.seeds, (std::vector<std::uint64_t>{0, 1, 2}));
  EXPECT_EQ(op.decision, Decision::confidence_bound);
  EXPECT_EQ(op.hs.tolerance_m, 0.25);
  ASSERT_EQ(op.criteria.size(), 4u);
  EXPECT_EQ(op.criteria[0].limit, 2.0);  // 4 x scale 0.5
  EXPECT_EQ(op.criteria[0].mpm_duration_s, 600.0);
  EXPECT_FALSE(op.criteria[1].at_most);
  EXPECT_EQ(op.criteria[2].level, 1.0);  // the level is scaled, the fraction is not
  EXPECT_EQ(op.criteria[2].limit, 0.1);
  EXPECT_EQ(op.criteria[3].quantile, 0.99);
  EXPECT_EQ(parse_operation(operation("decide_on", ""), "o.json").decision, Decision::mean);  // the default
}

TEST(OperabilityFile, BadFieldsAreNamedWithPathValueAndExpectation) {
  EXPECT_CONTAINS(operation_error_of(operation("colour", "1")), "op/side.json: /colour");
  EXPECT_CONTAINS(operation_error_of(operation("scenario", "")), "op/side.json: /");
  EXPECT_CONTAINS(operation_error_of(operation("scenario", "")), "scenario");
  EXPECT_CONTAINS(operation_error_of(operation("grid", R"({"tp_s": [6, -1], "headings_deg": [0]})")),
                  "op/side.json: /grid/tp_s/1: expected a peak period in s (> 0), got number -1");
  EXPECT_CONTAINS(operation_error_of(operation("grid", R"({"tp_s": [6, 6], "headings_deg": [0]})")),
                  "/grid/tp_s/1: expected a value not given before");
  EXPECT_CONTAINS(operation_error_of(operation("grid", R"({"tp_s": [], "headings_deg": [0]})")), "/grid/tp_s: expected a non-empty array");
  EXPECT_CONTAINS(operation_error_of(operation("grid", R"({"tp_s": [6], "headings_deg": ["north"]})")),
                  "/grid/headings_deg/0: expected a heading in degrees, got string");
  EXPECT_CONTAINS(operation_error_of(operation("hs_search", R"({"min_m": 2, "max_m": 1, "tolerance_m": 0.1})")),
                  "op/side.json: /hs_search/max_m: expected a significant wave height above min_m (2), got number 1");
  EXPECT_CONTAINS(operation_error_of(operation("hs_search", R"({"min_m": 1, "max_m": 2, "tolerance_m": 3})")),
                  "/hs_search/tolerance_m: expected a positive tolerance below the range's width (1 m), got number 3");
  EXPECT_CONTAINS(operation_error_of(operation("hs_search", R"({"min_m": -1, "max_m": 2, "tolerance_m": 0.1})")),
                  "/hs_search/min_m: expected a significant wave height >= 0 m, got number -1");
  EXPECT_CONTAINS(operation_error_of(operation("sea_state", R"({"hs": [], "tp": ["v.tp"], "heading": ["v.d"]})")),
                  "/sea_state/hs: expected a non-empty array of variable names");
  EXPECT_CONTAINS(operation_error_of(operation("seeds", "0")), "/seeds: expected a number of replications");
  EXPECT_CONTAINS(operation_error_of(operation("seeds", "1")), "/seeds: expected at least 2 seeds for decide_on confidence_bound");
  EXPECT_CONTAINS(operation_error_of(operation("decide_on", R"("median")")), "/decide_on: expected mean or confidence_bound, got string \"median\"");
  EXPECT_CONTAINS(operation_error_of(operation("confidence", "1.5")), "/confidence: expected a confidence level between 0 and 1");
  EXPECT_CONTAINS(operation_error_of(operation("criteria", "[]")), "/criteria: expected a non-empty array of criteria");
}

TEST(OperabilityFile, BadCriteriaAreNamedWithPathValueAndExpectation) {
  const auto criterion = [](const std::string& body) { return operation_error_of(operation("criteria", "[" + body + "]")); };
  EXPECT_CONTAINS(criterion(R"({"name": "r", "variable": "v.roll", "statistic": "largest", "at_most": 1})"),
                  "op/side.json: /criteria/0/statistic: expected mean, std, min, p25, median, p75, max, quantile, up_rate, "
                  "significant, mpm, exceed or up_rate_above, got string \"largest\"");
  EXPECT_CONTAINS(criterion(R"({"name": "r", "variable": "v.roll", "statistic": "max"})"),
                  "/criteria/0: expected a criterion with exactly one of at_most and at_least");
  EXPECT_CONTAINS(criterion(R"({"name": "r", "variable": "v.roll", "statistic": "max", "at_most": 1, "at_least": 0})"),
                  "/criteria/0: expected a criterion with exactly one of at_most and at_least");
  EXPECT_CONTAINS(criterion(R"({"name": "r", "variable": "v.*", "statistic": "max", "at_most": 1})"),
                  "/criteria/0/variable: expected one variable name, not a pattern, got string \"v.*\"");
  EXPECT_CONTAINS(criterion(R"({"name": "r", "variable": "v.roll", "statistic": "exceed", "at_most": 0.1})"),
                  "/criteria/0: ");
  EXPECT_CONTAINS(criterion(R"({"name": "r", "variable": "v.roll", "statistic": "exceed", "at_most": 0.1})"), "level");
  EXPECT_CONTAINS(criterion(R"({"name": "r", "variable": "v.roll", "statistic": "exceed", "level": 1, "at_most": 2})"),
                  "/criteria/0/at_most: expected a limit on the fraction of time above the level (0 to 1), got number 2");
  EXPECT_CONTAINS(criterion(R"({"name": "r", "variable": "v.roll", "statistic": "max", "level": 1, "at_most": 2})"),
                  "/criteria/0/level: 'level' is only for the statistic exceed or up_rate_above, not max");
  EXPECT_CONTAINS(criterion(R"({"name": "r", "variable": "v.roll", "statistic": "max", "duration_s": 60, "at_most": 2})"),
                  "/criteria/0/duration_s: 'duration_s' is only for the statistic mpm, not max");
  EXPECT_CONTAINS(criterion(R"({"name": "r", "variable": "v.roll", "statistic": "quantile", "quantile": 2, "at_most": 2})"),
                  "/criteria/0/quantile: expected a fraction from 0 to 1, got number 2");
  EXPECT_CONTAINS(criterion(R"({"name": "r s", "variable": "v.roll", "statistic": "max", "at_most": 2})"),
                  "/criteria/0/name: expected a name of letters, digits");
  EXPECT_CONTAINS(criterion(R"({"name": "r", "variable": "v.roll", "statistic": "max", "at_most": 2},
                               {"name": "r", "variable": "v.pitch", "statistic": "max", "at_most": 2})"),
                  "/criteria/1/name: expected a criterion name not given before, got string \"r\"");
  EXPECT_CONTAINS(criterion(R"({"name": "a", "variable": "v.roll", "statistic": "mpm", "at_most": 2, "duration_s": 60},
                               {"name": "b", "variable": "v.roll", "statistic": "mpm", "at_most": 3})"),
                  "/criteria/1: expected the same duration_s as the other mpm criterion on v.roll (op/side.json: /criteria/0)");
  EXPECT_CONTAINS(criterion(R"({"name": "r", "variable": "v.roll", "statistic": "max", "at_most": 1, "scale": 0})"),
                  "/criteria/0/scale: expected a scale != 0, got number 0");
}

}  // namespace
}  // namespace marops::app
