#include "marops/models/dp/dp_controller.hpp"

#include <algorithm>
#include <cmath>

#include "marops/core/math/angles.hpp"

namespace marops::models {

using math::wrap_to_pi;

DPController::DPController()
    : NativeComponent("DPController", "nonlinear PID DP controller with a third-order reference model") {
  // Per degree of freedom: name, gain units and default gains (kp, ki, kd).
  struct Gains {
    const char* dof;
    const char* unit_p;
    const char* unit_i;
    const char* unit_d;
    double kp, ki, kd;
  };
  const Gains gains[3] = {{"surge", "N/m", "N/(m.s)", "N.s/m", 6.15e3, 61.5, 1.11e5},
                          {"sway", "N/m", "N/(m.s)", "N.s/m", 7.77e3, 77.7, 1.40e5},
                          {"heading", "N.m/rad", "N.m/(rad.s)", "N.m.s/rad", 5.97e5, 5.97e3, 1.075e7}};
  for (std::size_t i = 0; i < 3; ++i) {
    const Gains& g = gains[i];
    const std::string p = std::string("autopilot.") + g.dof;
    parameter(p + ".kp", &kp_[i], g.kp, g.unit_p, "proportional gain").min(0.0);
    parameter(p + ".ki", &ki_[i], g.ki, g.unit_i, "integral gain").min(0.0);
    parameter(p + ".kd", &kd_[i], g.kd, g.unit_d, "derivative gain").min(0.0);
  }
  parameter_vector({"max_force.surge", "max_force.sway", "max_torque.yaw"}, max_force_.data(), {150e3, 130e3, 1.5e6},
                   {"N", "N", "N.m"}, "force limits in surge and sway, yaw moment limit")
      .min(0.0);
  parameter("integral_limit_fraction", &integral_limit_fraction_, 0.5, "", "integral term limit / max force").range(0.0, 1.0);
  parameter("ref.natural_frequency", &ref_natural_frequency_, 0.1, "rad/s", "reference model w_r").min(1e-4);
  parameter("ref.damping", &ref_damping_, 1.0, "", "reference model zeta_r").min(1e-3);
  parameter("ref.max_speed", &ref_max_speed_, 0.5, "m/s", "desired-speed limit").min(1e-4);
  parameter("ref.max_yaw_rate", &ref_max_yaw_rate_, 0.05, "rad/s", "desired yaw-rate limit").min(1e-5);

  boolean("enable", &enable_, Causality::input, "DP on");
  real_vector({"sensor.northPosition", "sensor.eastPosition", "sensor.headingAngle"}, eta_.data(), Causality::input,
              {"m", "m", "rad"}, "position and heading (observer estimate)");
  real_vector({"sensor.surgeVelocity", "sensor.swayVelocity", "sensor.yawVelocity"}, nu_.data(), Causality::input,
              {"m/s", "m/s", "rad/s"}, "velocity in surge and sway, yaw rate");
  real_vector({"ref.north", "ref.east", "ref.psi"}, ref_.data(), Causality::input, {"m", "m", "rad"},
              "set-point position and heading");

  const auto deps = {"enable", "sensor.northPosition", "sensor.eastPosition", "sensor.headingAngle",
                     "sensor.surgeVelocity", "sensor.swayVelocity", "sensor.yawVelocity"};
  real_vector({"cmd.force.x", "cmd.force.y", "cmd.force.psi"}, cmd_.data(), Causality::output, {"N", "N", "N.m"},
              "commanded force in surge and sway, yaw moment")
      .depends_on(deps);
  real_vector({"desired.north", "desired.east", "desired.psi"}, desired_pos_.data(), Causality::output,
              {"m", "m", "rad"}, "reference-model position and heading");
  real_vector({"desired.north.vel", "desired.east.vel", "desired.psi.vel"}, desired_vel_.data(), Causality::output,
              {"m/s", "m/s", "rad/s"}, "reference-model velocity (north, east) and yaw rate");

  state("prefilter", prefilter_.data(), prefilter_.size());
  state("integral", integral_.data(), integral_.size());
  state("was_enabled", &was_enabled_);
  state("steps", &steps_);
}

void DPController::on_initialize() {
  if (ref_natural_frequency_ > 10.0) fail_parameter("ref.natural_frequency", "must be <= 10 rad/s");
  cmd_.fill(0.0);
  integral_.fill(0.0);
  was_enabled_ = false;
  steps_ = 0;
  reset_to_measurement();
}

void DPController::reset_to_measurement() {
  for (std::size_t i = 0; i < 3; ++i) {
    desired_pos_[i] = eta_[i];
    prefilter_[i] = eta_[i];
    desired_vel_[i] = 0.0;
  }
}

void DPController::on_step(time_ns, time_ns dt) {
  // The sensors of the first two steps are not yet valid in a Jacobi chain (the observer's first estimate arrives one
  // step late): the reference model tracks them and nothing is commanded.
  if (steps_ < 2) ++steps_;
  if (!enable_ || steps_ < 2) {
    cmd_.fill(0.0);
    integral_.fill(0.0);
    reset_to_measurement();
    was_enabled_ = false;
    return;
  }
  if (!was_enabled_) {
    reset_to_measurement();
    was_enabled_ = true;
  }
  const double h = to_seconds(dt);

  // Reference model (semi-implicit Euler, sub-steps of at most 0.1 s: w_r h <= 0.1 keeps it accurate).
  const double wr = ref_natural_frequency_;
  const int substeps = std::max(1, static_cast<int>(std::ceil(h * wr / 0.01)));
  const double hs = h / substeps;
  double target[3] = {ref_[0], ref_[1], 0.0};
  target[2] = prefilter_[2] + wrap_to_pi(ref_[2] - prefilter_[2]);
  for (int k = 0; k < substeps; ++k) {
    for (std::size_t i = 0; i < 3; ++i) {
      prefilter_[i] += hs * wr * (target[i] - prefilter_[i]);
      const double acc = wr * wr * (prefilter_[i] - desired_pos_[i]) - 2.0 * ref_damping_ * wr * desired_vel_[i];
      desired_vel_[i] += hs * acc;
    }
    // Speed limits: planar speed and yaw rate.
    const double speed = std::hypot(desired_vel_[0], desired_vel_[1]);
    if (speed > ref_max_speed_) {
      desired_vel_[0] *= ref_max_speed_ / speed;
      desired_vel_[1] *= ref_max_speed_ / speed;
    }
    desired_vel_[2] = std::clamp(desired_vel_[2], -ref_max_yaw_rate_, ref_max_yaw_rate_);
    for (std::size_t i = 0; i < 3; ++i) desired_pos_[i] += hs * desired_vel_[i];
  }

  // Errors in body axes.
  const double psi = eta_[2];
  const double c = std::cos(psi), s = std::sin(psi);
  const double en = eta_[0] - desired_pos_[0];
  const double ee = eta_[1] - desired_pos_[1];
  const double e[3] = {c * en + s * ee, -s * en + c * ee, wrap_to_pi(psi - desired_pos_[2])};
  const double nu_d[3] = {c * desired_vel_[0] + s * desired_vel_[1], -s * desired_vel_[0] + c * desired_vel_[1],
                          desired_vel_[2]};

  for (std::size_t i = 0; i < 3; ++i) {
    const double pd = -kp_[i] * e[i] - kd_[i] * (nu_[i] - nu_d[i]);
    const double unsat = pd - ki_[i] * integral_[i];
    // Conditional integration: hold z while saturated and the error would push further into saturation.
    const bool saturated_high = unsat > max_force_[i] && -e[i] > 0.0;
    const bool saturated_low = unsat < -max_force_[i] && -e[i] < 0.0;
    if (!saturated_high && !saturated_low) integral_[i] += h * e[i];
    if (ki_[i] > 0.0) {
      const double z_max = integral_limit_fraction_ * max_force_[i] / ki_[i];
      integral_[i] = std::clamp(integral_[i], -z_max, z_max);
    }
    cmd_[i] = std::clamp(pd - ki_[i] * integral_[i], -max_force_[i], max_force_[i]);
  }
}

}  // namespace marops::models
