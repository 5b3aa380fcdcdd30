#include "marops/core/number_text.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using marops::parse_finite_number;

// Accepted fields give exactly the double std::stod reads from them (the readers' former rule), bit for bit.
TEST(NumberText, AcceptsWholeFiniteNumbers) {
  for (const std::string text : {"7", "-2.5", "+0.25", "1e-3", "6.02214076E23", "0", "-0", "0.1", ".5", "5.",
                                 "1.7976931348623157e308"}) {
    const auto v = parse_finite_number(text);
    ASSERT_TRUE(v.has_value()) << text;
    EXPECT_EQ(*v, std::stod(text)) << text;
  }
}

TEST(NumberText, RefusesAnythingElse) {
  for (const std::string text : {"", "abc", "1.5x", "1,5", "x1", "-", "e5", "inf", "-inf", "nan", "NaN", "1e400",
                                 "-1e400", "1e-400"}) {
    EXPECT_FALSE(parse_finite_number(text).has_value()) << "'" << text << "'";
  }
}

}  // namespace
