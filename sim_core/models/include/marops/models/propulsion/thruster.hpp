#pragma once
// Propeller thrusters of the Gunnerus twin: PMAzimuth (steerable, two aft) and TunnelThruster (bow, fixed athwartship).
//
// Thrust and shaft torque from the shaft speed n (rev/s, from input_act_revs in rpm), open-water coefficients
// (Fossen 2011, ch. 9):
//   T = rho D^4 K_T n|n| - k_J rho D^3 n V_a      (k_J: slope of K_T(J) = K_T0 - k_J J, J = V_a / (|n| D))
//   Q = rho D^5 K_Q n|n|
//   |T| <= max_thrust
// V_a = (1 - w) * (inflow velocity along the thrust axis at the thruster, from the vessel's surge, sway and yaw rate).
// The azimuth directs T at input_act_angle (rad, 0 = thrust forward, positive towards starboard); the tunnel thruster
// pushes to starboard for positive revolutions. Forces are in body axes (surge forward, sway starboard, heave down);
// the point of attack is relative to the aft perpendicular and baseline (x forward, y starboard, z up), ready for
// the vessel's additionalBodyForce[i]. output_torque is the load torque on the shaft (N m) for the drive's Shaft.e.
// Parameters: input_prop_diam (m, > 0), thrust_coefficient, torque_coefficient (>= 0), max_thrust (N, >= 0),
// water_density (kg/m^3, > 0), wake_fraction in [0, 1), advance_slope (>= 0), input_enabled, the position.
#include "marops/core/native_component.hpp"
#include "marops/models/vessel_cg.hpp"

namespace marops::models {

class PropellerThruster : public NativeComponent {
 protected:
  PropellerThruster(std::string type_name, std::string description, bool steerable, double default_diameter_m,
                    double default_max_thrust_n);
  void on_initialize() override;
  void on_step(time_ns t, time_ns dt) override;
  void compute_outputs();

  bool steerable_;
  bool enabled_ = true;
  double diameter_m_;
  double thrust_coefficient_ = 0.40;
  double torque_coefficient_ = 0.060;
  double max_thrust_n_;
  double water_density_ = 1025.0;
  double wake_fraction_ = 0.0;
  double advance_slope_ = 0.0;
  double x_rel_ap_m_ = 0.0, y_rel_cl_m_ = 0.0, z_rel_bl_m_ = 0.0;

  double revs_rpm_ = 0.0;
  double angle_rad_ = 0.0;
  std::array<double, 3> cg_ship_m_{};  // input_cg_*, 0 when not connected
  double surge_vel_ = 0.0, sway_vel_ = 0.0, yaw_vel_ = 0.0;

  double force_surge_n_ = 0.0, force_sway_n_ = 0.0, force_heave_n_ = 0.0;
  double thrust_n_ = 0.0;
  double torque_nm_ = 0.0;
  double out_x_rel_ap_m_ = 0.0, out_y_rel_cl_m_ = 0.0, out_z_rel_bl_m_ = 0.0;
};

// Steerable permanent-magnet azimuth thruster (diameter 1.9 m by default).
class PMAzimuth : public PropellerThruster {
 public:
  PMAzimuth();
};

// Bow tunnel thruster (diameter 1.0 m by default). input_max_pitch is the pitch ratio P/D at which K_T and K_Q are
// given (fixed pitch: kept for interface compatibility with the original FMU; must be > 0).
class TunnelThruster : public PropellerThruster {
 public:
  TunnelThruster();

 private:
  double max_pitch_ = 1.0;
};

}  // namespace marops::models
