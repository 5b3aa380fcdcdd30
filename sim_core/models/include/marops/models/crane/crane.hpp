#pragma once
// Crane: the Palfinger PK 65002 M knuckle-boom crane of R/V Gunnerus with winch, wire and payload
// (original: PalfingerCrane FMU; names after shared/design/gunnerus-interfaces.md; equations in docs/models/crane.md).
//
// Actuators: slew speed and three cylinder speeds, each the sum craneSetPoint1[i] + craneSetPoint2[i] (operator + tip
// controller), clamped to the speed limit, followed through a first-order lag (time constant) with an acceleration
// limit; lengths stop exactly at the strokes (speed 0 there, the integrated state is clamped). Winch: payout speed
// winchSetPoint + loadSetPoint, same actuator law, wire length within [wire_length_min, wire_length_max].
// The actuators are integrated exactly-stepped at the macro step (they do not depend on the load); inside a macro step
// the crane posture and the wire length follow cubic Hermite curves between the step's end values and rates.
//
// Motion transfer: the ship pose at the start of a macro step (shipMotion* inputs: CG NED position, Euler angles, NED
// velocity, body angular rates, optionally body accelerations) is extrapolated over the step (second order when the
// acceleration inputs are connected, first order otherwise), so the tip moves with the hull inside the step.
// Payload: point mass on a rigid wire from the moving tip, angle-free: states payload NED position and velocity (6, CVODE
// Adams); the wire tension is the Lagrange multiplier of |p - p_tip| = L(t) with Baumgarte stabilization; tension >= 0
// (a slack wire lets the payload fly). release drops the load: wire force zero from then on; the payload leaves the model
// (its position output holds).
//
// Outputs to the vessel: craneForce (NED weight of the structure, N) at cranePosition (its CG, rel AP/BL in ship axes,
// x forward, y starboard, z up); loadForce (NED force of the wire on the tip, N) at tipPositionShipFrame (rel AP/BL, ship
// axes). Bad set-points (non-finite) are replaced by 0 and counted in rejectedSetPoints; set-points beyond the speed
// limits are clamped and counted in clampedSetPoints; non-finite ship motion inputs hold their last finite value. The
// integer output lastProblem tells the latest kind (problem_text gives the message).
// powerDemand (W, for the power plant's crane_load): idle power plus the positive mechanical power of lifting the
// structure and the payload relative to the ship and of the slew friction, divided by the hydraulic efficiency.
#include <array>
#include <string>

#include <Eigen/Dense>

#include "marops/core/continuous_component.hpp"
#include "marops/core/math/constants.hpp"
#include "marops/models/crane/crane_kinematics.hpp"
#include "marops/models/gunnerus_defaults.hpp"
#include "marops/models/vessel_cg.hpp"

namespace marops::models::crane {

class Crane : public ContinuousComponent {
 public:
  Crane();

  // Kinematic helpers for tests and controllers (valid after initialize).
  const CraneGeometry& geometry() const { return geometry_.links; }
  double structure_mass_kg() const;
  // Text of a lastProblem code: 0 none, 1 non-finite set-point replaced by 0, 2 set-point beyond a speed limit
  // clamped, 3 non-finite ship-motion input (last finite value held).
  static const char* problem_text(std::int64_t code);

 protected:
  std::size_t state_size() const override { return 6; }
  void initial_state(double* x) override;
  void derivatives(double t, const double* x, double* xdot) override;
  void update_outputs(double t, const double* x) override;
  void before_step(time_ns t, time_ns dt) override;
  void initialize_model() override;

 private:
  static constexpr double finite_difference_s = 1e-3;  // central differences of the tip's motion relative to the CG
  static constexpr double rehang_threshold_m = 0.5;  // wire stretched further than this: the payload is re-hung
  static constexpr int tip_fit_degree = 4;
  struct TipKinematics {
    Eigen::Vector3d position, velocity, acceleration;  // NED
  };
  // Actuator positions (theta1, cl1, cl2, cl3) and wire length at local time tau in the current macro step.
  void interpolate(double tau, double* q, double* qd, double* qdd) const;
  // NED of a crane-frame point for posture q at local time tau (ship pose extrapolated).
  Eigen::Vector3d tip_relative_ned(double tau) const;
  TipKinematics tip_kinematics(double tau) const;
  // The tip's motion relative to the CG (tip_relative_ned) over the macro step as a polynomial in s = tau / h of
  // degree tip_fit_degree, interpolating it at the Chebyshev-Lobatto points of the step; built in before_step when no
  // actuator can reach a stroke inside the step (the motion is then smooth), otherwise central differences are used.
  void fit_tip_motion();
  void ship_attitude(double tau, double* euler) const;
  void advance_actuators(double dt_s);
  double sanitize_set_point(double value);
  void snapshot_ship();
  // The jerk terms of the extrapolation from this snapshot (at t_s) and the previous one; then this one is kept.
  void estimate_jerk(double t_s);
  void report(std::int64_t problem);
  // Heights above the mount of the structure's CG and of the tip for the posture at local time tau (ship-relative).
  void posture_heights(double tau, double& cg_z, double& tip_z) const;
  // Rated load moment and capacity at the current outreach, load moment, utilisation and overload for this tension.
  void update_load_chart(double tension);

  // ---- parameters ----  (names, defaults, units and ranges: their declaration rows in crane.cpp)
  CraneGeometryParameters geometry_;  // links, strokes, slew and cylinder speed limits (crane_geometry.hpp)
  std::array<double, 4> link_mass_kg_;
  double payload_mass_kg_;
  double payload_damping_ns_per_m_;
  // Per actuator, in the order advance_actuators steps them (slew, cylinders 1..3, winch): the drive lag (s) and the
  // acceleration limit (rad/s2 for the slew, m/s2 for the others).
  std::array<double, 5> actuator_time_constant_s_;
  std::array<double, 5> actuator_acceleration_max_;
  double wire_initial_length_m_;
  double wire_length_min_m_;
  double wire_length_max_m_;
  double winch_speed_max_m_per_s_;
  double constraint_frequency_rad_per_s_;
  double gravity_m_per_s2_;
  double rated_moment_short_reach_nm_;
  double rated_moment_full_reach_nm_;
  double outreach_short_m_;
  double outreach_full_m_;
  std::int64_t actuator_substeps_;
  std::int64_t ship_motion_extrapolation_;
  double idle_power_w_;
  double hydraulic_efficiency_;
  double slew_friction_torque_nm_;

  // ---- inputs ----
  std::array<double, 4> set_point1_{};
  std::array<double, 4> set_point2_{};
  double winch_set_point_m_per_s_ = 0.0;
  double load_set_point_m_per_s_ = 0.0;
  bool release_ = false;
  // The vessel's motion: CG position and velocity (NED), attitude, body rates and body accelerations.
  struct ShipMotion {
    std::array<double, 3> position_ned_m{}, euler_rad{}, velocity_ned_m_per_s{};
    std::array<double, 3> rate_body_rad_per_s{}, acceleration_body_m_per_s2{}, angular_acceleration_body_rad_per_s2{};
  };
  ShipMotion ship_;
  std::array<double, 3> mount_ship_m_{5.517, 3.0, 6.624};
  std::array<double, 3> cg_ship_m_ = gunnerus_defaults::cg_m;
  double theta1_init_rad_ = -1.57;
  double cl1_init_m_ = 1.8;
  double cl2_init_m_ = 1.2;
  double cl3_init_m_ = 1.5;

  // ---- outputs ----
  std::array<double, 3> crane_force_ned_n_{};
  std::array<double, 3> crane_position_ship_m_{};
  std::array<double, 3> load_force_ned_n_{};
  std::array<double, 3> tip_position_ned_m_{};
  std::array<double, 3> tip_position_ship_m_{};
  std::array<double, 3> load_position_ned_m_{};
  std::array<double, 3> tip_velocity_ned_m_per_s_{};
  std::array<double, 3> load_velocity_ned_m_per_s_{};
  std::array<double, 4> state_out_{};
  std::array<double, 4> actuator_speed_out_{};
  double slew_angle_rad_ = 0.0, main_boom_angle_rad_ = 0.0, outer_boom_angle_rad_ = 0.0, telescope_m_ = 0.0;
  double outreach_m_ = 0.0, wire_length_out_m_ = 0.0, winch_speed_out_m_per_s_ = 0.0, wire_tension_n_ = 0.0;
  double load_moment_nm_ = 0.0, rated_load_moment_nm_ = 0.0, rated_capacity_kg_ = 0.0, utilisation_ = 0.0;
  double structure_mass_out_kg_ = 0.0;
  double power_demand_w_ = 0.0;
  bool overload_ = false;
  std::int64_t rejected_set_points_ = 0;
  std::int64_t clamped_set_points_ = 0;
  std::int64_t last_problem_ = 0;

  // ---- actuator state (declared state: saved and restored with the component) ----
  std::array<double, 4> actuator_position_{};  // theta1 (rad), cl1, cl2, cl3 (m)
  std::array<double, 4> actuator_speed_{};
  double wire_length_m_ = 5.0;
  double winch_speed_m_per_s_ = 0.0;
  bool released_ = false;

  // ---- current macro step (rebuilt in before_step; ship_p0_, ship_v0_, euler0_ and last_* also hold the last finite
  // ship-motion inputs for the next step: declared state) ----
  double step_start_s_ = 0.0;
  double step_length_s_ = 0.0;
  // The fitted tip motion of this macro step (fit_tip_motion): monomial coefficients in s, valid while tip_fit_valid_.
  std::array<Eigen::Vector3d, tip_fit_degree + 1> tip_fit_{};
  bool tip_fit_valid_ = false;
  std::array<double, 5> start_q_{}, start_qd_{}, end_q_{}, end_qd_{};  // 4 actuators + wire length
  Eigen::Vector3d ship_p0_ = Eigen::Vector3d::Zero(), ship_v0_ = Eigen::Vector3d::Zero(),
                  ship_a0_ = Eigen::Vector3d::Zero();
  std::array<double, 3> euler0_{}, euler_rate0_{}, euler_acc0_{};
  std::array<double, 3> last_rate_{}, last_mount_{}, last_cg_{};  // last finite inputs
  // Third-order extrapolation (ship_motion_extrapolation 3): the jerk of the CG (NED) and of the Euler angles from
  // the accelerations of this and the previous snapshot (declared state: previous_*).
  Eigen::Vector3d ship_j0_ = Eigen::Vector3d::Zero();
  std::array<double, 3> euler_jerk0_{};
  std::array<double, 3> previous_acceleration_{}, previous_euler_acceleration_{};
  double previous_snapshot_s_ = 0.0;
  bool has_previous_snapshot_ = false;
};

}  // namespace marops::models::crane
