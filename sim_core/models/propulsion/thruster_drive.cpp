#include "marops/models/propulsion/thruster_drive.hpp"

#include <algorithm>
#include <cmath>

#include "marops/core/math/constants.hpp"

namespace marops::models {

using math::two_pi;

ThrusterDrive::ThrusterDrive()
    : NativeComponent("ThrusterDrive", "thruster drive: shaft-speed first order with rate limit, electrical power") {
  parameter("command_mode", &command_mode_, 0, "0: ThrustCom is thrust (N); 1: shaft speed (rad/s)").range(0, 1);
  parameter("prop_diam", &diameter_m_, 1.9, "m", "propeller diameter of the driven thruster").min(1e-3);
  parameter("thrust_coefficient", &thrust_coefficient_, 0.40, "", "K_T for the inverse thrust law").min(1e-6);
  parameter("torque_coefficient", &torque_coefficient_, 0.060, "", "K_Q for the demanded power").min(0.0);
  parameter("water_density", &water_density_, 1025.0, "kg/m3", "sea-water density").min(1.0);
  parameter("time_constant", &time_constant_s_, 1.0, "s", "shaft-speed time constant").min(1e-3);
  parameter("max_shaft_speed", &max_shaft_speed_rad_s_, 26.0, "rad/s", "shaft-speed limit").min(1e-6);
  parameter("max_shaft_acceleration", &max_shaft_acceleration_rad_s2_, 5.0, "rad/s2", "shaft-speed rate limit").min(1e-6);
  parameter("efficiency", &efficiency_, 0.95, "", "drive + motor efficiency").range(0.01, 1.0);
  parameter("initial_shaft_speed", &initial_shaft_speed_rad_s_, 0.0, "rad/s", "shaft speed at the start");

  real("ThrustCom", &thrust_command_, Causality::input, "N", "demanded thrust (mode 0) or shaft speed in rad/s (mode 1)");
  real("Shaft.e", &shaft_torque_nm_, Causality::input, "N.m", "load torque from the thruster");
  real("power_limit_factor", &power_limit_factor_, Causality::input, "", "thrust factor in [0, 1] from the power plant");

  real("Shaft.f", &shaft_speed_rad_s_, Causality::output, "rad/s", "shaft speed");
  real("shaft_speed_ref", &shaft_speed_ref_rad_s_, Causality::output, "rad/s", "limited shaft-speed reference");
  real("P_el", &power_el_w_, Causality::output, "W", "electrical power drawn").depends_on({"Shaft.e"});
  real("P_demand", &power_demand_w_, Causality::output, "W", "power at the unlimited reference").depends_on({"ThrustCom"});
}

double ThrusterDrive::speed_reference(double command) const {
  if (command_mode_ == 1) return std::clamp(command, -max_shaft_speed_rad_s_, max_shaft_speed_rad_s_);
  const double d2 = diameter_m_ * diameter_m_;
  const double n_ref = std::copysign(std::sqrt(std::fabs(command) / (water_density_ * d2 * d2 * thrust_coefficient_)), command);
  return std::clamp(two_pi * n_ref, -max_shaft_speed_rad_s_, max_shaft_speed_rad_s_);
}

void ThrusterDrive::on_initialize() {
  if (std::fabs(initial_shaft_speed_rad_s_) > max_shaft_speed_rad_s_) {
    fail_parameter("initial_shaft_speed", "exceeds max_shaft_speed");
  }
  shaft_speed_rad_s_ = initial_shaft_speed_rad_s_;
  shaft_speed_ref_rad_s_ = shaft_speed_rad_s_;
  power_el_w_ = 0.0;
  power_demand_w_ = 0.0;
}

void ThrusterDrive::on_step(time_ns, time_ns dt) {
  const double h = to_seconds(dt);
  const double w_unlimited = speed_reference(thrust_command_);
  // Thrust ~ w^2: a thrust factor f scales the speed by sqrt(f).
  const double factor = std::isfinite(power_limit_factor_) ? std::clamp(power_limit_factor_, 0.0, 1.0) : 0.0;
  shaft_speed_ref_rad_s_ = w_unlimited * std::sqrt(factor);

  // Exact first-order step, then the rate limit.
  double delta = (shaft_speed_ref_rad_s_ - shaft_speed_rad_s_) * (1.0 - std::exp(-h / time_constant_s_));
  const double max_delta = max_shaft_acceleration_rad_s2_ * h;
  delta = std::clamp(delta, -max_delta, max_delta);
  shaft_speed_rad_s_ += delta;

  power_el_w_ = std::max(0.0, shaft_speed_rad_s_ * shaft_torque_nm_) / efficiency_;
  const double n_ref = w_unlimited / two_pi;
  const double d = diameter_m_;
  const double q_ref = water_density_ * d * d * d * d * d * torque_coefficient_ * n_ref * std::fabs(n_ref);
  power_demand_w_ = std::fabs(w_unlimited * q_ref) / efficiency_;
}

}  // namespace marops::models
