// WAMIT .1/.3/.hst: a hand-written file with known dimensional values, axis conversion, and write-read round trips.
#include "marops/models/seakeeping/wamit_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "database_fixture.hpp"
#include "marops/core/error.hpp"

using namespace marops::models::seakeeping;

namespace {
const double pi = 3.14159265358979323846;
}

TEST(WamitFormat, HandWrittenFilesGiveKnownValues) {
  WamitOptions o;
  o.length_scale_m = 2.0;
  o.water_density_kg_m3 = 1000.0;
  o.gravity_m_s2 = 9.81;
  HydroDatabase db;
  // Periods 2 pi (w = 1) and pi (w = 2); the limits -1 (w = 0) and 0 (w = inf) without damping.
  parse_wamit_1(
      " WAMIT .1 written by hand\n"
      " -1.000000E+00  3  3  1.200000E+00\n"
      "  0.000000E+00  3  3  8.000000E-01\n"
      "  6.283185E+00  3  3  1.000000E+00  5.000000E-01\n"
      "  6.283185E+00  3  5  2.000000E-01  1.000000E-01\n"
      "  3.141593E+00  3  3  9.000000E-01  7.000000E-01\n"
      "  3.141593E+00  2  4  3.000000E-01  4.000000E-01\n",
      "hand.1", o, db);
  ASSERT_EQ(db.frequency_count(), 2u);
  // Periods with 7 digits: frequencies within 1e-6.
  EXPECT_NEAR(db.frequencies_rad_s[0], 1.0, 1e-6);
  EXPECT_NEAR(db.frequencies_rad_s[1], 2.0, 2e-6);
  const double w1 = db.frequencies_rad_s[0], w2 = db.frequencies_rad_s[1];
  // A33 = Abar rho L^3; B33 = Bbar rho w L^3; heave changes sign twice (z up -> down): unchanged.
  EXPECT_NEAR(db.added_mass[0](2, 2), 1.0 * 1000 * 8, 1e-9);
  EXPECT_NEAR(db.damping[0](2, 2), 0.5 * 1000 * w1 * 8, 1e-9);
  EXPECT_NEAR(db.damping[1](2, 2), 0.7 * 1000 * w2 * 8, 1e-9);
  // A35: one rotational index, L^4; heave and pitch both flip: sign +.
  EXPECT_NEAR(db.added_mass[0](2, 4), 0.2 * 1000 * 16, 1e-9);
  EXPECT_NEAR(db.damping[0](2, 4), 0.1 * 1000 * w1 * 16, 1e-9);
  // A24: sway flips, roll does not: sign -.
  EXPECT_NEAR(db.added_mass[1](1, 3), -0.3 * 1000 * 16, 1e-9);
  EXPECT_NEAR(db.damping[1](1, 3), -0.4 * 1000 * w2 * 16, 1e-9);
  EXPECT_EQ(db.added_mass[0](0, 0), 0.0);  // omitted entries are zero
  ASSERT_TRUE(db.added_mass_zero && db.added_mass_infinite);
  EXPECT_NEAR((*db.added_mass_zero)(2, 2), 1.2 * 8000, 1e-9);
  EXPECT_NEAR((*db.added_mass_infinite)(2, 2), 0.8 * 8000, 1e-9);

  // .3: WAMIT BETA = 90 deg travels towards +y (port) = the body heading 270 deg (towards port, from starboard).
  parse_wamit_3(
      "  6.283185E+00  90.0  2  5.590170E-01  -26.565051  5.000000E-01  -2.500000E-01\n"
      "  6.283185E+00  90.0  4  1.000000E-01    0.000000  1.000000E-01   0.000000E+00\n"
      "  3.141593E+00  90.0  3  2.000000E-01    0.000000  2.000000E-01   0.000000E+00\n",
      "hand.3", o, db);
  ASSERT_EQ(db.heading_count(), 1u);
  EXPECT_NEAR(db.headings_rad[0], 1.5 * pi, 1e-12);
  const double rg = 1000 * 9.81;
  EXPECT_NEAR(db.excitation[db.at(0, 0)][1].real(), -0.5 * rg * 4, 1e-9);  // sway flips
  EXPECT_NEAR(db.excitation[db.at(0, 0)][1].imag(), 0.25 * rg * 4, 1e-9);
  EXPECT_NEAR(db.excitation[db.at(0, 0)][3].real(), 0.1 * rg * 8, 1e-9);   // moment: L^3
  EXPECT_NEAR(db.excitation[db.at(0, 1)][2].real(), -0.2 * rg * 4, 1e-9);  // heave flips

  // .hst: C33 L^2, C35 L^3 (sign + after two flips), C44 L^4.
  parse_wamit_hst("  3  3  1.5\n  3  5  -0.3\n  5  3  -0.3\n  4  4  0.7\n", "hand.hst", o, db);
  EXPECT_NEAR(db.restoring(2, 2), 1.5 * rg * 4, 1e-9);
  EXPECT_NEAR(db.restoring(2, 4), -0.3 * rg * 8, 1e-9);
  EXPECT_NEAR(db.restoring(3, 3), 0.7 * rg * 16, 1e-9);
  db.validate("hand");
}

TEST(WamitFormat, ErrorsNameFileLineAndColumn) {
  WamitOptions o;
  HydroDatabase db;
  auto error_1 = [&](const std::string& text) {
    try {
      parse_wamit_1(text, "x.1", o, db);
    } catch (const marops::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_1("1.0 3 3 1.0 abc\n"), "WAMIT .1: x.1:1: column 5: expected a number, found 'abc'");
  EXPECT_EQ(error_1("1.0 7 3 1.0 2.0\n"),
            "WAMIT .1: x.1:1: column 2: DOF index must be 1..6 (a single body), found 7.000000");
  EXPECT_EQ(error_1("1.0 3 3 1.0 2.0\n1.0 3 3 1.0 2.0\n"), "WAMIT .1: x.1:2: entry (3, 3) repeated for this period");
  EXPECT_EQ(error_1("-2.0 3 3 1.0\n"),
            "WAMIT .1: x.1:1: column 1: period must be > 0, 0 (infinite frequency) or -1 (zero frequency)");
  EXPECT_EQ(error_1("1.0 3 3\n"), "WAMIT .1: x.1:1: expected 4 to 5 columns, found 3");
}

TEST(WamitFormat, WriteReadRoundTrip) {
  for (bool axes : {true, false}) {
    WamitOptions o;
    o.length_scale_m = 33.9;
    o.to_body_axes = axes;
    const auto db = fixture::sample_database(true);
    const std::string stem = ::testing::TempDir() + "/marops_wamit_test";
    write_wamit(db, stem, o);
    const auto back = read_wamit(stem, o);
    for (const char* ext : {".1", ".3", ".hst"}) std::remove((stem + ext).c_str());
    // 16 significant digits in the files; the period <-> frequency conversion adds a few ulps.
    const double tol = 1e-13;
    ASSERT_EQ(back.frequency_count(), db.frequency_count());
    ASSERT_EQ(back.heading_count(), db.heading_count());
    for (std::size_t f = 0; f < db.frequency_count(); ++f) {
      EXPECT_NEAR(back.frequencies_rad_s[f], db.frequencies_rad_s[f], tol);
      EXPECT_LT((back.added_mass[f] - db.added_mass[f]).norm(), tol * db.added_mass[f].norm());
      EXPECT_LT((back.damping[f] - db.damping[f]).norm(), tol * db.damping[f].norm());
    }
    for (std::size_t h = 0; h < db.heading_count(); ++h) EXPECT_NEAR(back.headings_rad[h], db.headings_rad[h], 1e-12);
    for (std::size_t k = 0; k < db.excitation.size(); ++k)
      EXPECT_LT((back.excitation[k] - db.excitation[k]).norm(), tol * db.excitation[k].norm());
    EXPECT_LT((back.restoring - db.restoring).norm(), tol * db.restoring.norm());
    EXPECT_LT((*back.added_mass_zero - *db.added_mass_zero).norm(), tol * db.added_mass_zero->norm());
    EXPECT_LT((*back.added_mass_infinite - *db.added_mass_infinite).norm(), tol * db.added_mass_infinite->norm());
  }
}
