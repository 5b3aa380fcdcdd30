#include "marops/models/vessel/vessel_model.hpp"

#include <cmath>

#include "marops/core/math/frames.hpp"

// The equations of motion: kinematics, current, restoring, Coriolis and damping, and the outputs from the state.
namespace marops::models {

using math::cross;
using math::rotate;
using math::rotate_transposed;

void VesselModel::before_step(time_ns t, time_ns dt) {
  check_environment_inputs();
  const double t_s = to_seconds(t);
  environment_.update(t_s, environment_target());
  const double* x = state();
  compute_external(x);
  refresh_wave_coefficients(t_s + 0.5 * to_seconds(dt), x[5]);
  anchor_wave_phases(t_s, t_s + to_seconds(dt), x);
}

void VesselModel::derivatives(double t, const double* x, double* xdot) {
  const double* angles = x + 3;
  const double* v = x + 6;   // u, v, w
  const double* w = x + 9;   // p, q, r
  double r[9];
  math::rotation_ned_from_body(angles[0], angles[1], angles[2], r);

  // Kinematics: position rate R v, Euler-angle rate T(Theta) omega.
  rotate(r, v, xdot);
  math::euler_rates(angles, w, xdot + 3);

  // Current: body-axis velocity nu_c and its rate R^T a_c - omega x nu_c.
  double cn, ce, can, cae;
  environment_.current_ned(t, cn, ce, can, cae);
  const double c_ned[3] = {cn, ce, 0.0}, a_ned[3] = {can, cae, 0.0};
  double vc[3], ac[3], wxvc[3];
  rotate_transposed(r, c_ned, vc);
  rotate_transposed(r, a_ned, ac);
  cross(w, vc, wxvc);
  const double vr[3] = {v[0] - vc[0], v[1] - vc[1], v[2] - vc[2]};

  // Loads.
  compute_waves(t, x, last_wave_);
  compute_wind(t, x, last_wind_);
  // Linear restoring about the calm-water equilibrium (down = 0, level).
  const double z = x[2], roll = angles[0], pitch = angles[1];
  double restoring[6] = {0.0, 0.0, restoring_[2] * z + restoring_heave_pitch_ * pitch, restoring_[3] * roll,
                         restoring_[4] * pitch + restoring_heave_pitch_ * z, 0.0};
  if (use_database_) restoring_from_database(x, restoring);
  // Linear seakeeping convention: wave, wind and hydrostatic forces are computed in the heading-aligned level frame
  // and applied as body-axis forces without a roll/pitch rotation (small angles). Rotating the vertical forces by
  // the wave-frequency roll would give second-order mean sway forces (sin(phi) F3) that linear theory does not have.
  double f_body[3];
  for (int k = 0; k < 3; ++k) f_body[k] = last_wave_[k] + last_wind_[k] - restoring[k];
  double tau[6];
  for (int k = 0; k < 3; ++k) {
    tau[k] = external_body_[k] + f_body[k];
    tau[3 + k] = external_body_[3 + k] + last_wave_[3 + k] + last_wind_[3 + k] - restoring[3 + k];
  }

  // Coriolis-centripetal terms of the horizontal-plane (manoeuvring) motion u, v, r, as in Fossen's unified
  // manoeuvring-seakeeping model: the oscillatory heave, roll and pitch velocities enter the seakeeping part
  // linearly. Applying the full 6-DOF C_RB(nu) and C_A(nu_r) to wave-frequency motions would create spurious mean
  // forces (m p w, A33 p w) that make a rolling, heaving hull drift sideways.
  //   C_RB nu = m [-r v, r u, 0; 0, 0, 0];  C_A(nu_r) nu_r = [-r A22 v_r, r A11 u_r, 0; 0, 0, (A22 - A11) u_r v_r]
  const double r_yaw = w[2];
  const double coriolis[6] = {-mass_kg_ * r_yaw * v[1] - added_mass_[1] * r_yaw * vr[1],
                              mass_kg_ * r_yaw * v[0] + added_mass_[0] * r_yaw * vr[0],
                              0.0,
                              0.0,
                              0.0,
                              (added_mass_[1] - added_mass_[0]) * vr[0] * vr[1]};

  const double nu_r[6] = {vr[0], vr[1], vr[2], w[0], w[1], w[2]};
  double damping[6];
  for (int d = 0; d < 6; ++d) damping[d] = damping_linear_total_[d] * nu_r[d];
  damping[0] += quadratic_damping_[0] * std::fabs(vr[0]) * vr[0];
  damping[1] += quadratic_damping_[1] * std::fabs(vr[1]) * vr[1];
  damping[3] += quadratic_roll_total_ * std::fabs(w[0]) * w[0];
  damping[5] += quadratic_damping_[3] * std::fabs(w[2]) * w[2];

  if (use_database_) {
    double rhs[6], current_rate[3];
    for (int k = 0; k < 6; ++k) rhs[k] = tau[k] - coriolis[k] - damping[k];
    for (int k = 0; k < 3; ++k) current_rate[k] = ac[k] - wxvc[k];
    cummins_accelerations(x, nu_r, rhs, current_rate, xdot);
    return;
  }
  for (int k = 0; k < 3; ++k) {
    const double rhs = tau[k] - coriolis[k] - damping[k] +
                       added_mass_[k] * (ac[k] - wxvc[k]);
    xdot[6 + k] = rhs / mass_total_[static_cast<std::size_t>(k)];
  }
  // (the current-rate term M_A nu_c_dot above uses nu_c_dot = R^T a_c - w x nu_c)
  for (int k = 0; k < 3; ++k) {
    const double rhs = tau[3 + k] - coriolis[3 + k] - damping[3 + k];
    xdot[9 + k] = rhs / mass_total_[static_cast<std::size_t>(3 + k)];
  }
}

void VesselModel::update_outputs(double t, const double* x) {
  anchor_wave_phases(t, t, x);
  derivatives(t, x, xdot_scratch_.data());
  for (int k = 0; k < 3; ++k) {
    ned_[k] = x[k];
    angles_[k] = x[3 + k];
    linear_velocity_[k] = x[6 + k];
    angular_velocity_[k] = x[9 + k];
    linear_acceleration_[k] = xdot_scratch_[6 + k];
    angular_acceleration_[k] = xdot_scratch_[9 + k];
    ned_velocity_[k] = xdot_scratch_[k];
  }
  wave_elevation_ = environment_.elevation_from_phases(t, wave_cos_[0].data(), wave_cos_[1].data());
  for (int d = 0; d < 6; ++d) {
    wave_force_out_[d] = last_wave_[d];
    wind_force_out_[d] = last_wind_[d];
    external_force_out_[d] = external_body_[d];
  }
}

}  // namespace marops::models
