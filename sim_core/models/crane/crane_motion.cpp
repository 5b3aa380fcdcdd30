#include "marops/models/crane/crane.hpp"

#include <algorithm>
#include <cmath>

#include "marops/core/math/constants.hpp"
#include "marops/core/math/frames.hpp"

// Motion transfer: the ship pose at the start of a macro step (non-finite inputs hold their last finite value),
// extrapolated over the step, and the tip's NED position, velocity and acceleration; posture heights for the power.
namespace marops::models::crane {

void Crane::snapshot_ship() {
  // Each input with the array that holds its last finite value (nullptr: a non-finite value becomes 0). The pose and
  // velocity hold in the step's start values ship_p0_, euler0_, ship_v0_.
  struct HeldInput {
    double* value;
    double* last;
  };
  const HeldInput inputs[] = {{ship_.position_ned_m.data(), ship_p0_.data()},
                               {ship_.euler_rad.data(), euler0_.data()},
                               {ship_.velocity_ned_m_per_s.data(), ship_v0_.data()},
                               {ship_.rate_body_rad_per_s.data(), last_rate_.data()},
                               {ship_.acceleration_body_m_per_s2.data(), nullptr},
                               {ship_.angular_acceleration_body_rad_per_s2.data(), nullptr},
                               {mount_ship_m_.data(), last_mount_.data()},
                               {cg_ship_m_.data(), last_cg_.data()}};
  for (const HeldInput& input : inputs) {
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(input.value[i])) {
        report(3);
        input.value[i] = input.last ? input.last[i] : 0.0;
      }
      if (input.last) input.last[i] = input.value[i];
    }
  }
  const Eigen::Matrix3d r = math::rotation_ned_from_body(euler0_.data());
  const Eigen::Vector3d omega(ship_.rate_body_rad_per_s.data());
  const Eigen::Vector3d nu = r.transpose() * ship_v0_;
  const Eigen::Vector3d nu_dot(ship_.acceleration_body_m_per_s2.data());
  // NED acceleration of the CG: R (nu_dot + omega x nu).
  ship_a0_ = r * (nu_dot + omega.cross(nu));
  math::euler_rates_bounded(euler0_.data(), ship_.rate_body_rad_per_s.data(), euler_rate0_.data());
  math::euler_rates_bounded(euler0_.data(), ship_.angular_acceleration_body_rad_per_s2.data(), euler_acc0_.data());
}

void Crane::estimate_jerk(double t_s) {
  // Third order: the jerk as the backward difference of the accelerations of two consecutive snapshots. The tip's
  // acceleration then changes by O(h^2) instead of O(h) from one macro step to the next (docs/models/crane.md).
  ship_j0_.setZero();
  euler_jerk0_ = {};
  const double dt = t_s - previous_snapshot_s_;
  if (ship_motion_extrapolation_ >= 3 && has_previous_snapshot_ && dt > 0.0) {
    for (int i = 0; i < 3; ++i) {
      ship_j0_[i] = (ship_a0_[i] - previous_acceleration_[i]) / dt;
      euler_jerk0_[i] = (euler_acc0_[i] - previous_euler_acceleration_[i]) / dt;
    }
  }
  for (int i = 0; i < 3; ++i) {
    previous_acceleration_[i] = ship_a0_[i];
    previous_euler_acceleration_[i] = euler_acc0_[i];
  }
  previous_snapshot_s_ = t_s;
  has_previous_snapshot_ = true;
}

void Crane::ship_attitude(double tau, double* euler) const {
  const double tau2 = tau * tau;
  for (int i = 0; i < 3; ++i) {
    euler[i] = euler0_[i] + euler_rate0_[i] * tau + 0.5 * euler_acc0_[i] * tau2 + euler_jerk0_[i] * tau2 * tau / 6.0;
  }
}

Eigen::Vector3d Crane::tip_relative_ned(double tau) const {
  double q[5], qd[5], qdd[5];
  interpolate(tau, q, qd, qdd);
  const JointPosition joints = joints_from_actuators(q[0], q[1], q[2], q[3]);
  const Eigen::Vector3d tip_ship = crane_to_ship(tip_in_crane_frame(geometry_.links, joints), Eigen::Vector3d(mount_ship_m_.data()));
  // AP/BL ship axes (z up) -> body axes (z down) relative to the CG.
  const Eigen::Vector3d r_body(tip_ship.x() - cg_ship_m_[0], tip_ship.y() - cg_ship_m_[1], -(tip_ship.z() - cg_ship_m_[2]));
  double euler[3];
  ship_attitude(tau, euler);
  return math::rotation_ned_from_body(euler) * r_body;
}

namespace {

// The Chebyshev-Lobatto points of [0, 1] for the fit and the inverse of their Vandermonde matrix (monomials in s).
struct TipFitBasis {
  static constexpr int n = 5;
  double nodes[n];
  Eigen::Matrix<double, n, n> inverse;
  TipFitBasis() {
    Eigen::Matrix<double, n, n> v;
    for (int j = 0; j < n; ++j) {
      nodes[j] = 0.5 * (1.0 - std::cos(math::pi * j / (n - 1)));
      double p = 1.0;
      for (int k = 0; k < n; ++k, p *= nodes[j]) v(j, k) = p;
    }
    inverse = v.fullPivLu().inverse();
  }
};

const TipFitBasis& tip_fit_basis() {
  static const TipFitBasis basis;
  return basis;
}

}  // namespace

void Crane::fit_tip_motion() {
  static_assert(TipFitBasis::n == tip_fit_degree + 1, "one node per coefficient");
  tip_fit_valid_ = false;
  const double h = step_length_s_;
  if (h <= 0.0) return;
  // The cubic Hermite of a cylinder stays within [min(q0, q1) - b, max(q0, q1) + b], b = 4/27 h (|qd0| + |qd1|)
  // (its basis functions h10, h11 are bounded by 4/27 on [0, 1]); inside the strokes there it is never clamped.
  for (int i = 1; i < 4; ++i) {
    const double b = 4.0 / 27.0 * h * (std::fabs(start_qd_[i]) + std::fabs(end_qd_[i]));
    if (std::min(start_q_[i], end_q_[i]) - b < geometry_.stroke_min_m[i - 1] ||
        std::max(start_q_[i], end_q_[i]) + b > geometry_.stroke_max_m[i - 1]) {
      return;
    }
  }
  const TipFitBasis& basis = tip_fit_basis();
  Eigen::Matrix<double, TipFitBasis::n, 3> values;
  for (int j = 0; j < TipFitBasis::n; ++j) values.row(j) = tip_relative_ned(basis.nodes[j] * h).transpose();
  const Eigen::Matrix<double, TipFitBasis::n, 3> coefficients = basis.inverse * values;
  for (int k = 0; k < TipFitBasis::n; ++k) tip_fit_[static_cast<std::size_t>(k)] = coefficients.row(k).transpose();
  tip_fit_valid_ = true;
}

Crane::TipKinematics Crane::tip_kinematics(double tau) const {
  Eigen::Vector3d w0, w1, w2;  // the tip relative to the CG (NED) and its first two time derivatives
  if (tip_fit_valid_) {
    // Horner in s for the polynomial and its derivatives d/ds, d2/ds2; d/dtau = (1/h) d/ds.
    const double h = step_length_s_, s = tau / h;
    w0 = tip_fit_[tip_fit_degree];
    w1.setZero();
    w2.setZero();
    for (int k = tip_fit_degree - 1; k >= 0; --k) {
      w2 = w2 * s + 2.0 * w1;
      w1 = w1 * s + w0;
      w0 = w0 * s + tip_fit_[static_cast<std::size_t>(k)];
    }
    w1 /= h;
    w2 /= h * h;
  } else {
    const double h = finite_difference_s;
    w0 = tip_relative_ned(tau);
    const Eigen::Vector3d wp = tip_relative_ned(tau + h);
    const Eigen::Vector3d wm = tip_relative_ned(tau - h);
    w1 = (wp - wm) / (2.0 * h);
    w2 = (wp - 2.0 * w0 + wm) / (h * h);
  }
  TipKinematics k;
  const double tau2 = tau * tau;
  k.position = ship_p0_ + ship_v0_ * tau + 0.5 * ship_a0_ * tau2 + ship_j0_ * (tau2 * tau / 6.0) + w0;
  k.velocity = ship_v0_ + ship_a0_ * tau + 0.5 * ship_j0_ * tau2 + w1;
  k.acceleration = ship_a0_ + ship_j0_ * tau + w2;
  return k;
}

void Crane::posture_heights(double tau, double& cg_z, double& tip_z) const {
  double q[5], qd[5], qdd[5];
  interpolate(tau, q, qd, qdd);
  const JointPosition joints = joints_from_actuators(q[0], q[1], q[2], q[3]);
  const LinkCentres c = link_centres(geometry_.links, joints);
  const double m = structure_mass_kg();
  cg_z = m > 0.0 ? (link_mass_kg_[0] * c.column.z() + link_mass_kg_[1] * c.main_boom.z() +
                    link_mass_kg_[2] * c.outer_boom.z() + link_mass_kg_[3] * c.telescope.z()) / m
                 : 0.0;
  tip_z = tip_in_crane_frame(geometry_.links, joints).z();
}

}  // namespace marops::models::crane
