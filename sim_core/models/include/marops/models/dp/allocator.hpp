#pragma once
// Allocator: thrust allocation for two azimuths (0 port, 1 starboard) and a bow tunnel thruster (Fossen 2011,
// sec. 12.3; Sorensen 2011, ch. 8).
//
// Each azimuth's force is split into body components (f_x, f_y), so with u = [f0x f0y f1x f1y f_t] the allocation
// tau = B u is linear with a constant configuration matrix (for a given CG):
//   X = f0x + f1x,  Y = f0y + f1y + f_t,  N = sum_i (l_x,i f_iy - l_y,i f_ix) + l_x,t f_t,
// l = thruster position - CG (x forward of the AP, y to starboard). Weighted least-norm solution:
//   u = W^-1 B^T (B W^-1 B^T)^-1 tau,  W = diag(azimuth_weight x4, tunnel_weight).
// Saturation: a thruster above its limit is fixed at the limit (same direction) and the others re-solved for the rest
// (redistributed pseudo-inverse, Durham 1993). Best effort when even that fails: the largest s in [0, 1] for which
// s tau is feasible (bisection), so the achieved force s tau keeps the demanded direction.
// Then per azimuth: angle_d = atan2(f_y, f_x) (held when |f| is below steering_deadband); with reverse thrust
// allowed the azimuth turns to angle_d or angle_d + pi, whichever is nearer; the angle moves at most
// max_azimuth_rate * dt per step; the thrust command is the signed projection of the desired (f_x, f_y) on the actual
// thrust axis (negative only with allow_reverse_thrust), so nothing is pushed the wrong way while turning.
// Inputs desiredGenForce.{north,east,yaw} are body-frame X, Y, N (names kept from the original). Outputs: azimuth
// angles (rad, 0 forward, + to starboard) and thrust commands (N), tunnel force (N, + to starboard), and the
// generalised force the commands achieve (alloc.force.north/east = body X/Y, alloc.torque.yaw = N), saturation_scale s.
// enable = false: every force zero, angles held.
#include <array>

#include <Eigen/Core>

#include "marops/core/native_component.hpp"
#include "marops/models/gunnerus_defaults.hpp"

namespace marops::models {

class Allocator : public NativeComponent {
 public:
  Allocator();

 protected:
  void on_initialize() override;
  void on_step(time_ns t, time_ns dt) override;

 private:
  void achieved_force();
  // u meeting tau within every limit (redistributing saturated thrusters); false when infeasible.
  bool solve_redistributed(const Eigen::Matrix<double, 3, 5>& b, const Eigen::Matrix<double, 5, 1>& w_inv,
                           const Eigen::Vector3d& tau, Eigen::Matrix<double, 5, 1>& u) const;

  std::array<double, 2> az_x_{1.5, 1.5}, az_y_{-2.0, 2.0}, az_max_{75e3, 75e3}, az_initial_angle_{0.0, 0.0};
  double tunnel_x_ = 30.0, tunnel_y_ = 0.0, tunnel_max_ = 28e3;
  double azimuth_weight_ = 1.0, tunnel_weight_ = 1.0;
  double max_azimuth_rate_ = 0.4;
  double steering_deadband_ = 500.0;
  bool allow_reverse_thrust_ = true;

  bool enable_ = false;
  double tau_x_ = 0.0, tau_y_ = 0.0, tau_n_ = 0.0;
  double cg_x_ = gunnerus_defaults::cg_m[0], cg_y_ = gunnerus_defaults::cg_m[1];

  std::array<double, 2> az_angle_{}, az_force_{};
  double tunnel_force_ = 0.0;
  double alloc_x_ = 0.0, alloc_y_ = 0.0, alloc_n_ = 0.0;
  double saturation_scale_ = 1.0;
};

}  // namespace marops::models
