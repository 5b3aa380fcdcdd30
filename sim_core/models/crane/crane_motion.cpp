#include "marops/models/crane/crane.hpp"

#include <cmath>

// Motion transfer: the ship pose at the start of a macro step (non-finite inputs hold their last finite value),
// extrapolated over the step, and the tip's NED position, velocity and acceleration; posture heights for the power.
namespace marops::models::crane {

namespace {

// Rotation body (Fossen: x forward, y starboard, z down) -> NED, zyx Euler angles.
Eigen::Matrix3d rotation_ned_from_body(const double* euler) {
  const double cf = std::cos(euler[0]), sf = std::sin(euler[0]);
  const double ct = std::cos(euler[1]), st = std::sin(euler[1]);
  const double cp = std::cos(euler[2]), sp = std::sin(euler[2]);
  Eigen::Matrix3d r;
  r << cp * ct, -sp * cf + cp * st * sf, sp * sf + cp * cf * st,
       sp * ct, cp * cf + sf * st * sp, -cp * sf + st * sp * cf,
       -st, ct * sf, ct * cf;
  return r;
}

// Euler-angle rates from body rates: Theta_dot = T(Theta) omega.
void euler_rates(const double* euler, const double* omega, double* rates) {
  const double cf = std::cos(euler[0]), sf = std::sin(euler[0]);
  const double ct = std::cos(euler[1]);
  const double ct_safe = std::fabs(ct) < 1e-6 ? (ct < 0 ? -1e-6 : 1e-6) : ct;
  const double tt = std::sin(euler[1]) / ct_safe;
  rates[0] = omega[0] + sf * tt * omega[1] + cf * tt * omega[2];
  rates[1] = cf * omega[1] - sf * omega[2];
  rates[2] = (sf * omega[1] + cf * omega[2]) / ct_safe;
}

double finite_or(double value, double fallback) { return std::isfinite(value) ? value : fallback; }

}  // namespace

void Crane::snapshot_ship() {
  // Non-finite inputs hold the last finite value.
  for (int i = 0; i < 3; ++i) {
    const double* inputs[8] = {&ship_position_ned_m_[i], &ship_euler_rad_[i], &ship_velocity_ned_m_per_s_[i],
                               &ship_rate_body_rad_per_s_[i], &ship_acceleration_body_m_per_s2_[i],
                               &ship_angular_acceleration_body_rad_per_s2_[i], &mount_ship_m_[i], &cg_ship_m_[i]};
    for (const double* x : inputs) {
      if (!std::isfinite(*x)) report(3);
    }
    ship_position_ned_m_[i] = finite_or(ship_position_ned_m_[i], ship_p0_[i]);
    ship_euler_rad_[i] = finite_or(ship_euler_rad_[i], euler0_[i]);
    ship_velocity_ned_m_per_s_[i] = finite_or(ship_velocity_ned_m_per_s_[i], ship_v0_[i]);
    ship_rate_body_rad_per_s_[i] = finite_or(ship_rate_body_rad_per_s_[i], last_rate_[i]);
    ship_acceleration_body_m_per_s2_[i] = finite_or(ship_acceleration_body_m_per_s2_[i], 0.0);
    ship_angular_acceleration_body_rad_per_s2_[i] = finite_or(ship_angular_acceleration_body_rad_per_s2_[i], 0.0);
    mount_ship_m_[i] = finite_or(mount_ship_m_[i], last_mount_[i]);
    cg_ship_m_[i] = finite_or(cg_ship_m_[i], last_cg_[i]);
    last_rate_[i] = ship_rate_body_rad_per_s_[i];
    last_mount_[i] = mount_ship_m_[i];
    last_cg_[i] = cg_ship_m_[i];
  }
  for (int i = 0; i < 3; ++i) {
    ship_p0_[i] = ship_position_ned_m_[i];
    ship_v0_[i] = ship_velocity_ned_m_per_s_[i];
    euler0_[i] = ship_euler_rad_[i];
  }
  const Eigen::Matrix3d r = rotation_ned_from_body(euler0_.data());
  const Eigen::Vector3d omega(ship_rate_body_rad_per_s_.data());
  const Eigen::Vector3d nu = r.transpose() * ship_v0_;
  const Eigen::Vector3d nu_dot(ship_acceleration_body_m_per_s2_.data());
  // NED acceleration of the CG: R (nu_dot + omega x nu).
  ship_a0_ = r * (nu_dot + omega.cross(nu));
  euler_rates(euler0_.data(), ship_rate_body_rad_per_s_.data(), euler_rate0_.data());
  euler_rates(euler0_.data(), ship_angular_acceleration_body_rad_per_s2_.data(), euler_acc0_.data());
}

void Crane::ship_attitude(double tau, double* euler) const {
  for (int i = 0; i < 3; ++i) euler[i] = euler0_[i] + euler_rate0_[i] * tau + 0.5 * euler_acc0_[i] * tau * tau;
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
  return rotation_ned_from_body(euler) * r_body;
}

Crane::TipKinematics Crane::tip_kinematics(double tau) const {
  const double h = finite_difference_s;
  const Eigen::Vector3d w0 = tip_relative_ned(tau);
  const Eigen::Vector3d wp = tip_relative_ned(tau + h);
  const Eigen::Vector3d wm = tip_relative_ned(tau - h);
  TipKinematics k;
  k.position = ship_p0_ + ship_v0_ * tau + 0.5 * ship_a0_ * tau * tau + w0;
  k.velocity = ship_v0_ + ship_a0_ * tau + (wp - wm) / (2.0 * h);
  k.acceleration = ship_a0_ + (wp - 2.0 * w0 + wm) / (h * h);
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
