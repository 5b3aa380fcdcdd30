// The committed Gunnerus hydrodynamic database (scenarios/data/gunnerus_hydro.txt) is what `marops hydro` computes
// today from the committed hull and parameter set with the default settings: recomputed here, its content hash must
// match (so the file never goes stale) and its numbers agree; plus the database's basic physical sanity.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cli_hydro.hpp"
#include "marops/models/seakeeping/hydro_database_io.hpp"

namespace sk = marops::models::seakeeping;

namespace {
const std::string kSource = MAROPS_SOURCE_DIR;
const std::string kCommitted = kSource + "/scenarios/data/gunnerus_hydro.txt";

marops::app::HydroOptions gunnerus_options() {
  // = marops hydro scenarios/data/gunnerus_hull_offsets.csv --scale-to-parameters
  //   scenarios/parameters/gunnerus_vessel.json --out scenarios/data/gunnerus_hydro.txt
  marops::app::HydroOptions o;
  o.hull = kSource + "/scenarios/data/gunnerus_hull_offsets.csv";
  o.parameters = kSource + "/scenarios/parameters/gunnerus_vessel.json";
  return o;
}
}  // namespace

TEST(GunnerusHydroDatabase, CommittedFileIsCurrent) {
  const sk::HydroDatabase committed = sk::read_hydro_database(kCommitted);
  auto settings = marops::app::hydro_settings(gunnerus_options());
  const sk::HydroDatabase db = marops::models::hydro::compute_hull_database(settings);
  ASSERT_EQ(db.content_hash, committed.content_hash)
      << "scenarios/data/gunnerus_hydro.txt is stale: regenerate it with the command in scenarios/data/README.md";
  ASSERT_EQ(db.frequency_count(), committed.frequency_count());
  ASSERT_EQ(db.heading_count(), committed.heading_count());
  // Same inputs, same code: equal up to the compiler's freedom in floating-point contraction (1e-9 relative).
  for (std::size_t f = 0; f < db.frequency_count(); ++f) {
    EXPECT_LE((db.added_mass[f] - committed.added_mass[f]).norm(), 1e-9 * db.added_mass[f].norm()) << f;
    EXPECT_LE((db.damping[f] - committed.damping[f]).norm(), 1e-9 * db.damping[f].norm() + 1e-9) << f;
  }
  for (std::size_t k = 0; k < db.excitation.size(); ++k) {
    EXPECT_LE((db.excitation[k] - committed.excitation[k]).norm(), 1e-9 * db.excitation[k].norm() + 1e-9) << k;
  }
  EXPECT_LE((db.restoring - committed.restoring).norm(), 1e-9 * db.restoring.norm());
}

TEST(GunnerusHydroDatabase, Sanity) {
  const sk::HydroDatabase db = sk::read_hydro_database(kCommitted);
  EXPECT_GE(db.frequency_count(), 40u);
  EXPECT_GE(db.heading_count(), 36u);
  ASSERT_TRUE(db.added_mass_infinite.has_value());
  // Strip theory has no surge (row and column 0 zero); every other diagonal term of A(inf) is positive.
  for (int i = 1; i < 6; ++i) EXPECT_GT((*db.added_mass_infinite)(i, i), 0.0) << i;
  for (std::size_t f = 0; f < db.frequency_count(); ++f) {
    const auto& a = db.added_mass[f];
    const auto& b = db.damping[f];
    for (int i = 0; i < 6; ++i) EXPECT_GE(b(i, i), 0.0) << "B" << i + 1 << i + 1 << " at w " << db.frequencies_rad_s[f];
    EXPECT_LE((a - a.transpose()).norm(), 1e-12 * a.norm());  // zero speed: reciprocity
    EXPECT_LE((b - b.transpose()).norm(), 1e-12 * b.norm() + 1e-12);
  }
  // Port/starboard symmetry: no coupling between the symmetric (surge, heave, pitch) and the antisymmetric modes.
  EXPECT_NEAR(db.added_mass[10](2, 3) / db.added_mass[10](2, 2), 0.0, 1e-9);
  // Restoring about the CG: C33 = rho g A_wp of the parameter set (the hull is scaled to it), 0.5 %.
  EXPECT_NEAR(db.restoring(2, 2) / (1025.0 * 9.81 * 282.05), 1.0, 5e-3);
  EXPECT_NEAR(db.reference_point_m.x(), 15.56, 1e-9);
  EXPECT_NEAR(db.reference_point_m.z(), 2.79, 1e-9);
}
