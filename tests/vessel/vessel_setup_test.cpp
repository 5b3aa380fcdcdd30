// Parameter checks with messages naming the parameter, data files, registration and a scenario run.
#include <gtest/gtest.h>

#include <algorithm>

#include "marops/core/error.hpp"
#include "marops/config/scenario.hpp"
#include "marops/models/register.hpp"
#include "vessel_harness.hpp"

using namespace vessel_test;

namespace {
std::string initialize_error(const std::function<void(Harness&)>& configure) {
  Harness h;
  configure(h);
  try {
    h.initialize();
  } catch (const marops::Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(VesselSetup, RejectsBadParametersNamingThem) {
  struct Case {
    const char* name;
    double value;
  };
  for (const Case& c : {Case{"mass", -1.0}, Case{"mass", NAN}, Case{"added_mass_roll", NAN}, Case{"beam", 0.0},
                        Case{"radius_of_gyration_yaw", -3.0}, Case{"linear_damping_sway", -1.0},
                        Case{"metacentric_height_transverse", -0.5}, Case{"water_density", INFINITY},
                        Case{"jonswap_gamma", 0.5}, Case{"environment_ramp_time", -1.0}}) {
    const std::string message = initialize_error([&](Harness& h) { h.set(c.name, c.value); });
    EXPECT_NE(message.find(std::string("'") + c.name + "'"), std::string::npos) << c.name << ": " << message;
    EXPECT_NE(message.find("vesselModel"), std::string::npos) << message;
  }
  EXPECT_NE(initialize_error([](Harness& h) { h.set("wave_components", 0); }).find("'wave_components'"), std::string::npos);
  EXPECT_NE(initialize_error([](Harness& h) { h.set("wave_max_frequency", 0.1); }).find("'wave_max_frequency'"),
            std::string::npos);
  EXPECT_NE(initialize_error([](Harness& h) { h.set_text("rao_file", "no_such_file.csv"); }).find("'rao_file'"),
            std::string::npos);
  EXPECT_NE(initialize_error([](Harness& h) { h.set("wave_spectrum", 4); }).find("'spectrum_file'"), std::string::npos);
  EXPECT_NE(initialize_error([](Harness& h) { h.set("wave_spectrum", 5); }).find("'wave_series_file'"), std::string::npos);
  EXPECT_NE(initialize_error([](Harness& h) { h.set("wave_spectrum", 7); }).find("'directional_spectrum_file'"),
            std::string::npos);
  EXPECT_NE(initialize_error([](Harness& h) { h.set_text("directional_spectrum_file", "no_such_file.csv"); })
                .find("'directional_spectrum_file'"),
            std::string::npos);
  EXPECT_NE(initialize_error([](Harness& h) { h.set("directional_components_per_cell", 65); })
                .find("'directional_components_per_cell'"),
            std::string::npos);
}

TEST(VesselSetup, MeasuredDirectionalSpectrumIsTheSeaAndChangesWindow) {
  Harness h(3, MAROPS_SOURCE_DIR "/scenarios");
  h.set("wave_spectrum", 7);
  h.set_text("directional_spectrum_file", "data/example_directional_spectrum.csv");
  h.initialize();
  // The example's window 0 (Hs 2.0 m) then, from 60 s, window 1 (Hs 2.2 m) cross-fading over the 10 s ramp: the ship
  // moves in it (finite heave and roll that the sea excites), and the elevation at the CG is a sea of about that Hs.
  double sum_sq = 0.0, roll_max = 0.0;
  long n = 0;
  h.run(90.0, 0.05, [&](double) {
    const double eta = h.get("wave_elevation");
    sum_sq += eta * eta;
    ++n;
    roll_max = std::max(roll_max, std::fabs(h.get("cgShipMotion.angularDisplacement.roll")));
  });
  ASSERT_TRUE(std::isfinite(h.get("cgShipMotion.ned.down")));
  const double hs_seen = 4.0 * std::sqrt(sum_sq / static_cast<double>(n));
  // 90 s holds about ten wave periods (Tp 9 s), so the sample Hs scatters widely (about 25 % for ~10 independent
  // cycles); the bound only says the sea is the table's order of magnitude, not calm and not runaway.
  EXPECT_GT(hs_seen, 0.8);
  EXPECT_LT(hs_seen, 4.0);
  EXPECT_GT(roll_max, 1e-4);
  // Switching the table off during the run ramps to calm; switching to 7 again needs no file reading.
  h.set("wave_spectrum", 0);
  h.run(1.0, 0.05);
  h.set("wave_spectrum", 7);
  h.run(1.0, 0.05);
  EXPECT_TRUE(std::isfinite(h.get("cgShipMotion.ned.down")));
}

TEST(VesselSetup, RejectsABadInputDuringTheRunNamingIt) {
  Harness h;
  h.initialize();
  h.set("wave_height", -1.0);
  try {
    h.run(0.01);
    FAIL() << "a negative wave height must be refused";
  } catch (const marops::Error& e) {
    EXPECT_EQ(e.category(), marops::ErrorCategory::model);
    EXPECT_NE(std::string(e.what()).find("'wave_height'"), std::string::npos) << e.what();
  }
}

TEST(VesselSetup, LoadsTheRaoTableRelativeToTheScenarioDirectory) {
  Harness h(1, MAROPS_SOURCE_DIR "/scenarios");
  h.set_text("rao_file", "data/gunnerus_force_rao.csv");
  h.initialize();
  EXPECT_EQ(h.model->force_rao().omegas.size(), 60u);
  EXPECT_EQ(h.model->force_rao().headings.size(), 36u);
}

TEST(VesselSetup, MeasuredSeriesAndCustomTableFromFiles) {
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream out(dir + "marops_series.csv");
    out << "time_s,elevation_m\n";
    for (int i = 0; i < 1024; ++i) out << i * 0.5 << "," << 0.4 * std::cos(2 * pi * 50 / 512.0 * i * 0.5 + 0.3) << "\n";
    std::ofstream table(dir + "marops_table.csv");
    table << "omega,density\n0.4,0\n0.7,1.5\n1.0,0\n";
  }
  Harness h(1, dir);
  h.set("wave_spectrum", 5);
  h.set_text("wave_series_file", "marops_series.csv");
  h.set_text("spectrum_file", "marops_table.csv");
  h.initialize();
  // The replayed sea at the CG (at rest at the origin at t = 0) equals the record.
  EXPECT_NEAR(h.get("wave_elevation"), 0.4 * std::cos(0.3), 1e-5);  // the file holds 6 significant digits
  h.set("wave_spectrum", 4);  // switch to the custom table during the run: ramps, no failure
  h.set("wave_height", 1.0);
  h.run(20.0, 0.05);
  EXPECT_TRUE(std::isfinite(h.get("cgShipMotion.ned.down")));
}

TEST(VesselSetup, RegisteredAndDescribed) {
  const auto& registry = marops::models::builtin_registry();
  ASSERT_TRUE(registry.contains("VesselModel"));
  const auto c = registry.create("VesselModel");
  for (const char* name : {"wave_direction", "global_cur_dir", "input_global_wind_dir"}) {
    const auto* v = c->description().find(name);
    ASSERT_NE(v, nullptr) << name;
    EXPECT_NE(v->description.find("coming from"), std::string::npos) << name;
    EXPECT_EQ(v->causality, marops::Causality::input);
    EXPECT_EQ(v->unit, "rad");
  }
  // The interface names of the public VesselFmu.
  for (const char* name : {"additionalBodyForce[3].pointOfAttackRel2APAndBL.zpos", "additionalNedForce[1].force.down",
                           "cgShipMotion.linearAcceleration.heave", "cgShipMotion.nedVelocity.east", "cg_z_rel_bl",
                           "initial_heading", "wave_spectrum", "peak_period"}) {
    EXPECT_NE(c->description().find(name), nullptr) << name;
  }
}

TEST(VesselSetup, ExampleScenariosRun) {
  for (const char* name : {"vessel_beam_sea", "measured_directional_sea"}) {
    auto s = marops::load_scenario(MAROPS_SOURCE_DIR "/scenarios/examples/" + std::string(name) + ".json",
                                   marops::models::builtin_registry());
    s.execution->initialize();
    s.execution->run_until(s.execution->start_time() + marops::from_seconds(20.0));
    const auto h = s.execution->system().resolve("vesselModel.cgShipMotion.angularDisplacement.roll");
    EXPECT_TRUE(std::isfinite(s.execution->get_real(h))) << name;
    EXPECT_NE(s.execution->get_real(h), 0.0) << name;
    s.execution->terminate();
  }
}
