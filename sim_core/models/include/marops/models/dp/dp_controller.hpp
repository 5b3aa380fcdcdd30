#pragma once
// DPController: nonlinear PID dynamic-positioning controller with a third-order reference model (Fossen 2011,
// sec. 12.2.5 and 10.2.1).
//
// Reference model per DOF (north, east, heading), driven by ref.north, ref.east, ref.psi (heading unwrapped to the
// nearest equivalent of the current desired heading):
//   x_f_dot = w_r (r - x_f)                                    (first-order prefilter)
//   x_d_ddot = w_r^2 (x_f - x_d) - 2 zeta_r w_r x_d_dot        (mass-spring-damper), |x_d_dot| <= max speed
// which is the third-order model x_d / r = w_r^3 / ((s + w_r)(s^2 + 2 zeta_r w_r s + w_r^2)) while the speed limit is
// not active.
// Control law (body axes, e in body axes, psi error wrapped):
//   e = R(psi)^T (eta - eta_d),  nu_d = R(psi)^T eta_d_dot
//   tau = -Kp e - Ki z - Kd (nu - nu_d),  z_dot = e
// with Kp, Ki, Kd = diag of autopilot.{surge,sway,heading}.{kp,ki,kd}. The defaults follow Kp = M w_n^2,
// Kd = 2 zeta w_n M, Ki = Kp w_n / 10 for Gunnerus (M with added mass; see docs/models/dp.md).
// Anti-windup: each |Ki z| is clipped to integral_limit_fraction * max force, and z stops integrating while the output
// is saturated in the direction of the error. Outputs are clipped to max_force.surge, max_force.sway, max_torque.yaw.
// enable = false: outputs zero, integrators reset, the reference model follows the measured position (bumpless start).
// The first two steps after initialize count as disabled: in a Jacobi chain the observer's first estimate arrives one
// step late, and a reference model reset to its initial zero output would command a jump.
#include <array>

#include "marops/core/native_component.hpp"

namespace marops::models {

class DPController : public NativeComponent {
 public:
  DPController();

 protected:
  void on_initialize() override;
  void on_step(time_ns t, time_ns dt) override;

 private:
  void reset_to_measurement();

  // Parameters: each one's name, default, unit and range stand in its declaration row in dp_controller.cpp.
  std::array<double, 3> kp_;
  std::array<double, 3> ki_;
  std::array<double, 3> kd_;
  std::array<double, 3> max_force_;
  double integral_limit_fraction_;
  double ref_natural_frequency_;
  double ref_damping_;
  double ref_max_speed_;
  double ref_max_yaw_rate_;

  bool enable_ = false;
  std::array<double, 3> eta_{};  // sensor north, east, heading
  std::array<double, 3> nu_{};   // sensor surge, sway, yaw rate
  std::array<double, 3> ref_{};  // ref north, east, psi

  std::array<double, 3> cmd_{};
  std::array<double, 3> desired_pos_{};
  std::array<double, 3> desired_vel_{};

  // Internal state.
  std::array<double, 3> prefilter_{};
  std::array<double, 3> integral_{};
  bool was_enabled_ = false;
  int steps_ = 0;  // steps since initialize, counted to 2 (warm-up of the Jacobi chain)
};

}  // namespace marops::models
