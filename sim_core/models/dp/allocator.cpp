#include "marops/models/dp/allocator.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "marops/core/math/angles.hpp"

namespace marops::models {

using math::pi;
using math::wrap_to_pi;

Allocator::Allocator() : NativeComponent("Allocator", "thrust allocation: weighted pseudo-inverse, saturation, azimuth rate limits") {
  for (std::size_t i = 0; i < 2; ++i) {
    const std::string p = "azimuth" + std::to_string(i);
    real(p + ".x_rel_ap", &az_x_[i], Causality::parameter, "m", "azimuth position forward of the AP");
    real(p + ".y_rel_cl", &az_y_[i], Causality::parameter, "m", "azimuth position to starboard of the CL");
    real(p + ".max_force", &az_max_[i], Causality::parameter, "N", "azimuth thrust limit").min(0.0);
    real(p + ".initial_angle", &az_initial_angle_[i], Causality::parameter, "rad", "azimuth angle at the start");
  }
  real("tunnel.x_rel_ap", &tunnel_x_, Causality::parameter, "m", "tunnel thruster position forward of the AP");
  real("tunnel.y_rel_cl", &tunnel_y_, Causality::parameter, "m", "tunnel thruster position to starboard of the CL");
  real("tunnel.max_force", &tunnel_max_, Causality::parameter, "N", "tunnel thrust limit").min(0.0);
  real("azimuth_weight", &azimuth_weight_, Causality::parameter, "", "cost weight of azimuth force").min(1e-9);
  real("tunnel_weight", &tunnel_weight_, Causality::parameter, "", "cost weight of tunnel force").min(1e-9);
  real("max_azimuth_rate", &max_azimuth_rate_, Causality::parameter, "rad/s", "azimuth turning-rate limit").min(1e-6);
  real("steering_deadband", &steering_deadband_, Causality::parameter, "N", "below this force the angle is held").min(0.0);
  boolean("allow_reverse_thrust", &allow_reverse_thrust_, Causality::parameter, "azimuths may reverse their thrust");

  boolean("enable", &enable_, Causality::input, "allocation on");
  real("desiredGenForce.north", &tau_x_, Causality::input, "N", "demanded surge force (body x)");
  real("desiredGenForce.east", &tau_y_, Causality::input, "N", "demanded sway force (body y)");
  real("desiredGenForce.yaw", &tau_n_, Causality::input, "N.m", "demanded yaw moment");
  real("vessel.cg_x_rel_ap", &cg_x_, Causality::input, "m", "vessel CG forward of the AP");
  real("vessel.cg_y_rel_cl", &cg_y_, Causality::input, "m", "vessel CG to starboard of the CL");

  const auto deps = {"enable", "desiredGenForce.north", "desiredGenForce.east", "desiredGenForce.yaw"};
  real("azimuth0.angle", &az_angle_[0], Causality::output, "rad", "port azimuth angle").depends_on(deps);
  real("azimuth1.angle", &az_angle_[1], Causality::output, "rad", "starboard azimuth angle").depends_on(deps);
  real("azimuth0.force", &az_force_[0], Causality::output, "N", "port azimuth thrust command").depends_on(deps);
  real("azimuth1.force", &az_force_[1], Causality::output, "N", "starboard azimuth thrust command").depends_on(deps);
  real("tunnel.force", &tunnel_force_, Causality::output, "N", "tunnel thrust command").depends_on(deps);
  real("alloc.force.north", &alloc_x_, Causality::output, "N", "achieved surge force").depends_on(deps);
  real("alloc.force.east", &alloc_y_, Causality::output, "N", "achieved sway force").depends_on(deps);
  real("alloc.torque.yaw", &alloc_n_, Causality::output, "N.m", "achieved yaw moment").depends_on(deps);
  real("saturation_scale", &saturation_scale_, Causality::output, "", "best-effort scale s (1: feasible)").depends_on(deps);
}

void Allocator::on_initialize() {
  if (az_x_[0] == az_x_[1] && az_y_[0] == az_y_[1]) fail_parameter("azimuth1.y_rel_cl", "azimuths must not coincide");
  for (std::size_t i = 0; i < 2; ++i) az_angle_[i] = wrap_to_pi(az_initial_angle_[i]);
  az_force_.fill(0.0);
  tunnel_force_ = 0.0;
  achieved_force();
}

void Allocator::achieved_force() {
  alloc_x_ = alloc_y_ = alloc_n_ = 0.0;
  for (std::size_t i = 0; i < 2; ++i) {
    const double fx = az_force_[i] * std::cos(az_angle_[i]);
    const double fy = az_force_[i] * std::sin(az_angle_[i]);
    alloc_x_ += fx;
    alloc_y_ += fy;
    alloc_n_ += (az_x_[i] - cg_x_) * fy - (az_y_[i] - cg_y_) * fx;
  }
  alloc_y_ += tunnel_force_;
  alloc_n_ += (tunnel_x_ - cg_x_) * tunnel_force_;
}

bool Allocator::solve_redistributed(const Eigen::Matrix<double, 3, 5>& b, const Eigen::Matrix<double, 5, 1>& w_inv,
                                    const Eigen::Vector3d& tau, Eigen::Matrix<double, 5, 1>& u) const {
  // Weighted least-norm solution over the free thrusters; a thruster above its limit is fixed at the limit (same
  // direction) and the rest re-solved for the remainder (at most three rounds: there are three thrusters).
  Eigen::Matrix<double, 5, 1> mask = Eigen::Matrix<double, 5, 1>::Ones();
  Eigen::Matrix<double, 5, 1> fixed = Eigen::Matrix<double, 5, 1>::Zero();
  for (int round = 0; round < 3; ++round) {
    if (mask.sum() < 3.0) return false;  // fewer than three free force components cannot meet three demands
    const Eigen::Matrix<double, 5, 1> w = w_inv.cwiseProduct(mask);
    const Eigen::Matrix<double, 5, 3> bt_w = w.asDiagonal() * b.transpose();
    const Eigen::Matrix3d gram = b * bt_w;
    const Eigen::Vector3d residual = tau - b * fixed;
    u = fixed + bt_w * gram.inverse() * residual;
    bool violated = false;
    for (int i = 0; i < 2; ++i) {
      if (mask[2 * i] == 0.0) continue;
      const double f = std::hypot(u[2 * i], u[2 * i + 1]);
      const double limit = az_max_[static_cast<std::size_t>(i)];
      if (f > limit * (1.0 + 1e-12)) {
        fixed[2 * i] = u[2 * i] * limit / f;
        fixed[2 * i + 1] = u[2 * i + 1] * limit / f;
        mask[2 * i] = mask[2 * i + 1] = 0.0;
        violated = true;
      }
    }
    if (mask[4] != 0.0 && std::fabs(u[4]) > tunnel_max_ * (1.0 + 1e-12)) {
      fixed[4] = std::copysign(tunnel_max_, u[4]);
      mask[4] = 0.0;
      violated = true;
    }
    if (!violated) return std::isfinite(u.sum());
  }
  return false;
}

void Allocator::on_step(time_ns, time_ns dt) {
  if (!enable_) {
    az_force_.fill(0.0);
    tunnel_force_ = 0.0;
    saturation_scale_ = 1.0;
    achieved_force();
    return;
  }
  // Configuration matrix for the current CG (columns f0x f0y f1x f1y f_t).
  Eigen::Matrix<double, 3, 5> b;
  const double l0x = az_x_[0] - cg_x_, l0y = az_y_[0] - cg_y_;
  const double l1x = az_x_[1] - cg_x_, l1y = az_y_[1] - cg_y_;
  const double ltx = tunnel_x_ - cg_x_;
  b << 1.0, 0.0, 1.0, 0.0, 0.0,
       0.0, 1.0, 0.0, 1.0, 1.0,
       -l0y, l0x, -l1y, l1x, ltx;
  Eigen::Matrix<double, 5, 1> w_inv;
  w_inv << 1.0 / azimuth_weight_, 1.0 / azimuth_weight_, 1.0 / azimuth_weight_, 1.0 / azimuth_weight_, 1.0 / tunnel_weight_;
  Eigen::Vector3d tau(tau_x_, tau_y_, tau_n_);
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(tau[i])) tau[i] = 0.0;  // a non-finite demand gives no force rather than NaN thrust
  }
  // Redistributed pseudo-inverse for the whole demand; when infeasible, the largest s in [0, 1] for which s tau is
  // feasible (bisection: the attainable set is convex and contains 0, so feasibility along s tau is monotone; the
  // redistribution is a heuristic, not an exact QP, so s can be slightly conservative).
  Eigen::Matrix<double, 5, 1> u;
  double scale = 1.0;
  if (!solve_redistributed(b, w_inv, tau, u)) {
    double lo = 0.0, hi = 1.0;
    Eigen::Matrix<double, 5, 1> trial;
    u.setZero();
    for (int k = 0; k < 40; ++k) {
      const double mid = 0.5 * (lo + hi);
      if (solve_redistributed(b, w_inv, mid * tau, trial)) {
        lo = mid;
        u = trial;
      } else {
        hi = mid;
      }
    }
    scale = lo;
  }
  saturation_scale_ = scale;

  // Azimuth angles with rate limits, thrust projected on the actual direction.
  const double max_turn = max_azimuth_rate_ * to_seconds(dt);
  for (std::size_t i = 0; i < 2; ++i) {
    const double fx = u[2 * static_cast<int>(i)], fy = u[2 * static_cast<int>(i) + 1];
    double target = az_angle_[i];
    if (std::hypot(fx, fy) >= steering_deadband_) {
      target = std::atan2(fy, fx);
      if (allow_reverse_thrust_ && std::fabs(wrap_to_pi(target - az_angle_[i])) > 0.5 * pi) target = wrap_to_pi(target + pi);
    }
    const double turn = std::clamp(wrap_to_pi(target - az_angle_[i]), -max_turn, max_turn);
    az_angle_[i] = wrap_to_pi(az_angle_[i] + turn);
    // Signed projection of the desired force on the actual thrust axis.
    const double projected = fx * std::cos(az_angle_[i]) + fy * std::sin(az_angle_[i]);
    az_force_[i] = (allow_reverse_thrust_ || projected > 0.0) ? projected : 0.0;
  }
  tunnel_force_ = u[4];
  achieved_force();
}

}  // namespace marops::models
