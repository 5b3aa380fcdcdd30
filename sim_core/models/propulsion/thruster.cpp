#include "marops/models/propulsion/thruster.hpp"

#include <algorithm>
#include <cmath>

namespace marops::models {

PropellerThruster::PropellerThruster(std::string type_name, std::string description, bool steerable,
                                     double default_diameter_m, double default_max_thrust_n)
    : NativeComponent(std::move(type_name), std::move(description)),
      steerable_(steerable),
      diameter_m_(default_diameter_m),
      max_thrust_n_(default_max_thrust_n) {
  boolean("input_enabled", &enabled_, Causality::parameter, "false: the thruster gives no force");
  real("input_prop_diam", &diameter_m_, Causality::parameter, "m", "propeller diameter").min(1e-3);
  real("thrust_coefficient", &thrust_coefficient_, Causality::parameter, "", "open-water K_T at J = 0").min(0.0);
  real("torque_coefficient", &torque_coefficient_, Causality::parameter, "", "open-water K_Q at J = 0").min(0.0);
  real("max_thrust", &max_thrust_n_, Causality::parameter, "N", "thrust saturation").min(0.0);
  real("water_density", &water_density_, Causality::parameter, "kg/m3", "sea-water density").min(1.0);
  real("wake_fraction", &wake_fraction_, Causality::parameter, "", "w in V_a = (1 - w) V").range(0.0, 0.99);
  real("advance_slope", &advance_slope_, Causality::parameter, "", "k_J in K_T(J) = K_T0 - k_J J").min(0.0);
  real("input_x_rel_ap", &x_rel_ap_m_, Causality::parameter, "m", "position forward of the aft perpendicular");
  real("input_y_rel_cl", &y_rel_cl_m_, Causality::parameter, "m", "position to starboard of the centreline");
  real("input_z_rel_bl", &z_rel_bl_m_, Causality::parameter, "m", "position above the baseline");

  real("input_act_revs", &revs_rpm_, Causality::input, "rpm", "actual shaft speed");
  if (steerable_) {
    real("input_act_angle", &angle_rad_, Causality::input, "rad", "actual azimuth angle (0 forward, + to starboard)");
  }
  real_vector(cg_input_names(), cg_ship_m_.data(), Causality::input, {"m"}, cg_input_description);
  real("input_cg_surge_vel", &surge_vel_, Causality::input, "m/s", "vessel surge velocity at the CG");
  real("input_cg_sway_vel", &sway_vel_, Causality::input, "m/s", "vessel sway velocity at the CG");
  real("input_yaw_vel", &yaw_vel_, Causality::input, "rad/s", "vessel yaw rate");

  if (steerable_) {
    real("output_force_surge", &force_surge_n_, Causality::output, "N", "force in body x").depends_on({"input_act_revs", "input_act_angle"});
    real("output_force_sway", &force_sway_n_, Causality::output, "N", "force in body y").depends_on({"input_act_revs", "input_act_angle"});
  } else {
    real("output_force_surge", &force_surge_n_, Causality::output, "N", "force in body x").depends_on({"input_act_revs"});
    real("output_force_sway", &force_sway_n_, Causality::output, "N", "force in body y").depends_on({"input_act_revs"});
  }
  real("output_force_heave", &force_heave_n_, Causality::output, "N", "force in body z (zero)");
  real("output_thrust", &thrust_n_, Causality::output, "N", "thrust along the thrust axis").depends_on({"input_act_revs"});
  real("output_torque", &torque_nm_, Causality::output, "N.m", "load torque on the shaft").depends_on({"input_act_revs"});
  real("output_x_rel_ap", &out_x_rel_ap_m_, Causality::output, "m", "point of attack forward of the AP");
  real("output_y_rel_cl", &out_y_rel_cl_m_, Causality::output, "m", "point of attack to starboard of the CL");
  real("output_z_rel_bl", &out_z_rel_bl_m_, Causality::output, "m", "point of attack above the baseline");
}

void PropellerThruster::on_initialize() { compute_outputs(); }

void PropellerThruster::on_step(time_ns, time_ns) { compute_outputs(); }

void PropellerThruster::compute_outputs() {
  out_x_rel_ap_m_ = x_rel_ap_m_;
  out_y_rel_cl_m_ = y_rel_cl_m_;
  out_z_rel_bl_m_ = z_rel_bl_m_;
  force_heave_n_ = 0.0;
  if (!enabled_) {
    force_surge_n_ = force_sway_n_ = thrust_n_ = torque_nm_ = 0.0;
    return;
  }
  // Thrust axis in body axes: the azimuth angle, or pure sway for the tunnel.
  const double axis_x = steerable_ ? std::cos(angle_rad_) : 0.0;
  const double axis_y = steerable_ ? std::sin(angle_rad_) : 1.0;
  // Inflow at the thruster: rigid-body velocity of the point (lever arms from the CG).
  const double lever_x = x_rel_ap_m_ - cg_ship_m_[0];
  const double lever_y = y_rel_cl_m_ - cg_ship_m_[1];
  const double u_local = surge_vel_ - yaw_vel_ * lever_y;
  const double v_local = sway_vel_ + yaw_vel_ * lever_x;
  const double advance_speed = (1.0 - wake_fraction_) * (u_local * axis_x + v_local * axis_y);

  const double n = revs_rpm_ / 60.0;  // rev/s
  const double d = diameter_m_;
  const double d3 = d * d * d;
  double thrust = water_density_ * d3 * (d * thrust_coefficient_ * n * std::fabs(n) - advance_slope_ * n * advance_speed);
  // The advance correction reduces the thrust, never reverses it.
  if (thrust * n < 0.0) thrust = 0.0;
  thrust = std::clamp(thrust, -max_thrust_n_, max_thrust_n_);
  thrust_n_ = thrust;
  torque_nm_ = water_density_ * d3 * d * d * torque_coefficient_ * n * std::fabs(n);
  force_surge_n_ = thrust * axis_x;
  force_sway_n_ = thrust * axis_y;
}

PMAzimuth::PMAzimuth()
    : PropellerThruster("PMAzimuth", "permanent-magnet azimuth thruster: thrust and torque from shaft speed and angle",
                        true, 1.9, 75e3) {}

TunnelThruster::TunnelThruster()
    : PropellerThruster("TunnelThruster", "tunnel thruster: sway thrust and torque from shaft speed", false, 1.0,
                        28e3) {
  real("input_max_pitch", &max_pitch_, Causality::parameter, "", "pitch ratio P/D at which K_T, K_Q are given").min(1e-3);
}

}  // namespace marops::models
