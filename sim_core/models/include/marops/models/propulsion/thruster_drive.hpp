#pragma once
// ThrusterDrive: the electric drive of one thruster (frequency converter + motor), seen from its shaft.
//
// Reference (command_mode 0, default): ThrustCom is a demanded thrust T_c (N), turned into a shaft-speed reference by
// the inverse thrust law  n_ref = sign(T_c) sqrt(|T_c| / (rho D^4 K_T))  (rev/s), w_ref = 2 pi n_ref (rad/s).
// command_mode 1: ThrustCom is a shaft-speed reference in rad/s.
// Power limitation: the power plant's power_limit_factor f in [0, 1] is a thrust factor, so w_ref is scaled by sqrt(f).
// The reference is clipped to +/- max_shaft_speed.
// Shaft speed: first order with a rate limit (the drive's speed loop is stiff; the load torque enters the power only):
//   dw/dt = clamp((w_ref - w) / time_constant, -max_shaft_acceleration, +max_shaft_acceleration)
// advanced exactly over each step (exponential step, then the rate clip).
// Outputs: Shaft.f (rad/s; the thruster wants rpm: connect with factor 60/(2 pi)), P_el = max(0, w Q) / efficiency with
// Q = Shaft.e the load torque, P_demand = the power at the unlimited reference in steady state
// (2 pi n_ref rho D^5 K_Q n_ref^2 / efficiency), which the power plant uses to compute the limit factor.
#include "marops/core/native_component.hpp"

namespace marops::models {

class ThrusterDrive : public NativeComponent {
 public:
  ThrusterDrive();

 protected:
  void on_initialize() override;
  void on_step(time_ns t, time_ns dt) override;

 private:
  // The unlimited shaft-speed reference (rad/s) for a command.
  double speed_reference(double command) const;

  // Parameters: each one's name, default, unit and range stand in its declaration row in thruster_drive.cpp.
  std::int64_t command_mode_;
  double diameter_m_;
  double thrust_coefficient_;
  double torque_coefficient_;
  double water_density_;
  double time_constant_s_;
  double max_shaft_speed_rad_s_;
  double max_shaft_acceleration_rad_s2_;
  double efficiency_;
  double initial_shaft_speed_rad_s_;

  double thrust_command_ = 0.0;
  double shaft_torque_nm_ = 0.0;
  double power_limit_factor_ = 1.0;

  double shaft_speed_rad_s_ = 0.0;
  double shaft_speed_ref_rad_s_ = 0.0;
  double power_el_w_ = 0.0;
  double power_demand_w_ = 0.0;
};

}  // namespace marops::models
