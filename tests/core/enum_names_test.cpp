// The enum name tables (marops/core/enum_names.hpp): every value's name reads back to the value, unknown names and
// values are refused, and the list of names is what an error shows.
#include "marops/core/enum_names.hpp"

#include <gtest/gtest.h>

#include "marops/core/component.hpp"
#include "marops/core/variable.hpp"

namespace marops {

namespace {
template <class Table>
void expect_round_trip(const Table& table) {
  for (const auto& [value, name] : table) {
    EXPECT_STREQ(name_of(table, value), name);
    ASSERT_TRUE(value_named(table, name).has_value()) << name;
    EXPECT_EQ(*value_named(table, name), value) << name;
  }
}
}  // namespace

TEST(EnumNames, EveryNameReadsBackToItsValue) {
  expect_round_trip(variable_type_names);
  expect_round_trip(causality_names);
  expect_round_trip(variability_names);
  expect_round_trip(state_kind_names);
}

TEST(EnumNames, ToStringReadsTheTables) {
  EXPECT_STREQ(to_string(VariableType::boolean), "boolean");
  EXPECT_STREQ(to_string(Causality::parameter), "parameter");
  EXPECT_STREQ(to_string(Variability::tunable), "tunable");
  EXPECT_STREQ(to_string(StateKind::opaque), "opaque");
}

TEST(EnumNames, RefusesUnknownNamesAndValues) {
  EXPECT_FALSE(value_named(causality_names, "Output").has_value());
  EXPECT_FALSE(value_named(causality_names, "").has_value());
  EXPECT_STREQ(name_of(causality_names, static_cast<Causality>(99)), "?");
  EXPECT_EQ(all_names(causality_names), "parameter, input, output, local");
}

}  // namespace marops
