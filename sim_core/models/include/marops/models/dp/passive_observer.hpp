#pragma once
// NonlinearPassiveObserver: the passive nonlinear DP observer with wave filtering of Fossen and Strand (1999), in 3 DOF
// (north, east, yaw; Fossen 2011, sec. 11.4).
//
// Measurement y = eta + eta_w (sensor.northPosition, sensor.eastPosition, sensor.headingAngle); error y~ = y - y^ with
// y^ = eta^ + C_w xi^ (the yaw error wrapped to [-pi, pi)). Per DOF i the wave model is xi_i = (xi_1, xi_2),
// A_w,i = [0 1; -w0^2 -2 lambda w0], C_w,i = [0 1] (a second-order resonator at the wave peak frequency w0).
//   xi^_dot  = A_w xi^ + K1 y~
//   eta^_dot = R(psi_y) nu^ + K2 y~
//   b^_dot   = -T^-1 b^ + K3 y~
//   M nu^_dot = -D nu^ + R(psi_y)^T b^ + tau + R(psi_y)^T K4 y~
// with the gains of Fossen and Strand (1999, eq. 39-41): K1,i = [-2 (zeta_n - lambda) w_c / w0 ; 2 w0 (zeta_n - lambda)],
// K2 = diag(w_c), and K4 = M diag(k4), K3 = k3_ratio K4 (so the passivity condition 1/T < K3/K4 < w0 < w_c reads
// 1/bias_time_constant < k3_ratio < wave_frequency < cutoff_frequency; checked at initialize).
// tau = (force.surge, force.sway, torque.yaw) in body axes. The filter is discrete in time (as in a DP computer):
// classical RK4 over each step. The state starts at the first measurement (eta^ = y, everything else zero).
// Outputs: est.north, est.east, est.yaw (eta^), est.surge.vel, est.sway.vel, est.yaw.vel (nu^), est.*.acc (nu^_dot),
// est.bias.{north,east,yaw} (b^, N and N m).
#include <array>

#include "marops/core/native_component.hpp"
#include "marops/models/gunnerus_defaults.hpp"

namespace marops::models {

class NonlinearPassiveObserver : public NativeComponent {
 public:
  static constexpr int state_size = 15;  // xi (6), eta^ (3), b^ (3), nu^ (3)
  using State = std::array<double, state_size>;
  NonlinearPassiveObserver();

 protected:
  void on_initialize() override;
  void on_step(time_ns t, time_ns dt) override;

 private:
  void derivatives(const State& x, State& dx) const;
  void update_outputs();

  double mass_kg_ = gunnerus_defaults::mass_kg;
  double yaw_inertia_kgm2_ = 4.1237e7;  // mass_kg times the yaw radius of gyration 8.475 m squared, rounded
  // Surge, sway, yaw.
  std::array<double, 3> added_mass_{gunnerus_defaults::added_mass[0], gunnerus_defaults::added_mass[1], gunnerus_defaults::added_mass[5]};
  std::array<double, 3> damping_{gunnerus_defaults::linear_damping[0], gunnerus_defaults::linear_damping[1], gunnerus_defaults::linear_damping[5]};
  double wave_frequency_ = 0.8976;
  double wave_damping_ = 0.1;
  double notch_damping_ = 1.0;
  double cutoff_frequency_ = 1.1;
  double bias_time_constant_s_ = 1000.0;
  std::array<double, 3> k4_{0.03, 0.03, 0.03};
  double k3_ratio_ = 0.1;

  std::array<double, 3> measured_{};  // north, east, heading
  std::array<double, 3> tau_{};

  std::array<double, 3> est_position_{}, est_vel_{}, est_acc_{}, est_bias_{};

  // Derived at initialize.
  std::array<double, 3> inertia_{}, k1a_{}, k1b_{}, k4_full_{};
  State x_{};
  bool started_ = false;
};

}  // namespace marops::models
