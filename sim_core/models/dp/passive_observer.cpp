#include "marops/models/dp/passive_observer.hpp"

#include <cmath>

#include "marops/core/math/angles.hpp"

namespace marops::models {

using math::wrap_to_pi;

namespace {
// State layout.
constexpr int xi1 = 0;   // xi_1 per DOF (3)
constexpr int xi2 = 3;   // xi_2 per DOF (3), the wave-frequency motion estimate
constexpr int eta = 6;   // eta^ (north, east, yaw)
constexpr int bias = 9;  // b^ (NED forces)
constexpr int nu = 12;   // nu^ (surge, sway, yaw rate)
}  // namespace

NonlinearPassiveObserver::NonlinearPassiveObserver()
    : NativeComponent("NonlinearPassiveObserver", "passive nonlinear DP observer with wave filtering (Fossen & Strand 1999)") {
  real("mass", &mass_kg_, Causality::parameter, "kg", "vessel mass").min(1.0);
  real("yaw_inertia", &yaw_inertia_kgm2_, Causality::parameter, "kg.m2", "rigid-body yaw moment of inertia").min(1.0);
  real_vector({"added_mass.surge", "added_mass.sway", "added_mass.yaw"}, added_mass_.data(), Causality::parameter,
              {"kg", "kg", "kg.m2"}, "added mass in surge and sway, added inertia in yaw").min(0.0);
  real_vector({"damping.surge", "damping.sway", "damping.yaw"}, damping_.data(), Causality::parameter,
              {"N.s/m", "N.s/m", "N.m.s/rad"}, "linear damping in surge, sway and yaw").min(0.0);
  real("wave_frequency", &wave_frequency_, Causality::parameter, "rad/s", "wave-model peak frequency w0").min(1e-3);
  real("wave_damping", &wave_damping_, Causality::parameter, "", "wave-model damping lambda").range(1e-3, 1.0);
  real("notch_damping", &notch_damping_, Causality::parameter, "", "notch damping zeta_n (> lambda)").range(1e-3, 5.0);
  real("cutoff_frequency", &cutoff_frequency_, Causality::parameter, "rad/s", "filter cut-off w_c (> w0)").min(1e-3);
  real("bias_time_constant", &bias_time_constant_s_, Causality::parameter, "s", "bias time constant T").min(1e-3);
  real_vector({"k4.surge", "k4.sway", "k4.yaw"}, k4_.data(), Causality::parameter, {"1/s2"},
              "K4 / M in surge, sway and yaw").min(0.0);
  real("k3_ratio", &k3_ratio_, Causality::parameter, "1/s", "K3 = k3_ratio K4").min(0.0);

  real_vector({"sensor.northPosition", "sensor.eastPosition", "sensor.headingAngle"}, measured_.data(),
              Causality::input, {"m", "m", "rad"}, "measured position and heading");
  real_vector({"force.surge", "force.sway", "torque.yaw"}, tau_.data(), Causality::input, {"N", "N", "N.m"},
              "thruster force and yaw moment, body axes");

  real_vector({"est.north", "est.east", "est.yaw"}, est_position_.data(), Causality::output, {"m", "m", "rad"},
              "estimated low-frequency position and heading");
  real_vector({"est.surge.vel", "est.sway.vel", "est.yaw.vel"}, est_vel_.data(), Causality::output,
              {"m/s", "m/s", "rad/s"}, "estimated velocity in surge, sway and yaw");
  real_vector({"est.surge.acc", "est.sway.acc", "est.yaw.acc"}, est_acc_.data(), Causality::output,
              {"m/s2", "m/s2", "rad/s2"}, "estimated acceleration in surge, sway and yaw");
  real_vector({"est.bias.north", "est.bias.east", "est.bias.yaw"}, est_bias_.data(), Causality::output,
              {"N", "N", "N.m"}, "estimated slowly varying force (north, east) and yaw moment");

  state("x", x_.data(), x_.size());
  state("started", &started_);
}

void NonlinearPassiveObserver::on_initialize() {
  if (notch_damping_ <= wave_damping_) fail_parameter("notch_damping", "must exceed wave_damping (zeta_n > lambda)");
  if (cutoff_frequency_ <= wave_frequency_) fail_parameter("cutoff_frequency", "must exceed wave_frequency (w_c > w0)");
  if (k3_ratio_ >= wave_frequency_) fail_parameter("k3_ratio", "must be below wave_frequency (K3/K4 < w0)");
  if (k3_ratio_ <= 1.0 / bias_time_constant_s_) fail_parameter("k3_ratio", "must exceed 1/bias_time_constant (K3/K4 > 1/T)");
  inertia_ = {mass_kg_ + added_mass_[0], mass_kg_ + added_mass_[1], yaw_inertia_kgm2_ + added_mass_[2]};
  const double zl = notch_damping_ - wave_damping_;
  for (std::size_t i = 0; i < 3; ++i) {
    k1a_[i] = -2.0 * zl * cutoff_frequency_ / wave_frequency_;
    k1b_[i] = 2.0 * wave_frequency_ * zl;
    k4_full_[i] = inertia_[i] * k4_[i];
  }
  x_.fill(0.0);
  started_ = false;
  update_outputs();
}

void NonlinearPassiveObserver::derivatives(const State& x, State& dx) const {
  const double w0 = wave_frequency_;
  // Innovation, heading error wrapped.
  const std::array<double, 3>& y = measured_;
  double e[3];
  for (int i = 0; i < 3; ++i) e[i] = y[i] - (x[eta + i] + x[xi2 + i]);
  e[2] = wrap_to_pi(e[2]);
  const double c = std::cos(measured_[2]), s = std::sin(measured_[2]);
  for (int i = 0; i < 3; ++i) {
    dx[xi1 + i] = x[xi2 + i] + k1a_[i] * e[i];
    dx[xi2 + i] = -w0 * w0 * x[xi1 + i] - 2.0 * wave_damping_ * w0 * x[xi2 + i] + k1b_[i] * e[i];
    dx[bias + i] = -x[bias + i] / bias_time_constant_s_ + k3_ratio_ * k4_full_[i] * e[i];
  }
  // eta^_dot = R nu^ + K2 y~
  dx[eta + 0] = c * x[nu + 0] - s * x[nu + 1] + cutoff_frequency_ * e[0];
  dx[eta + 1] = s * x[nu + 0] + c * x[nu + 1] + cutoff_frequency_ * e[1];
  dx[eta + 2] = x[nu + 2] + cutoff_frequency_ * e[2];
  // M nu^_dot = -D nu^ + R^T (b^ + K4 y~) + tau
  const double gn = x[bias + 0] + k4_full_[0] * e[0];
  const double ge = x[bias + 1] + k4_full_[1] * e[1];
  const double gy = x[bias + 2] + k4_full_[2] * e[2];
  dx[nu + 0] = (-damping_[0] * x[nu + 0] + c * gn + s * ge + tau_[0]) / inertia_[0];
  dx[nu + 1] = (-damping_[1] * x[nu + 1] - s * gn + c * ge + tau_[1]) / inertia_[1];
  dx[nu + 2] = (-damping_[2] * x[nu + 2] + gy + tau_[2]) / inertia_[2];
}

void NonlinearPassiveObserver::on_step(time_ns, time_ns dt) {
  if (!started_) {
    x_.fill(0.0);
    for (int i = 0; i < 3; ++i) x_[eta + i] = measured_[i];
    started_ = true;
  }
  const double h = to_seconds(dt);
  State k1, k2, k3, k4, tmp;
  derivatives(x_, k1);
  for (int i = 0; i < state_size; ++i) tmp[i] = x_[i] + 0.5 * h * k1[i];
  derivatives(tmp, k2);
  for (int i = 0; i < state_size; ++i) tmp[i] = x_[i] + 0.5 * h * k2[i];
  derivatives(tmp, k3);
  for (int i = 0; i < state_size; ++i) tmp[i] = x_[i] + h * k3[i];
  derivatives(tmp, k4);
  for (int i = 0; i < state_size; ++i) x_[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  update_outputs();
}

void NonlinearPassiveObserver::update_outputs() {
  State dx;
  if (started_) {
    derivatives(x_, dx);
  } else {
    dx.fill(0.0);
  }
  for (std::size_t i = 0; i < 3; ++i) {
    est_position_[i] = x_[eta + i];
    est_vel_[i] = x_[nu + i];
    est_acc_[i] = dx[nu + i];
    est_bias_[i] = x_[bias + i];
  }
}

}  // namespace marops::models
