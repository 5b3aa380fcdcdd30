// The committed Gunnerus hydrodynamic database (scenarios/data/gunnerus_hydro.txt) against the pipeline that makes it
// (hydro::compute_hull_database from scenarios/data/gunnerus_hull_offsets.csv, scaled to the documented
// hydrostatics of scenarios/parameters/gunnerus_vessel.json).
//
// Regenerate it with:
//   MAROPS_WRITE_HYDRO=1 ./test_vessel --gtest_filter=GunnerusHydro.CommittedDatabaseMatchesItsInputs
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "marops/models/hydro/hull_database.hpp"
#include "marops/models/seakeeping/hull_offsets.hpp"
#include "marops/models/seakeeping/hull_scaling.hpp"
#include "marops/models/seakeeping/hydro_database_io.hpp"
#include "marops/models/seakeeping/hydrostatics.hpp"

namespace hydro = marops::models::hydro;
namespace sk = marops::models::seakeeping;

namespace {
const std::string data_dir = std::string(MAROPS_SOURCE_DIR) + "/scenarios/data/";

// Gunnerus after 2019 (physics.md, VERES model GunnerusL35): T 2.786 m, V 560.12 m3, C33 2.836e6 N/m,
// C35 4.217e6 N, CG 15.56 m forward of the AP at KG 2.79 m, radii of gyration 3.0 / 8.475 / 8.475 m; the AP Lpp =
// 33.9 m aft of the forward end of the design waterline.
hydro::HullDatabaseSettings gunnerus_settings() {
  hydro::HullDatabaseSettings s;
  const std::string path = data_dir + "gunnerus_hull_offsets.csv";
  s.hull = sk::read_hull_offsets_csv(path);
  s.hull_bytes = sk::read_file_bytes(path, "hull offsets");
  s.draught_m = 2.786;
  s.kg_m = 2.79;
  const auto raw = sk::compute_hydrostatics(s.hull, s.draught_m);
  s.ap_from_aft_end_m = raw.waterline_fwd_m - 33.9;
  s.lcg_rel_ap_m = 15.56;
  sk::RestoringParameters p;
  p.draught_m = 2.786;
  p.volume_m3 = 560.12;
  p.restoring_heave_n_per_m = 2.836e6;
  p.restoring_heave_pitch_n = 4.217e6;
  p.lcg_rel_ap_m = 15.56;
  p.ap_from_aft_end_m = s.ap_from_aft_end_m;
  s.targets = sk::targets_from_restoring(p);
  s.radii_of_gyration_m = Eigen::Vector3d(3.0, 8.475, 8.475);
  return s;
}
}  // namespace

TEST(GunnerusHydro, CommittedDatabaseMatchesItsInputs) {
  const auto settings = gunnerus_settings();
  const std::string file = data_dir + "gunnerus_hydro.txt";
  if (std::getenv("MAROPS_WRITE_HYDRO")) sk::write_hydro_database(hydro::compute_hull_database(settings), file);
  ASSERT_TRUE(std::filesystem::exists(file)) << file << " is missing";
  const auto db = sk::read_hydro_database(file);
  // The hash covers the offsets' bytes and every setting: equal hashes mean the file is this pipeline's output.
  EXPECT_EQ(db.content_hash, hydro::hull_database_hash(settings));
  EXPECT_NEAR(db.reference_point_m.x(), 15.56, 1e-9);
  EXPECT_NEAR(db.reference_point_m.z(), 2.79, 1e-9);
}
