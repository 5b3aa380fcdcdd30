// The vessel model's mean wave drift from a hydrodynamic database's mean-drift table (docs/models/vessel.md
// "Verification"): the Gunnerus database (which has no drift table) is given a known table, written to a temporary
// file and loaded by the model; the reported wave force (first-order force plus mean drift, body axes at the CG) is
// compared with an independent calculation: sum over the wave components of D(w_i, beta_i) a_i^2, D per amplitude^2
// at the database's reference point, moved to the CG (M_cg = M_ref + d x F, d = reference point seen from the CG).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "marops/models/seakeeping/hydro_database_io.hpp"
#include "vessel_harness.hpp"

using namespace vessel_test;
namespace sk = marops::models::seakeeping;

namespace {

const std::string drift_scenario_dir = MAROPS_SOURCE_DIR "/scenarios";
const std::string database_path = drift_scenario_dir + "/data/gunnerus_hydro.txt";

// The Gunnerus database with the mean-drift table D(w, beta) = drift(w, beta) written to dir/drift_db.txt.
template <class Drift>
std::string write_database_with_drift(const std::string& name, Drift drift) {
  sk::HydroDatabase db = sk::read_hydro_database(database_path);
  db.mean_drift.assign(db.heading_count() * db.frequency_count(), sk::Vector6d::Zero());
  for (std::size_t h = 0; h < db.heading_count(); ++h)
    for (std::size_t f = 0; f < db.frequency_count(); ++f)
      db.mean_drift[db.at(h, f)] = drift(db.frequencies_rad_s[f], db.headings_rad[h]);
  const auto dir = std::filesystem::temp_directory_path() / ("marops_drift_test_" + name);
  std::filesystem::create_directories(dir);
  sk::write_hydro_database(db, (dir / "drift_db.txt").string());
  return dir.string();
}

// The drift (surge, sway, yaw) of a force (fx, fy, mz) at the reference point, seen at the CG.
struct BodyLoad {
  double x, y, n;
};
BodyLoad at_cg(const Harness& h, double fx, double fy, double mz) {
  const sk::HydroDatabase raw = sk::read_hydro_database(database_path);
  const double dx = raw.reference_point_m[0] - h.get("lcg_rel_ap");
  const double dy = raw.reference_point_m[1] - h.get("tcg_rel_cl");
  return {fx, fy, mz + dx * fy - dy * fx};
}

BodyLoad wave_force(const Harness& h) {
  return {h.get("waveForce.surge"), h.get("waveForce.sway"), h.get("waveForce.yaw")};
}

#define REQUIRE_DATABASE()                                                                          \
  if (!std::filesystem::exists(database_path)) GTEST_FAIL() << database_path << " is missing (the default " \
                                                                                 "Gunnerus database)"

}  // namespace

// A regular wave of amplitude a with a table constant in frequency and heading: the wave force averaged over whole
// periods is D a^2 at the CG more than the first-order residual, and the difference to a run with wave_drift_scale 0
// is D a^2.
TEST(VesselDrift, RegularWaveMeanForceIsTheTableTimesAmplitudeSquared) {
  REQUIRE_DATABASE();
  const double dx = 3000.0, dy = -2000.0, dn = 5000.0;  // N/m^2, N m/m^2
  const std::string dir = write_database_with_drift("regular", [&](double, double) {
    sk::Vector6d d = sk::Vector6d::Zero();
    d[0] = dx;
    d[1] = dy;
    d[5] = dn;
    return d;
  });
  const double amplitude = 1.0, period = 8.0, dt = 0.05;  // 160 samples per period
  const double hold_damping = 1e9;                          // N s/m, N m s
  auto mean_force = [&](double drift_scale, BodyLoad& expected, BodyLoad& first_order_amplitude) {
    Harness h(1, dir);
    h.set_text("hydro_database", "drift_db.txt");
    h.set("wave_drift_scale", drift_scale);
    // Held by stiff linear damping of the body surge, sway and yaw velocities (the drift alone would move it by
    // ~1e-6 m/s). Heave and roll still carry the CG ~3 m east and turn it ~0.025 rad over the run through the
    // kinematics (NED velocity = R(angles) nu), which detunes the first-order force's phase a little.
    for (const char* dof : {"surge", "sway", "yaw"}) h.set(std::string("linear_damping_") + dof, hold_damping);
    h.set("wave_spectrum", 3);
    h.set("wave_height", 2.0 * amplitude);
    h.set("peak_period", period);
    h.set("wave_direction", 250.0 * pi / 180.0);
    h.initialize();
    h.run(30.0, dt);  // past the 10 s ramp
    BodyLoad sum{0, 0, 0}, peak{0, 0, 0};
    const int periods = 10;
    h.run(periods * period, dt, [&](double) {
      const BodyLoad f = wave_force(h);
      sum.x += f.x;
      sum.y += f.y;
      sum.n += f.n;
      peak = {std::max(peak.x, std::fabs(f.x)), std::max(peak.y, std::fabs(f.y)), std::max(peak.n, std::fabs(f.n))};
    });
    const double n = periods * period / dt;
    const BodyLoad cg = at_cg(h, dx, dy, dn);
    expected = {drift_scale * cg.x * amplitude * amplitude, drift_scale * cg.y * amplitude * amplitude,
                drift_scale * cg.n * amplitude * amplitude};
    first_order_amplitude = peak;
    return BodyLoad{sum.x / n, sum.y / n, sum.n / n};
  };
  BodyLoad expected{}, peak{};
  const BodyLoad mean = mean_force(1.0, expected, peak);
  BodyLoad zero_expected{}, zero_peak{};
  const BodyLoad mean0 = mean_force(0.0, zero_expected, zero_peak);
  // The first-order force of the held vessel, averaged over whole periods sampled 160 times each, would average to
  // zero at a fixed point; the slow kinematic displacement above leaves a residual (measured 0.23 % of the sway peak,
  // 0.08 % of the yaw peak, nearly the same with and without the drift): within 0.5 % of the peak.
  EXPECT_NEAR(mean.x, expected.x, 0.005 * peak.x);
  EXPECT_NEAR(mean.y, expected.y, 0.005 * peak.y);
  EXPECT_NEAR(mean.n, expected.n, 0.005 * peak.n);
  // The drift itself: the difference of the two runs, whose motions differ only by the drift's slow push against
  // the holding damping: 1 % of D a^2 (measured: surge 0, sway 0.02 %, yaw 0.5 %).
  EXPECT_NEAR(mean.x - mean0.x, expected.x, 0.01 * std::fabs(expected.x));
  EXPECT_NEAR(mean.y - mean0.y, expected.y, 0.01 * std::fabs(expected.y));
  EXPECT_NEAR(mean.n - mean0.n, expected.n, 0.01 * std::fabs(expected.n));
  EXPECT_EQ(zero_expected.x, 0.0);
  EXPECT_NEAR(mean0.x, 0.0, 1e-9 * peak.x);  // no first-order surge in strip theory: without drift none at all
  std::printf("regular: mean (%.1f, %.1f, %.1f) expected (%.1f, %.1f, %.1f); drift 0: (%.1f, %.1f, %.1f); peaks "
              "(%.0f, %.0f, %.0f)\n",
              mean.x, mean.y, mean.n, expected.x, expected.y, expected.n, mean0.x, mean0.y, mean0.n, peak.x, peak.y,
              peak.n);
}

// The heading convention: a table that pushes along the propagation direction (D (cos beta, sin beta), beta the
// propagation relative to the bow). Waves from 250 deg on a ship heading 40 deg travel 30 deg to starboard of the
// bow: the drift is D a^2 (cos 30, sin 30) in body axes, towards 70 deg = the coming-from direction + pi in NED.
// The first-order force is off (wave_force_scale 0) and D small, so the ship stays put and the reported force is
// the drift alone.
TEST(VesselDrift, DriftFollowsTheHeadingConvention) {
  REQUIRE_DATABASE();
  const double d = 1.0;  // N/m^2: over 20 s the yaw turns < 1e-4 rad, far below the 0.002 rad refresh threshold
  const std::string dir = write_database_with_drift("heading", [&](double, double beta) {
    sk::Vector6d v = sk::Vector6d::Zero();
    v[0] = d * std::cos(beta);
    v[1] = d * std::sin(beta);
    return v;
  });
  const double amplitude = 1.5, heading = 40.0 * pi / 180.0, from = 250.0 * pi / 180.0;
  Harness h(1, dir);
  h.set_text("hydro_database", "drift_db.txt");
  h.set("wave_force_scale", 0.0);
  h.set("initial_heading", heading);
  h.set("wave_spectrum", 3);
  h.set("wave_height", 2.0 * amplitude);
  h.set("peak_period", 7.0);
  h.set("wave_direction", from);
  h.initialize();
  h.run(20.0, 0.05);
  const double beta = 30.0 * pi / 180.0;  // a table heading: the interpolation is exact there
  const double a2 = amplitude * amplitude;
  const BodyLoad e = at_cg(h, d * std::cos(beta) * a2, d * std::sin(beta) * a2, 0);
  const BodyLoad f = wave_force(h);
  // Linear interpolation at a node, rounding only: 1e-9 relative.
  EXPECT_NEAR(f.x, e.x, 1e-9 * std::fabs(e.x));
  EXPECT_NEAR(f.y, e.y, 1e-9 * std::fabs(e.y));
  EXPECT_NEAR(f.n, e.n, 1e-9 * std::fabs(e.n) + 1e-12);
  EXPECT_GT(f.y, 0.0);  // pushed to starboard
  const double psi = h.get("cgShipMotion.angularDisplacement.yaw");
  const double north = f.x * std::cos(psi) - f.y * std::sin(psi), east = f.x * std::sin(psi) + f.y * std::cos(psi);
  EXPECT_NEAR(std::atan2(east, north), from + pi - 2 * pi, 1e-6);  // towards 70 deg
}

// An irregular (JONSWAP) sea with a table linear in frequency: the drift is sum_i D(w_i, beta) a_i^2 over the
// model's own components (linear interpolation reproduces a linear table exactly inside its range); with
// wave_drift_scale 0 (and the first-order force off) the wave force is exactly zero.
TEST(VesselDrift, IrregularSeaDriftIsTheSumOverComponents) {
  REQUIRE_DATABASE();
  const double p = 0.5, q = 2.0;  // D = (p + q w) (cos beta, sin beta, 0.1 m sin 2 beta), N/m^2 with w in rad/s
  const std::string dir = write_database_with_drift("irregular", [&](double w, double beta) {
    sk::Vector6d v = sk::Vector6d::Zero();
    v[0] = (p + q * w) * std::cos(beta);
    v[1] = (p + q * w) * std::sin(beta);
    v[5] = (p + q * w) * 0.1 * std::sin(2 * beta);
    return v;
  });
  for (double scale : {1.0, 0.0}) {
    Harness h(3, dir);
    h.set_text("hydro_database", "drift_db.txt");
    h.set("wave_force_scale", 0.0);
    h.set("wave_drift_scale", scale);
    h.set("wave_min_frequency", 0.25);  // inside the table's 0.2 .. 3 rad/s
    h.set("wave_max_frequency", 2.9);
    h.set("wave_spectrum", 1);
    h.set("wave_height", 2.5);
    h.set("peak_period", 8.0);
    h.set("wave_direction", 220.0 * pi / 180.0);  // on a ship heading north: beta = 40 deg, a table heading
    h.initialize();
    h.run(20.0, 0.05);
    double sx = 0, sy = 0, sn = 0;
    for (const auto& c : h.model->environment().components(0)) {
      const double beta = c.direction + pi;  // the ship heads north; its yaw stays far below the 0.002 rad refresh
      const double a2 = c.amplitude * c.amplitude * (p + q * c.omega);
      sx += a2 * std::cos(beta);
      sy += a2 * std::sin(beta);
      sn += a2 * 0.1 * std::sin(2 * beta);
    }
    const BodyLoad e = at_cg(h, scale * sx, scale * sy, scale * sn);
    const BodyLoad f = wave_force(h);
    // Sums of ~100 positive terms in another order: 1e-9 relative to the surge drift.
    const double tol = 1e-9 * std::fabs(sx) + 1e-12;
    EXPECT_NEAR(f.x, e.x, tol);
    EXPECT_NEAR(f.y, e.y, tol);
    EXPECT_NEAR(f.n, e.n, tol * 40.0);  // the yaw moment carries the ~10 m lever arm
    if (scale == 0.0) {
      EXPECT_EQ(f.x, 0.0);
      EXPECT_EQ(f.y, 0.0);
      EXPECT_EQ(f.n, 0.0);
    } else {
      EXPECT_GT(f.x, 0.0);  // travelling 40 deg to starboard of the bow: pushed ahead and to starboard
      EXPECT_GT(f.y, 0.0);
      std::printf("irregular: surge drift %.4f N, expected %.4f N, sum a_i^2 %.4f m^2 (Hs^2/8 = %.4f)\n", f.x, e.x,
                  [&] {
                    double s = 0;
                    for (const auto& c : h.model->environment().components(0)) s += c.amplitude * c.amplitude;
                    return s;
                  }(),
                  2.5 * 2.5 / 8.0);
    }
  }
}

#undef REQUIRE_DATABASE  // file-local (the tests of an area may be batched into one unity source)
