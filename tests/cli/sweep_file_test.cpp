#include "sweep_file.hpp"

#include <gtest/gtest.h>

#include <string>

#include "../common/error_message.hpp"
#include "marops/config/json_reader.hpp"
#include "marops/core/error.hpp"

namespace marops::app {
namespace {

std::string error_of(const std::string& text) {
  return test_support::error_message([&] { parse_sweep(text, "sweeps/s.json"); }, ErrorCategory::config);
}

const std::string head = R"({"scenario": "x.json", "statistics": ["a.b"], "factors": [)";

TEST(SweepFile, ReadsFactorsInOrderAndScalesLevels) {
  const Sweep s = parse_sweep(head + R"({"name": "d", "set": ["a.u", "a.v"], "scale": 2,
                                        "levels": {"z": [1, 2], "a": 3}}]})",
                              "sweeps/s.json");
  EXPECT_EQ(s.scenario, "sweeps/x.json");  // relative to the sweep file
  ASSERT_EQ(s.factors.size(), 1u);
  ASSERT_EQ(s.factors[0].levels.size(), 2u);
  EXPECT_EQ(s.factors[0].levels[0].first, "z");  // the order written, not sorted
  EXPECT_EQ(s.factors[0].levels[0].second, (std::vector<double>{2.0, 4.0}));
  EXPECT_EQ(s.factors[0].levels[1].second, (std::vector<double>{6.0, 6.0}));
}

TEST(SweepFile, RefusalsNameFileAndPath) {
  EXPECT_EQ(error_of(R"({"scenario": "x.json", "statistics": [], "factors": []})"),
            "sweeps/s.json: /statistics: expected a non-empty array of variable names, got an array");
  EXPECT_NE(error_of(head + R"({"name": "d", "set": ["a.u"], "levels": {"l": [1, 2]}}]})")
                .find("sweeps/s.json: /factors/0/levels/l: expected a number or an array of 1 numbers"),
            std::string::npos);
  EXPECT_NE(error_of("{\"scenario\": ").find("sweeps/s.json:1:14: invalid JSON"), std::string::npos);
}

// Found while writing the sweep fuzzer's checks (tests/fuzz/sweep_fuzz.cpp now aborts on it): a finite level times a finite scale overflowed to inf, which reached the
// scenario as the text "inf" and was refused there as if the variable's name were wrong. Now refused at the level.
TEST(SweepFile, FuzzScaledLevelThatOverflowsIsRefusedAtTheLevel) {
  const std::string message =
      error_of(head + R"({"name": "d", "set": ["a.u"], "scale": 1e300, "levels": {"big": 1e300}}]})");
  EXPECT_NE(message.find("sweeps/s.json: /factors/0/levels/big: expected levels whose values times the scale"),
            std::string::npos)
      << message;
}

}  // namespace
}  // namespace marops::app
