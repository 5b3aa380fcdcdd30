#include "marops/models/crane/crane.hpp"

#include <algorithm>
#include <cmath>

// Outputs from the state: structure weight and its centre, wire force, tip and payload motion, joints, hydraulic power.
namespace marops::models::crane {

void Crane::update_outputs(double t, const double* x) {
  const double tau = t - step_start_s_;
  const TipKinematics tip = tip_kinematics(tau);
  double q[5], qd[5], qdd[5];
  interpolate(tau, q, qd, qdd);
  const JointPosition joints = joints_from_actuators(q[0], q[1], q[2], q[3]);
  const Eigen::Vector3d mount(mount_ship_m_.data());
  const Eigen::Vector3d tip_ship = crane_to_ship(tip_in_crane_frame(geometry_.links, joints), mount);

  // Structure: weight at the CG of the posture.
  const LinkCentres centres = link_centres(geometry_.links, joints);
  const double m_s = structure_mass_kg();
  Eigen::Vector3d cg_crane = link_mass_kg_[0] * centres.column + link_mass_kg_[1] * centres.main_boom +
                             link_mass_kg_[2] * centres.outer_boom + link_mass_kg_[3] * centres.telescope;
  cg_crane = m_s > 0.0 ? Eigen::Vector3d(cg_crane / m_s) : Eigen::Vector3d::Zero();
  const Eigen::Vector3d cg_ship = crane_to_ship(cg_crane, mount);

  // Wire force: lambda recomputed from the right-hand side at this time.
  double tension = 0.0;
  Eigen::Vector3d load_force = Eigen::Vector3d::Zero();
  const Eigen::Vector3d p(x[0], x[1], x[2]), v(x[3], x[4], x[5]);
  if (!released_) {
    double xdot[6];
    derivatives(t, x, xdot);
    const Eigen::Vector3d a(xdot[3], xdot[4], xdot[5]);
    const Eigen::Vector3d free_acc =
        Eigen::Vector3d(0.0, 0.0, gravity_m_per_s2_) - (payload_damping_ns_per_m_ / payload_mass_kg_) * v;
    // m a = m free_acc - F_on_payload_from_wire; the wire pulls the tip with the opposite force.
    load_force = payload_mass_kg_ * (free_acc - a);
    tension = load_force.norm();
  }

  for (int i = 0; i < 3; ++i) {
    crane_force_ned_n_[i] = i == 2 ? m_s * gravity_m_per_s2_ : 0.0;
    crane_position_ship_m_[i] = cg_ship[i];
    load_force_ned_n_[i] = load_force[i];
    tip_position_ned_m_[i] = tip.position[i];
    tip_position_ship_m_[i] = tip_ship[i];
    load_position_ned_m_[i] = p[i];
    tip_velocity_ned_m_per_s_[i] = tip.velocity[i];
    load_velocity_ned_m_per_s_[i] = v[i];
  }
  for (int i = 0; i < 4; ++i) {
    state_out_[i] = q[i];
    actuator_speed_out_[i] = qd[i];
  }
  slew_angle_rad_ = joints.theta1_rad;
  main_boom_angle_rad_ = joints.theta2_rad;
  outer_boom_angle_rad_ = joints.theta3_rad;
  telescope_m_ = joints.d4_m;
  outreach_m_ = outreach(geometry_.links, joints);
  wire_length_out_m_ = q[4];
  winch_speed_out_m_per_s_ = qd[4];
  wire_tension_n_ = tension;

  update_load_chart(tension);

  // Hydraulic power: lifting the structure's CG and the payload (tip rising or wire hauled in) relative to the ship,
  // and the slew friction; lowering is not regenerated.
  const double eps = finite_difference_s;
  double cg_plus, tip_plus, cg_minus, tip_minus;
  posture_heights(tau + eps, cg_plus, tip_plus);
  posture_heights(tau - eps, cg_minus, tip_minus);
  const double cg_rate = (cg_plus - cg_minus) / (2.0 * eps), tip_rate = (tip_plus - tip_minus) / (2.0 * eps);
  const double lift_structure = std::max(0.0, m_s * gravity_m_per_s2_ * cg_rate);
  const double lift_payload = std::max(0.0, tension * (tip_rate - qd[4]));
  const double slew = slew_friction_torque_nm_ * std::fabs(qd[0]);
  power_demand_w_ = idle_power_w_ + (lift_structure + lift_payload + slew) / hydraulic_efficiency_;
}

}  // namespace marops::models::crane
