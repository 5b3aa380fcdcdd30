// Free decay periods against 2 pi sqrt((I + A) / C) of the model's own coefficients; current and wind loads.
#include <gtest/gtest.h>

#include "vessel_harness.hpp"

using namespace vessel_test;

namespace {
std::pair<std::vector<double>, std::vector<double>> record(Harness& h, const std::string& name, double duration) {
  std::vector<double> t, x;
  h.run(duration, 0.01, [&](double time) {
    t.push_back(time);
    x.push_back(h.get(name));
  });
  return {t, x};
}
}  // namespace

TEST(VesselDynamics, FreeRollDecayPeriod) {
  // Roll is decoupled in the model (diagonal mass, damping, restoring); the damped period exceeds the undamped one
  // by 1/sqrt(1 - zeta^2) = 0.12 % at the default zeta ~ 0.05. Zero crossings at 0.01 s sampling: error < 0.1 %.
  // Tolerance 3 % (the requirement).
  Harness h;
  h.set("initial_roll", 0.05);
  h.initialize();
  const auto [t, x] = record(h, "cgShipMotion.angularDisplacement.roll", 40.0);
  const auto& m = h.model->total_mass_diagonal();
  const double expected = 2.0 * pi * std::sqrt(m[3] / h.model->restoring(3));
  // And by hand from the Gunnerus numbers: I = m r^2 + A44, C44 = rho g V GM_T.
  const double by_hand = 2.0 * pi * std::sqrt((574128.0 * 9.0 + 1.82e6) / (1025.0 * 9.81 * 560.12 * 2.304));
  EXPECT_NEAR(expected / by_hand, 1.0, 1e-9);
  EXPECT_NEAR(zero_crossing_period(t, x) / expected, 1.0, 0.03);
  // The amplitude decays (damping dampens).
  double late = 0.0;
  for (std::size_t i = x.size() - 500; i < x.size(); ++i) late = std::max(late, std::fabs(x[i]));
  EXPECT_LT(late, 0.05);
}

TEST(VesselDynamics, FreeHeaveDecayPeriod) {
  // Heave alone (C35 = 0) with a small damping ratio 0.05 so the damped period is within 0.13 % of the undamped.
  Harness h;
  h.set("initial_down_position", 0.1);
  h.set("restoring_heave_pitch", 0.0);
  h.set("damping_ratio_heave", 0.05);
  h.initialize();
  const auto [t, x] = record(h, "cgShipMotion.ned.down", 30.0);
  const auto& m = h.model->total_mass_diagonal();
  const double expected = 2.0 * pi * std::sqrt(m[2] / h.model->restoring(2));
  const double by_hand = 2.0 * pi * std::sqrt((574128.0 + 1.18e6) / (1025.0 * 9.81 * 282.05));
  EXPECT_NEAR(expected / by_hand, 1.0, 1e-9);
  EXPECT_NEAR(zero_crossing_period(t, x) / expected, 1.0, 0.03);
}

TEST(VesselDynamics, CurrentCarriesTheVesselAtTheCurrentSpeed) {
  // A free-floating hull in a uniform current ends up drifting with it (relative velocity -> 0): after 600 s the
  // NED velocity equals the current within 2 % (surge time constant (m + A11) / D11 ~ 27 s, sway ~7 s).
  Harness h;
  h.set("global_cur_vel", 0.5);
  h.set("global_cur_dir", 0.5 * pi);  // coming from the east: the water moves west
  h.set("environment_ramp_time", 0.0);
  h.initialize();
  h.run(600.0, 0.1);
  EXPECT_NEAR(h.get("cgShipMotion.nedVelocity.east"), -0.5, 0.01);
  EXPECT_NEAR(h.get("cgShipMotion.nedVelocity.north"), 0.0, 0.01);
}

TEST(VesselDynamics, BeamWindPushesToLeewardWithBlendermannForce) {
  // Wind from starboard (vessel heading north, wind from the east) at rest: Y = -1/2 rho_a V^2 C_Dt A_L (den = 1 at
  // 90 deg); the roll moment heels to port. Checked on the first output after start (vessel still at rest).
  Harness h;
  h.set("input_global_wind_vel", 10.0);
  h.set("input_global_wind_dir", 0.5 * pi);
  h.initialize();
  const double expected = -0.5 * 1.224 * 100.0 * 0.85 * 375.0;
  EXPECT_NEAR(h.get("windForce.sway") / expected, 1.0, 1e-9);
  EXPECT_NEAR(h.get("windForce.surge"), 0.0, 1e-6 * std::fabs(expected));
  EXPECT_LT(h.get("windForce.roll"), 0.0);
  h.run(60.0, 0.05);
  EXPECT_LT(h.get("cgShipMotion.ned.east"), -0.1);  // drifts west
  EXPECT_LT(h.get("cgShipMotion.angularDisplacement.roll"), 0.0);
}

TEST(VesselDynamics, HeadWindGivesNegativeSurgeForce) {
  Harness h;
  h.set("input_global_wind_vel", 8.0);
  h.set("input_global_wind_dir", 0.0);  // from the north, vessel heading north: head wind
  h.initialize();
  EXPECT_NEAR(h.get("windForce.surge") / (-0.5 * 1.224 * 64.0 * 0.55 * 115.2), 1.0, 1e-9);
  EXPECT_NEAR(h.get("windForce.sway"), 0.0, 1e-6);
}
