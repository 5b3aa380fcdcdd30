// The measured directional spectrum file: reading (SI inside, missing values, errors that name file, line, column,
// value and expectation), the example file against the formula that generated it, and the discretisation into
// components (variance equal to the table's integral, draws inside the cells, heading offset, seeds).
#include "marops/models/ocean/directional_spectrum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "marops/core/error.hpp"
#include "marops/models/ocean/directional_components.hpp"
#include "marops/models/ocean/spectrum.hpp"
#include "ocean_test_angles.hpp"

using namespace marops::models::ocean;

namespace {
using ocean_test::deg;
using ocean_test::pi;

DirectionalSpectrumTable parse(const std::string& text) {
  std::istringstream in(text);
  return read_directional_spectrum(in, "test.csv");
}

// The message of the config error that reading text raises ("" when it reads).
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const marops::Error& e) {
    EXPECT_EQ(e.category(), marops::ErrorCategory::config);
    return e.what();
  }
  return "";
}

const std::string small =
    "# two windows, 3 frequencies, 4 directions\n"
    "start_s,frequency_hz,from_heading_0,from_heading_90,from_heading_180,from_heading_270\n"
    "0,0.1,1,0,0,0\n"
    "0,0.2,2,-999.99,0,0\n"
    "0,0.3,1,0,0,0\n"
    "60,0.1,0,0,0,1\n"
    "60,0.2,0,0,0,2\n"
    "60,0.3,0,0,0,1\n";
}  // namespace

TEST(DirectionalSpectrumFile, ReadsCellsInSiUnits) {
  const auto t = parse(small);
  EXPECT_EQ(t.reference, DirectionReference::heading);
  ASSERT_EQ(t.frequencies(), 3u);
  ASSERT_EQ(t.directions(), 4u);
  ASSERT_EQ(t.windows.size(), 2u);
  EXPECT_EQ(t.windows[1].start_s, 60.0);
  EXPECT_EQ(t.windows[0].missing_cells, 1u);
  EXPECT_EQ(t.windows[1].missing_cells, 0u);
  EXPECT_NEAR(t.omega_rad_s[1], 2.0 * pi * 0.2, 1e-15);
  // end cells extended by half the neighbour spacing: 0.05..0.15, 0.15..0.25, 0.25..0.35 Hz
  EXPECT_NEAR(t.omega_low[0], 2.0 * pi * 0.05, 1e-14);
  EXPECT_NEAR(t.omega_high[2], 2.0 * pi * 0.35, 1e-14);
  // direction cells 90 deg wide around the circle, the first from -45 deg
  EXPECT_NEAR(t.direction_low[0], -45.0 * deg, 1e-14);
  EXPECT_NEAR(t.direction_high[3], 315.0 * deg, 1e-14);
  // 1 m^2/(Hz deg) = 1 / (2 pi * pi/180) m^2 s/rad^2
  EXPECT_NEAR(t.density(0, 0, 0), 1.0 / (2.0 * pi * deg), 1e-12);
  // energies in m^2 are those of the file: E df d_deg = 1 * 0.1 * 90 etc.; missing counted as 0
  EXPECT_NEAR(t.cell_energy(0, 1, 0), 2.0 * 0.1 * 90.0, 1e-12);
  EXPECT_EQ(t.cell_energy(0, 1, 1), 0.0);
  EXPECT_NEAR(t.variance(0), (1 + 2 + 1) * 0.1 * 90.0, 1e-12);
  // mean directions: from the bow (0) turned by a heading of 30 deg; the second window from 270 deg relative
  EXPECT_NEAR(t.mean_direction_rad(0, 30.0 * deg), 30.0 * deg, 1e-12);
  EXPECT_NEAR(t.mean_direction_rad(1, 30.0 * deg), 300.0 * deg, 1e-12);
  EXPECT_EQ(t.window_at(-5.0), 0u);
  EXPECT_EQ(t.window_at(59.9), 0u);
  EXPECT_EQ(t.window_at(60.0), 1u);
  EXPECT_EQ(t.window_at(1e9), 1u);
}

TEST(DirectionalSpectrumFile, ErrorsNameFileLineColumnValueAndExpectation) {
  const std::string head = "start_s,frequency_hz,from_north_0,from_north_180\n";
  EXPECT_NE(error_of(head + "0,0.1,1,1\n0,0.2,-3,1\n").find("test.csv:3: column 3 (from_north_0): value -3: expected a "
                                                            "density in [0, 1000000]"),
            std::string::npos)
      << error_of(head + "0,0.1,1,1\n0,0.2,-3,1\n");
  EXPECT_NE(error_of(head + "0,0.1,1,1\n0,0.2,-999.99,-999.99\n").find("test.csv:3: column 3"), std::string::npos);
  EXPECT_NE(error_of(head + "0,0.1,1,1\n0,0.2,-999.99,-999.99\n").find("whole missing row is refused"),
            std::string::npos);
  EXPECT_NE(error_of(head + "0,0.2,1,1\n0,0.1,1,1\n").find("test.csv:3: column 2 (frequency_hz): value 0.1: expected "
                                                           "frequencies to increase"),
            std::string::npos);
  EXPECT_NE(error_of(head + "0,0.1,1,1\n0,0.2,1,1\n5,0.1,1,1\n5,0.3,1,1\n").find("test.csv:5: column 2 (frequency_hz): "
                                                                              "value 0.3: expected 0.2 Hz"),
            std::string::npos);
  EXPECT_NE(error_of(head + "5,0.1,1,1\n5,0.2,1,1\n0,0.1,1,1\n0,0.2,1,1\n").find("test.csv:4: column 1 (start_s)"),
            std::string::npos);
  EXPECT_NE(error_of(head + "0,0.1,1,1\n0,0.2,1,1\n5,0.1,1,1\n").find("has 1 frequencies, expected 2"),
            std::string::npos);
  EXPECT_NE(error_of("# c\nstart_s,frequency_hz,from_north_0,from_heading_180\n0,0.1,1,1\n0,0.2,1,1\n")
                .find("test.csv:2: column 4 (from_heading_180): every direction must have the reference"),
            std::string::npos);
  EXPECT_NE(error_of("start_s,frequency_hz,from_north_0,from_north_360\n0,0.1,1,1\n0,0.2,1,1\n")
                .find("column 4 (from_north_360): direction 360 deg: expected 0 <= direction < 360"),
            std::string::npos);
  EXPECT_NE(error_of("start_s,frequency_hz,from_north_0,north_90\n0,0.1,1,1\n0,0.2,1,1\n")
                .find("expected from_north_<degrees> or from_heading_<degrees>"),
            std::string::npos);
  EXPECT_NE(error_of("time,frequency_hz,from_north_0,from_north_90\n0,0.1,1,1\n0,0.2,1,1\n")
                .find("test.csv:1: column 1 (time): expected the name start_s"),
            std::string::npos);
  // the numeric-table rules: a non-number names line and column
  EXPECT_NE(error_of(head + "0,0.1,1,x\n0,0.2,1,1\n").find("test.csv:2:9"), std::string::npos);
  EXPECT_THROW(read_directional_spectrum("/nonexistent/marops_dirspec.csv"), marops::Error);
}

TEST(DirectionalSpectrumFile, ExampleFileIsTheDocumentedFormula) {
  // scenarios/data/example_directional_spectrum.csv: E(f, theta) = S_PM(f; Hs, Tp) D_cos2s(theta - theta_m; 10) pi/180
  // (m^2/(Hz deg)), printed to 6 significant digits, so each cell matches to 1e-5 relative (plus underflow at 1e-300).
  const auto t = read_directional_spectrum(std::string(MAROPS_SOURCE_DIR) + "/scenarios/data/example_directional_spectrum.csv");
  ASSERT_EQ(t.frequencies(), 32u);
  ASSERT_EQ(t.directions(), 36u);
  ASSERT_EQ(t.windows.size(), 2u);
  EXPECT_EQ(t.windows[1].missing_cells, 1u);
  const double hs[2] = {2.0, 2.2}, tp[2] = {9.0, 9.5}, mean[2] = {200.0, 210.0};
  for (std::size_t w = 0; w < 2; ++w) {
    for (std::size_t i = 0; i < 32; ++i) {
      for (std::size_t j = 0; j < 36; ++j) {
        const double f = 0.04 + 0.01 * static_cast<double>(i);
        // S_PM in Hz from the rad/s form: S(f) = 2 pi S(omega)
        const double s_f = 2.0 * pi * pierson_moskowitz_density(2.0 * pi * f, hs[w], tp[w]);
        const double expected = s_f * spreading_density(Spreading::cos_2s, std::remainder((10.0 * j - mean[w]) * deg, 2.0 * pi), 10.0) * deg;
        const double got = t.density(w, i, j) * 2.0 * pi * deg;  // back to m^2/(Hz deg)
        if (w == 1 && i == 26 && j == 9) {
          EXPECT_EQ(got, 0.0);  // the missing cell
          continue;
        }
        EXPECT_NEAR(got, expected, 1e-5 * expected + 1e-300) << w << " " << i << " " << j;
      }
    }
    // the mean direction of the table is theta_m (the spreading is symmetric about a cell centre)
    EXPECT_NEAR(t.mean_direction_rad(w, 0.0), mean[w] * deg, 1e-6);
  }
  // the window's integral is close to Hs^2/16 less the PM tail outside 0.035..0.355 Hz (2.3 % for Tp 9 s, computed
  // from the closed-form CDF exp(-5/4 (fp/f)^4) of PM: tail above 0.355 Hz = 1 - exp(-1.25 (0.111/0.355)^4) = 1.2 %,
  // plus the midpoint rule on 0.01 Hz cells), asserted within 4 %.
  EXPECT_NEAR(t.variance(0) / (2.0 * 2.0 / 16.0), 1.0, 0.04);
}

TEST(DirectionalComponents, VarianceEqualsTheTableIntegralAndDrawsStayInTheirCells) {
  const auto t = parse(small);
  for (int per_cell : {1, 3}) {
    std::mt19937_64 rng(7);
    DirectionalDiscretisation settings;
    settings.components_per_cell = per_cell;
    settings.heading_rad = 100.0 * deg;
    const auto c = discretise_directional_window(t, 0, settings, rng);
    ASSERT_EQ(c.size(), static_cast<std::size_t>(3 * per_cell));  // three cells carry energy
    double variance = 0.0;
    for (const auto& k : c) {
      variance += 0.5 * k.amplitude_m * k.amplitude_m;
      // all energy is in the bow cell, -45..45 deg, turned by the heading 100 deg: 55..145 deg from north
      EXPECT_GE(k.direction_from_rad, 55.0 * deg - 1e-12);
      EXPECT_LE(k.direction_from_rad, 145.0 * deg + 1e-12);
      EXPECT_GE(k.omega_rad_s, 2.0 * pi * 0.05);
      EXPECT_LE(k.omega_rad_s, 2.0 * pi * 0.35);
      EXPECT_GE(k.phase_rad, 0.0);
      EXPECT_LT(k.phase_rad, 2.0 * pi);
    }
    EXPECT_NEAR(variance, t.variance(0), 1e-12 * t.variance(0));
    // no two frequencies alike
    for (std::size_t a = 0; a < c.size(); ++a) {
      for (std::size_t b = a + 1; b < c.size(); ++b) EXPECT_NE(c[a].omega_rad_s, c[b].omega_rad_s);
    }
  }
  // same seed: same components, bit for bit; other seed: other frequencies
  std::mt19937_64 r1(3), r2(3), r3(4);
  const auto c1 = discretise_directional_window(t, 1, {}, r1), c2 = discretise_directional_window(t, 1, {}, r2),
             c3 = discretise_directional_window(t, 1, {}, r3);
  ASSERT_EQ(c1.size(), c2.size());
  for (std::size_t k = 0; k < c1.size(); ++k) {
    EXPECT_EQ(c1[k].omega_rad_s, c2[k].omega_rad_s);
    EXPECT_EQ(c1[k].direction_from_rad, c2[k].direction_from_rad);
    EXPECT_NE(c1[k].omega_rad_s, c3[k].omega_rad_s);
  }
  std::mt19937_64 rng(1);
  EXPECT_THROW(discretise_directional_window(t, 2, {}, rng), marops::Error);
  EXPECT_THROW(discretise_directional_window(t, 0, {0, 0.0}, rng), marops::Error);
}
