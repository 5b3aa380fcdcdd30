// Wave response: roll in head, following and beam seas; regular beam waves at the roll resonance against the
// single-DOF amplitude; ramps without force jumps; determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <vector>

#include "vessel_harness.hpp"

using namespace vessel_test;

namespace {
double roll_rms(double wave_direction, std::uint64_t seed = 3) {
  Harness h(seed);
  h.set("wave_spectrum", 1);
  h.set("wave_height", 2.0);
  h.set("peak_period", 7.0);
  h.set("wave_direction", wave_direction);
  h.initialize();
  double sum = 0.0;
  int n = 0;
  h.run(400.0, 0.05, [&](double t) {
    if (t > 100.0) {
      const double r = h.get("cgShipMotion.angularDisplacement.roll");
      sum += r * r;
      ++n;
    }
  });
  return std::sqrt(sum / n);
}
}  // namespace

TEST(VesselWaves, HeadAndFollowingSeasExciteFarLessRollThanBeamSeas) {
  // Vessel heading north. Head sea: waves from the north (0); following: from the south (pi); beam: from the east.
  // The Froude-Krylov roll moment of a symmetric hull vanishes for waves along the centreline, so head and following
  // roll is driven only through the tiny couplings: we ask for < 5 % of the beam-sea roll (it is orders below).
  const double beam = roll_rms(0.5 * pi);
  const double head = roll_rms(0.0);
  const double following = roll_rms(pi);
  EXPECT_GT(beam, 0.005);  // ~1 deg rms in Hs 2 m beam seas
  EXPECT_LT(head, 0.05 * beam);
  EXPECT_LT(following, 0.05 * beam);
}

TEST(VesselWaves, RegularBeamWavesAtRollResonanceBoundedByDamping) {
  // Regular beam waves at the roll natural frequency, H = 0.3 m. Single-DOF steady amplitude from the model's own
  // coefficients: phi_a = |F4| a / sqrt((C44 - (I + A) w^2)^2 + (B44 w)^2) (= |F4| a / (B44 w) at resonance).
  // The model's roll is linear and decoupled except for second-order Coriolis terms and the slow sway drift (drift
  // turned off here, wave_drift_scale 0); tolerance 3 % covers those and the amplitude read-out at 0.01 s.
  Harness h;
  h.set("wave_spectrum", 3);
  h.set("wave_height", 0.3);
  h.set("wave_direction", 0.5 * pi);  // from the east, vessel heading north: waves travel to port (beta = 3 pi / 2)
  h.set("wave_drift_scale", 0.0);
  h.set("environment_ramp_time", 0.0);
  // The roll natural period of the default Gunnerus data (computed as in the decay test).
  const double inertia = 574128.0 * 9.0 + 1.82e6, c44 = 1025.0 * 9.81 * 560.12 * 2.304;
  const double wn = std::sqrt(c44 / inertia);
  h.set("peak_period", 2.0 * pi / wn);
  h.initialize();
  double rao[12];
  h.model->force_rao().interpolate(wn, 1.5 * pi, rao);
  const double f4 = std::hypot(rao[6], rao[7]);
  const double b44 = h.model->linear_damping_total(3);
  const double a = 0.15;
  const double expected = f4 * a / std::sqrt(std::pow(c44 - inertia * wn * wn, 2) + std::pow(b44 * wn, 2));
  double lo = 1e9, hi = -1e9;
  h.run(300.0, 0.01, [&](double t) {
    if (t > 240.0) {
      const double r = h.get("cgShipMotion.angularDisplacement.roll");
      lo = std::min(lo, r);
      hi = std::max(hi, r);
    }
  });
  const double amplitude = 0.5 * (hi - lo);
  EXPECT_GT(f4, 0.0);
  EXPECT_NEAR(amplitude / expected, 1.0, 0.03);
  EXPECT_LE(amplitude, 1.03 * f4 * a / (b44 * wn));  // bounded by the damping
}

TEST(VesselWaves, SameSeedSameMotionOtherSeedOtherMotion) {
  auto run = [](std::uint64_t seed) {
    Harness h(seed);
    h.set("wave_spectrum", 1);
    h.set("wave_height", 1.5);
    h.set("wave_direction", 2.0);
    h.initialize();
    h.run(30.0, 0.05);
    return std::make_pair(h.get("cgShipMotion.angularDisplacement.roll"), h.get("cgShipMotion.ned.down"));
  };
  const auto a = run(5), b = run(5), c = run(6);
  EXPECT_EQ(a, b);  // bit-identical
  EXPECT_NE(a, c);
}

TEST(VesselWaves, SeaStateChangeRampsWithoutForceJump) {
  // Hs 1 -> 3 m (amplitude blend) and then a direction change (cross-fade) during the run. A jump would change the
  // heave force by about its own size in one step; a smooth sea changes it by ~w dt of it. We require that the
  // largest one-step change after each change stays below 3x the largest one-step change before it.
  Harness h;
  h.set("wave_spectrum", 1);
  h.set("wave_height", 1.0);
  h.set("wave_direction", 0.0);
  h.set("environment_ramp_time", 10.0);
  h.initialize();
  double last = h.get("waveForce.heave");
  double before = 0.0, after_hs = 0.0, after_dir = 0.0;
  h.run(150.0, 0.01, [&](double t) {
    if (std::fabs(t - 60.0) < 1e-9) h.set("wave_height", 3.0);
    if (std::fabs(t - 100.0) < 1e-9) h.set("wave_direction", 1.2);
    const double f = h.get("waveForce.heave");
    const double d = std::fabs(f - last);
    last = f;
    if (t > 20.0 && t <= 60.0) before = std::max(before, d);
    if (t > 60.0 && t <= 62.0) after_hs = std::max(after_hs, d);
    if (t > 100.0 && t <= 102.0) after_dir = std::max(after_dir, d);
  });
  EXPECT_GT(before, 0.0);
  EXPECT_LT(after_hs, 3.0 * before);
  EXPECT_LT(after_dir, 3.0 * 3.0 * before);  // after the Hs ramp the sea is 3x higher
}

TEST(VesselWaves, WaveLoadStaysSmoothWhileTheHeadingSweepsThroughCoefficientRefreshes) {
  // The RAO coefficients are rebuilt whenever the heading has moved 0.002 rad; between rebuilds their heading slope
  // carries them to the instantaneous heading, so a rebuild must not show in the load. A yaw moment (a sway force
  // 20 m forward of the CG) turns the hull through > 0.2 rad, i.e. > 100 rebuilds, in a spread sea. Measure: the
  // third difference of the heave and pitch loads per 0.01 s step. The loads are narrow-band Gaussian, so is their
  // third difference, and the largest of ~10^4 samples of a Gaussian lies near 4 sigma = 6 times its median
  // magnitude (measured: 6.1 and 5.0); we allow 10 times. Rebuilds without the heading derivatives jumped the loads
  // by dF/dbeta 0.002 (measured largest: 5 000 and 13 000 times the median); carried to first order only (and with
  // a C1 heading interpolation) the rebuild still showed as (1/2) F'' 0.002^2: 17 and 30 times.
  Harness h;
  h.set("wave_spectrum", 1);
  h.set("wave_height", 2.0);
  h.set("peak_period", 7.0);
  h.set("wave_direction", 0.5);
  h.set("wave_spreading", 3);
  h.set("wave_spreading_n", 4.0);
  h.set("additionalBodyForce[0].force.sway", 4.0e4);
  h.set("additionalBodyForce[0].pointOfAttackRel2APAndBL.xpos", h.get("cg_x_rel_ap") + 20.0);
  h.set("additionalBodyForce[0].pointOfAttackRel2APAndBL.zpos", h.get("cg_z_rel_bl"));
  h.initialize();
  const double heading0 = h.get("cgShipMotion.angularDisplacement.yaw");
  std::vector<double> heave, pitch;
  h.run(150.0, 0.01, [&](double t) {
    if (t <= 30.0) return;
    heave.push_back(h.get("waveForce.heave"));
    pitch.push_back(h.get("waveForce.pitch"));
  });
  const double turned = std::fabs(h.get("cgShipMotion.angularDisplacement.yaw") - heading0);
  ASSERT_GT(turned, 0.2) << "the hull must sweep through over 100 coefficient rebuilds";
  for (const auto* series : {&heave, &pitch}) {
    const std::vector<double>& f = *series;
    std::vector<double> d3;
    for (std::size_t i = 3; i < f.size(); ++i) d3.push_back(std::fabs(f[i] - 3.0 * f[i - 1] + 3.0 * f[i - 2] - f[i - 3]));
    std::vector<double> sorted = d3;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
    const double median = sorted[sorted.size() / 2];
    const double largest = *std::max_element(d3.begin(), d3.end());
    ASSERT_GT(median, 0.0);
    EXPECT_LT(largest, 10.0 * median) << (series == &heave ? "heave" : "pitch") << ": median " << median;
    std::printf("%s: largest third difference %.3g, median %.3g (%.1f times)\n", series == &heave ? "heave" : "pitch", largest, median, largest / median);
  }
}

TEST(VesselWaves, WaveElevationOutputMatchesTheEnvironmentAtTheCg) {
  Harness h(8);
  h.set("wave_spectrum", 2);
  h.set("wave_height", 1.0);
  h.initialize();
  h.run(20.0, 0.1);
  const double n = h.get("cgShipMotion.ned.north"), e = h.get("cgShipMotion.ned.east");
  EXPECT_NEAR(h.get("wave_elevation"), h.model->environment().elevation(h.time(), n, e), 1e-12);
  EXPECT_NE(h.get("wave_elevation"), 0.0);
}

TEST(VesselWaves, TwoWaveSystemsAreSummed) {
  // The vessel sums every system's components: its elevation output is the environment's (which the ocean tests show
  // is the sum of the systems), and the first-order force of two systems at the first output is the sum of the
  // forces of each alone (same hull state, the loads are linear in the components; to rounding).
  auto first_force = [](double hs1, double hs2) {
    Harness h(8);
    h.set("wave_spectrum", 1);
    h.set("wave_height", hs1);
    h.set("wave_direction", 340.0 * pi / 180.0);
    h.set("wave2_height", hs2);
    h.set("wave2_peak_period", 6.0);
    h.set("wave2_direction", 80.0 * pi / 180.0);
    h.set("wave_drift_scale", 0.0);
    h.initialize();
    return h.get("waveForce.sway");
  };
  const double both = first_force(0.5, 0.5), one = first_force(0.5, 0.0), two = first_force(0.0, 0.5);
  EXPECT_NE(one, 0.0);
  EXPECT_NE(two, 0.0);
  EXPECT_NEAR(both, one + two, 1e-9 * (std::fabs(one) + std::fabs(two)));
  Harness h(8);
  h.set("wave_spectrum", 1);
  h.set("wave_height", 0.5);
  h.set("wave2_height", 0.5);
  h.set("wave2_direction", 1.4);
  h.initialize();
  EXPECT_EQ(h.model->environment().components(0).size(), 200u);
  h.run(20.0, 0.1);
  const double n = h.get("cgShipMotion.ned.north"), e = h.get("cgShipMotion.ned.east");
  EXPECT_NEAR(h.get("wave_elevation"), h.model->environment().elevation(h.time(), n, e), 1e-12);
}

TEST(VesselWaves, MeanDriftPushesAlongThePropagationDirection) {
  // Beam sea from the east on a vessel heading north: the waves travel west (beta = 3 pi / 2), the drift force is
  // -sum 1/2 rho g a^2 (1 - exp(-2 k T_eq)) L_eq in sway (to port = west) and zero in surge. First-order forces off
  // (wave_force_scale 0) so the output is the drift alone; compared with the sum over the environment's components.
  Harness h(2);
  h.set("wave_spectrum", 1);
  h.set("wave_height", 2.0);
  h.set("wave_direction", 0.5 * pi);
  h.set("wave_force_scale", 0.0);
  h.initialize();
  h.run(0.01);
  const double length = 282.05 / 9.6, depth = 560.12 / 282.05;
  double expected = 0.0;
  for (const auto& c : h.model->environment().components(0)) {
    expected -= 0.5 * 1025.0 * 9.81 * c.amplitude * c.amplitude * (1.0 - std::exp(-2.0 * c.wavenumber * depth)) * length;
  }
  EXPECT_LT(expected, 0.0);
  EXPECT_NEAR(h.get("waveForce.sway") / expected, 1.0, 1e-9);
  EXPECT_NEAR(h.get("waveForce.surge") / expected, 0.0, 1e-9);
  EXPECT_EQ(h.get("waveForce.heave"), 0.0);
  h.run(120.0, 0.05);
  EXPECT_LT(h.get("cgShipMotion.ned.east"), -0.05);  // drifts west
}

TEST(VesselWaves, SaveRestoreFixesTheFuture) {
  // Save during a wave ramp and a current ramp, run on with a later change, restore, run the same again twice.
  // The two runs from the snapshot are bit-identical (the snapshot fixes the future). Against the uninterrupted
  // run they agree to the integrator tolerance only: the core restarts CVODE at a restore (new step-size history);
  // rtol 1e-6 over 15 s of wave motion gives differences ~1e-4 of the signal, we allow 1e-3 m / 1e-3 rad.
  Harness h(4);
  h.set("wave_spectrum", 1);
  h.set("wave_height", 1.0);
  h.set("global_cur_vel", 0.2);
  h.initialize();
  h.run(10.0, 0.05);
  h.set("wave_direction", 1.0);
  h.set("global_cur_vel", 0.4);
  h.run(3.0, 0.05);
  const marops::ComponentState saved = h.model->save_state();
  const double saved_time = h.time();
  auto continue_run = [&] {
    h.set("wave_height", 2.0);  // a change after the snapshot: the restore must undo it
    h.run(15.0, 0.05);
    return std::vector<double>{h.get("cgShipMotion.angularDisplacement.roll"), h.get("cgShipMotion.ned.north"),
                               h.get("cgShipMotion.ned.down"), h.get("waveForce.heave")};
  };
  const auto original = continue_run();
  h.model->restore_state(saved);
  h.set_time(saved_time);
  const auto first = continue_run();
  h.model->restore_state(saved);
  h.set_time(saved_time);
  const auto second = continue_run();
  EXPECT_EQ(first, second);
  EXPECT_NEAR(first[0], original[0], 1e-3);
  EXPECT_NEAR(first[1], original[1], 1e-3);
  EXPECT_NEAR(first[2], original[2], 1e-3);
}
