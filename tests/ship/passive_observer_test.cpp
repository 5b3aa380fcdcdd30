// NonlinearPassiveObserver: wave filtering at the peak frequency and velocity estimation on an independent surrogate.
#include <cmath>

#include <gtest/gtest.h>

#include "harness.hpp"
#include "surrogate.hpp"

using marops::test::Harness;
using marops::test::Surrogate3Dof;

namespace {

TEST(NonlinearPassiveObserver, FiltersWaveMotionAndEstimatesVelocity) {
  Harness obs("NonlinearPassiveObserver");
  obs.initialize();
  Surrogate3Dof ship;
  ship.x = {5.0, -3.0, 0.3, 0.0, 0.0, 0.0};
  ship.tau = {20e3, 10e3, 1e5};  // a slow manoeuvre, known to the observer
  const double w0 = 0.8976, amp = 0.5, amp_yaw = 0.02;
  double max_err_north_late = 0.0, max_err_vel_late = 0.0, max_err_yaw_late = 0.0;
  for (int k = 0; k < 40000; ++k) {
    const double t = 0.01 * k;
    // Measurement = low-frequency motion + first-order wave motion at the wave model's peak frequency.
    obs.set("sensor.northPosition", ship.x[0] + amp * std::sin(w0 * t));
    obs.set("sensor.eastPosition", ship.x[1] + amp * std::cos(w0 * t));
    obs.set("sensor.headingAngle", ship.x[2] + amp_yaw * std::sin(w0 * t + 1.0));
    obs.set("force.surge", ship.tau[0]);
    obs.set("force.sway", ship.tau[1]);
    obs.set("torque.yaw", ship.tau[2]);
    obs.step(0.01);
    ship.step(0.01);
    if (t > 300.0) {
      max_err_north_late = std::max(max_err_north_late, std::fabs(obs.get("est.north") - ship.x[0]));
      max_err_yaw_late = std::max(max_err_yaw_late, std::fabs(obs.get("est.yaw") - ship.x[2]));
      max_err_vel_late = std::max(max_err_vel_late, std::fabs(obs.get("est.surge.vel") - ship.x[3]));
    }
  }
  // Linear theory (Fossen & Strand 1999): y -> eta^ is a notch (s^2 + 2 lambda w0 s + w0^2) / (s^2 + 2 zeta_n w0 s +
  // w0^2), gain lambda / zeta_n = 0.1 at w0, times the low-pass w_c / (s + w_c), gain 0.775 at w0: 7.7 % of the wave
  // passes. Yaw (tiny K4 effect) must meet it within 20 %; north/east also carry the K4 velocity path and the
  // tracking of the accelerating manoeuvre, so 2x. Unfiltered the error would be the full 0.5 m.
  const double passed = 0.1 * 1.1 / std::hypot(1.1, w0);
  EXPECT_LT(max_err_yaw_late, 1.2 * passed * amp_yaw);
  EXPECT_LT(max_err_north_late, 2.0 * passed * amp);
  // Surge velocity (~0.5 m/s by then) to 1 cm/s.
  EXPECT_GT(ship.x[3], 0.3);
  EXPECT_LT(max_err_vel_late, 0.01);
}

TEST(NonlinearPassiveObserver, EstimatesAConstantDisturbanceAsBias) {
  Harness obs("NonlinearPassiveObserver");
  obs.set("bias_time_constant", 1e4);  // close to a pure integrator: the bias estimate converges to the force
  obs.initialize();
  Surrogate3Dof ship;
  ship.w = {0.0, 0.0, 0.0};
  // A held vessel: the "thrusters" (tau, known) balance an unknown NED force w; the observer must find b^ = w.
  ship.w = {15e3, -8e3, 0.0};
  ship.tau = {-15e3, 8e3, 0.0};
  for (int k = 0; k < 60000; ++k) {
    obs.set("sensor.northPosition", ship.x[0]);
    obs.set("sensor.eastPosition", ship.x[1]);
    obs.set("sensor.headingAngle", ship.x[2]);
    obs.set("force.surge", ship.tau[0]);
    obs.set("force.sway", ship.tau[1]);
    obs.set("torque.yaw", ship.tau[2]);
    obs.step(0.01);
    ship.step(0.01);
  }
  // Stationary ship: the bias balances -tau in NED (heading 0). The bias dynamics b_dot = -b/T + K3 y~ leave a
  // steady offset with y~ != 0 of order 1/(T K3) relative: below 2 % here.
  EXPECT_NEAR(obs.get("est.bias.north"), 15e3, 300.0);
  EXPECT_NEAR(obs.get("est.bias.east"), -8e3, 160.0);
}

TEST(NonlinearPassiveObserver, RejectsGainsThatBreakPassivity) {
  Harness obs("NonlinearPassiveObserver");
  obs.set("cutoff_frequency", 0.5);  // below w0 = 0.8976
  try {
    obs.initialize();
    FAIL() << "expected an error";
  } catch (const marops::Error& e) {
    EXPECT_NE(std::string(e.what()).find("cutoff_frequency"), std::string::npos) << e.what();
  }
}

}  // namespace
