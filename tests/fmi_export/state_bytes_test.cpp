// A component's saved state as bytes (fmi2SerializeFMUstate) and back: equal, and refused when cut or extended.
#include <gtest/gtest.h>

#include <cmath>

#include "marops/core/error.hpp"
#include "marops/fmi_export/state_bytes.hpp"

namespace {

using namespace marops;

ComponentState sample() {
  ComponentState s;
  s.type_name = "MassSpringDamper";
  s.entries = {{"x", StateKind::real, 0, 2}, {"n", StateKind::integer, 0, 1}, {"rng", StateKind::text, 0, 1},
               {"fmu", StateKind::opaque, 0, 1}};
  s.reals = {0.1 + 0.2, -0.0};
  s.integers = {-5};
  s.strings = {"engine state 1 2 3"};
  s.opaque = {{0, 255, 7}};
  return s;
}

TEST(FmiExportStateBytes, RoundTrips) {
  const ComponentState s = sample();
  const std::vector<char> bytes = fmi_export::state_bytes(s);
  const ComponentState back = fmi_export::state_from_bytes(bytes.data(), bytes.size());
  EXPECT_EQ(back.type_name, s.type_name);
  ASSERT_EQ(back.entries.size(), s.entries.size());
  for (std::size_t i = 0; i < s.entries.size(); ++i) {
    EXPECT_EQ(back.entries[i].name, s.entries[i].name);
    EXPECT_EQ(back.entries[i].kind, s.entries[i].kind);
    EXPECT_EQ(back.entries[i].offset, s.entries[i].offset);
    EXPECT_EQ(back.entries[i].count, s.entries[i].count);
  }
  EXPECT_EQ(back.reals, s.reals);
  EXPECT_TRUE(std::signbit(back.reals[1]));
  EXPECT_EQ(back.integers, s.integers);
  EXPECT_EQ(back.strings, s.strings);
  EXPECT_EQ(back.opaque, s.opaque);
}

TEST(FmiExportStateBytes, CutOrExtendedBytesAreRefused) {
  std::vector<char> bytes = fmi_export::state_bytes(sample());
  EXPECT_THROW(fmi_export::state_from_bytes(bytes.data(), bytes.size() - 1), Error);
  bytes.push_back(0);
  EXPECT_THROW(fmi_export::state_from_bytes(bytes.data(), bytes.size()), Error);
}

}  // namespace
