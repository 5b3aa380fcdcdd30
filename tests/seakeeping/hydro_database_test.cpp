// The database's own file format: exact round trip, error messages, validation and the content hash.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "database_fixture.hpp"
#include "marops/core/error.hpp"
#include "marops/models/seakeeping/hydro_database_io.hpp"
#include "marops/models/seakeeping/motion_rao.hpp"
#include "marops/models/seakeeping/wamit_io.hpp"

using namespace marops::models::seakeeping;

namespace {

void expect_identical(const HydroDatabase& a, const HydroDatabase& b) {
  EXPECT_EQ(a.water_density_kg_m3, b.water_density_kg_m3);
  EXPECT_EQ(a.gravity_m_s2, b.gravity_m_s2);
  EXPECT_EQ(a.length_reference_m, b.length_reference_m);
  EXPECT_EQ(a.reference_point_m, b.reference_point_m);
  EXPECT_EQ(a.forward_speed_m_s, b.forward_speed_m_s);
  EXPECT_EQ(a.frequencies_rad_s, b.frequencies_rad_s);
  EXPECT_EQ(a.headings_rad, b.headings_rad);
  EXPECT_EQ(a.restoring, b.restoring);
  ASSERT_EQ(a.added_mass_zero.has_value(), b.added_mass_zero.has_value());
  if (a.added_mass_zero) {
    EXPECT_EQ(*a.added_mass_zero, *b.added_mass_zero);
  }
  ASSERT_EQ(a.added_mass_infinite.has_value(), b.added_mass_infinite.has_value());
  if (a.added_mass_infinite) {
    EXPECT_EQ(*a.added_mass_infinite, *b.added_mass_infinite);
  }
  EXPECT_EQ(a.added_mass, b.added_mass);
  EXPECT_EQ(a.damping, b.damping);
  EXPECT_EQ(a.excitation, b.excitation);
  EXPECT_EQ(a.mean_drift, b.mean_drift);
  EXPECT_EQ(a.motion_rao, b.motion_rao);
  EXPECT_EQ(a.content_hash, b.content_hash);
  ASSERT_EQ(a.viscous_roll_damping.has_value(), b.viscous_roll_damping.has_value());
  if (a.viscous_roll_damping) {
    EXPECT_EQ(a.viscous_roll_damping->linear_n_m_s, b.viscous_roll_damping->linear_n_m_s);
    EXPECT_EQ(a.viscous_roll_damping->quadratic_kg_m2, b.viscous_roll_damping->quadratic_kg_m2);
  }
}

std::string database_error_of(const std::string& text) {
  try {
    parse_hydro_database(text, "db.txt");
  } catch (const marops::Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(HydroDatabaseFormat, RoundTripIsBitExact) {
  for (bool optional : {false, true}) {
    const auto db = fixture::sample_database(optional);
    const auto back = parse_hydro_database(format_hydro_database(db), "memory");
    expect_identical(db, back);
  }
}

TEST(HydroDatabaseFormat, ViscousRollDampingRoundTripAndValidation) {
  auto db = fixture::sample_database(false);
  db.viscous_roll_damping = ViscousRollDamping{8472.6, 258400.0 / 3.0};
  expect_identical(db, parse_hydro_database(format_hydro_database(db), "memory"));
  db.viscous_roll_damping->quadratic_kg_m2 = -1.0;
  EXPECT_THROW(db.validate("test"), marops::Error);
}

TEST(HydroDatabaseFormat, ForwardSpeedRoundTripAndOlderFiles) {
  // A database at speed writes forward_speed_m_s and reads it back; a file without the line (every file written before
  // speeds existed, and every zero-speed one now) reads as speed 0; zero-speed consumers refuse a speed database.
  auto db = fixture::sample_database(false);
  const std::string zero_text = format_hydro_database(db);
  EXPECT_EQ(zero_text.find("forward_speed_m_s"), std::string::npos);
  EXPECT_EQ(parse_hydro_database(zero_text, "memory").forward_speed_m_s, 0.0);
  db.forward_speed_m_s = 2.5 / 3.0;
  const std::string text = format_hydro_database(db);
  EXPECT_NE(text.find("forward_speed_m_s 0.83333333333333337"), std::string::npos);
  expect_identical(db, parse_hydro_database(text, "memory"));
  EXPECT_THROW(motion_raos(db, Matrix6d::Identity(), Matrix6d::Zero()), marops::Error);
  EXPECT_THROW(write_wamit(db, ::testing::TempDir() + "/marops_speed_db", WamitOptions{}), marops::Error);
  db.forward_speed_m_s = std::nan("");
  EXPECT_THROW(db.validate("test"), marops::Error);
}

TEST(HydroDatabaseFormat, FileRoundTrip) {
  const auto db = fixture::sample_database(true);
  const std::string path = ::testing::TempDir() + "/marops_hydro_db_test.txt";
  write_hydro_database(db, path);
  expect_identical(db, read_hydro_database(path));
  std::remove(path.c_str());
}

TEST(HydroDatabaseFormat, ErrorsNameSourceLineAndExpectation) {
  const std::string text = format_hydro_database(fixture::sample_database(false));
  EXPECT_EQ(database_error_of("something else\n"),
            "hydrodynamic database: db.txt:1: expected the header 'marops-hydro-database 1'");
  EXPECT_EQ(database_error_of("marops-hydro-database 2\n"),
            "hydrodynamic database: db.txt:1: unsupported format version (this build reads version 1)");
  // Truncated: cut in the middle of the excitation block.
  const std::string cut = text.substr(0, text.find("excitation") + 40);
  EXPECT_NE(database_error_of(cut).find("unexpected end of file, expected an excitation Re or Im"), std::string::npos);
  std::string bad = text;
  const auto g_at = bad.find("gravity_m_s2 ");
  bad.replace(g_at, bad.find('\n', g_at) - g_at, "gravity_m_s2 g");
  EXPECT_EQ(database_error_of(bad), "hydrodynamic database: db.txt:5: expected gravity, found 'g'");
  std::string unknown = text;
  unknown.replace(unknown.find("restoring"), 9, "restorin");
  EXPECT_NE(database_error_of(unknown).find("unknown keyword 'restorin' (expected water_density_kg_m3"), std::string::npos);
  std::string early = "marops-hydro-database 1\nadded_mass\n";
  EXPECT_EQ(database_error_of(early),
            "hydrodynamic database: db.txt:2: 'added_mass' must follow frequencies_rad_s and headings_rad");
  std::string descending = text;
  descending.replace(descending.find("0.25\n"), 5, "0.95\n");
  EXPECT_NE(database_error_of(descending).find("frequencies must increase (frequency 2)"), std::string::npos);
}

TEST(HydroDatabaseFormat, ValidationCatchesSizes) {
  auto db = fixture::sample_database(false);
  db.excitation.pop_back();
  try {
    db.validate("sample");
    FAIL();
  } catch (const marops::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "hydrodynamic database sample: excitation: 16 entries (headings x frequencies) expected, found 15");
  }
}

TEST(HydroDatabaseFormat, ContentHashSeparatesParts) {
  const std::string h = content_hash({"hull bytes", "settings"});
  EXPECT_EQ(h.size(), 16u);
  EXPECT_EQ(h, content_hash({"hull bytes", "settings"}));
  EXPECT_NE(h, content_hash({"hull bytes", "settings2"}));
  EXPECT_NE(content_hash({"ab", "c"}), content_hash({"a", "bc"}));
  // FNV-1a reference value of the empty input: the offset basis.
  EXPECT_EQ(content_hash({}), "cbf29ce484222325");
}
