// Offsets reader: the format, missing cells, error messages naming file, line and column, and the write round trip.
#include "marops/models/seakeeping/hull_offsets.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "marops/core/error.hpp"

using namespace marops::models::seakeeping;

namespace {
std::string offsets_error_of(const std::string& text) {
  try {
    parse_hull_offsets_csv(text, "hull.csv");
  } catch (const marops::Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(HullOffsets, ReadsStationsWaterlinesAndMissingCells) {
  const auto hull = parse_hull_offsets_csv("# comment\nz \\ x,0,1,2\n0,,0.5,0\n1.5,1,2,\n", "hull.csv");
  ASSERT_EQ(hull.stations_m.size(), 3u);
  ASSERT_EQ(hull.waterlines_m.size(), 2u);
  EXPECT_DOUBLE_EQ(hull.waterlines_m[1], 1.5);
  EXPECT_FALSE(hull.has_hull(0, 0));
  EXPECT_TRUE(hull.has_hull(0, 2));
  EXPECT_FALSE(hull.has_hull(1, 2));
  EXPECT_DOUBLE_EQ(hull.half_breadth_m[1][1], 2.0);
  // Linear in z, a missing cell counts as zero width.
  EXPECT_DOUBLE_EQ(hull.half_breadth_at(1, 0.75), 1.25);
  EXPECT_DOUBLE_EQ(hull.half_breadth_at(0, 0.75), 0.5);
  EXPECT_DOUBLE_EQ(hull.max_half_breadth_m(), 2.0);
}

TEST(HullOffsets, ErrorsNameFileLineAndColumn) {
  EXPECT_EQ(offsets_error_of("z,0,1\n0,1,abc\n"),
            "hull offsets: hull.csv:2: column 3: expected a half-breadth in m or an "
            "empty cell, found 'abc'");
  EXPECT_EQ(offsets_error_of("z,0,1\n0,1\n"),
            "hull offsets: hull.csv:2: column 2: expected 3 cells (waterline and one per station), found 2");
  EXPECT_EQ(offsets_error_of("z,0,0\n"), "hull offsets: hull.csv:1: column 3: stations must increase");
  EXPECT_EQ(offsets_error_of("z,0,1\n1,1,1\n0.5,1,1\n"), "hull offsets: hull.csv:3: column 1: waterlines must increase");
  EXPECT_EQ(offsets_error_of("z,0,1\n0,1,-1\n1,1,1\n"),
            "hull offsets: hull.csv:2: column 3: half-breadth must be >= 0, found -1");
  EXPECT_EQ(offsets_error_of("z,0,1\n0,1,1\n"), "hull offsets: hull.csv: needs at least two waterlines");
  try {
    read_hull_offsets_csv("/nonexistent/hull.csv");
    FAIL();
  } catch (const marops::Error& e) {
    EXPECT_EQ(e.category(), marops::ErrorCategory::io);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/hull.csv"), std::string::npos);
  }
}

TEST(HullOffsets, WriteReadRoundTripIsExact) {
  HullOffsets hull;
  hull.stations_m = {0.0, 0.1, 1.0 / 3.0};
  hull.waterlines_m = {0.0, 2.0 / 7.0};
  hull.half_breadth_m = {{std::nan(""), 0.0, 1e-3 / 3.0}, {4.8051, std::nan(""), 2.0 / 3.0}};
  const auto back = parse_hull_offsets_csv(format_hull_offsets_csv(hull), "written");
  ASSERT_EQ(back.stations_m, hull.stations_m);
  ASSERT_EQ(back.waterlines_m, hull.waterlines_m);
  for (std::size_t w = 0; w < 2; ++w) {
    for (std::size_t s = 0; s < 3; ++s) {
      ASSERT_EQ(back.has_hull(w, s), hull.has_hull(w, s));
      if (hull.has_hull(w, s)) {
        EXPECT_EQ(back.half_breadth_m[w][s], hull.half_breadth_m[w][s]);
      }
    }
  }
}

TEST(HullOffsets, ReadsTheGunnerusTable) {
  const auto hull = read_hull_offsets_csv(std::string(MAROPS_SOURCE_DIR) + "/scenarios/data/gunnerus_hull_offsets.csv");
  EXPECT_EQ(hull.stations_m.size(), 64u);
  EXPECT_EQ(hull.waterlines_m.size(), 16u);
  EXPECT_DOUBLE_EQ(hull.stations_m.back(), 36.25);
  EXPECT_DOUBLE_EQ(hull.waterlines_m.back(), 7.5);
  EXPECT_NEAR(hull.max_half_breadth_m(), 4.8051, 1e-12);
}
