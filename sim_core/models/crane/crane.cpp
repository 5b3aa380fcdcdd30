#include "marops/models/crane/crane.hpp"

#include <cmath>
#include <string>

// The crane's variables and declared state, its initialization and the start of each macro step.
namespace marops::models::crane {

Crane::Crane()
    : ContinuousComponent("Crane", "Palfinger PK 65002 M knuckle-boom crane with winch, wire and payload",
                          IntegratorOptions::Method::adams) {
  // Parameters: geometry (public Gunnerus crane model), strokes, masses, actuators, winch, payload, load chart.
  declare_crane_geometry(geometry_, [this](const std::string& name, double* member, const char* unit,
                                           const char* description) {
    return real(name, member, Causality::parameter, unit, description);
  });
  parameter_array("link_mass", link_mass_kg_.data(), {1524.0, 2236.0, 1264.0, 1000.0}, "kg",
                  "masses of column, main boom, outer boom, telescope", 0.0);
  parameter("payload_mass", &payload_mass_kg_, 700.0, "kg", "payload mass").range(1.0, 1.0e5);
  parameter("payload_damping", &payload_damping_ns_per_m_, 0.0, "N.s/m",
            "linear drag of the payload against still air").min(0.0);
  parameter("slew_time_constant", &actuator_time_constant_s_[0], 0.2, "s", "slew drive lag").min(1e-3);
  parameter("slew_acceleration_max", &actuator_acceleration_max_[0], 0.5, "rad/s2",
            "slew acceleration limit").min(1e-6);
  parameter_array("cylinder_time_constant", &actuator_time_constant_s_[1], {0.1, 0.1, 0.1}, "s",
                  "lag of cylinders 1..3 (main, outer, telescope)", 1e-3);
  parameter_array("cylinder_acceleration_max", &actuator_acceleration_max_[1], {1.0, 1.0, 2.0}, "m/s2",
                  "acceleration limits of cylinders 1..3", 1e-6);
  parameter("wire_initial_length", &wire_initial_length_m_, 5.0, "m", "wire length tip to payload at start")
      .min(0.1);
  parameter("wire_length_min", &wire_length_min_m_, 0.5, "m", "winch: shortest wire").min(0.1);
  parameter("wire_length_max", &wire_length_max_m_, 100.0, "m", "winch: longest wire").min(0.1);
  parameter("winch_speed_max", &winch_speed_max_m_per_s_, 1.0, "m/s", "winch speed limit").min(1e-6);
  parameter("winch_time_constant", &actuator_time_constant_s_[4], 0.05, "s", "winch drive lag").min(1e-3);
  parameter("winch_acceleration_max", &actuator_acceleration_max_[4], 5.0, "m/s2",
            "winch acceleration limit").min(1e-6);
  parameter("constraint_frequency", &constraint_frequency_rad_per_s_, 10.0, "rad/s",
            "Baumgarte stabilization of the wire constraint (critically damped)").range(0.0, 1000.0);
  parameter("g", &gravity_m_per_s2_, math::default_gravity_m_s2, "m/s2", "acceleration of gravity").range(0.0, 20.0);
  parameter("rated_moment_short_reach", &rated_moment_short_reach_nm_, 600.0e3, "N.m",
            "load chart: allowed load moment at the short reach").min(1.0);
  parameter("rated_moment_full_reach", &rated_moment_full_reach_nm_, 415.9e3, "N.m",
            "load chart: allowed load moment at full reach").min(1.0);
  parameter("outreach_short", &outreach_short_m_, 4.0, "m", "load chart: short reach").min(0.1);
  parameter("outreach_full", &outreach_full_m_, 20.3, "m", "load chart: full reach").min(0.1);
  parameter("actuator_substeps", &actuator_substeps_, 10, "actuator sub-steps per macro step")
      .range(1, 1000);
  parameter("ship_motion_extrapolation", &ship_motion_extrapolation_, 3,
            "order of the ship-motion extrapolation over a macro step: 2 from position, velocity and acceleration; 3 "
            "adds the jerk from the last two acceleration samples (docs/models/crane.md)")
      .range(2, 3);
  parameter("idle_power", &idle_power_w_, 5000.0, "W", "hydraulic power pack at standby").min(0.0);
  parameter("hydraulic_efficiency", &hydraulic_efficiency_, 0.7, "", "mechanical / electrical power")
      .range(0.05, 1.0);
  parameter("slew_friction_torque", &slew_friction_torque_nm_, 10000.0, "N.m", "slew bearing friction")
      .min(0.0);

  // Inputs.
  real_array("craneSetPoint1", set_point1_.data(), 4, Causality::input, "",
             "operator: slew speed (rad/s), cylinder speeds 1..3 (m/s)");
  real_array("craneSetPoint2", set_point2_.data(), 4, Causality::input, "",
             "tip controller: slew speed (rad/s), cylinder speeds 1..3 (m/s)");
  // A set-point within the actuator's speed limit (the parameter is read where the bound is needed: the limits live
  // in the crane's parameters, not here).
  for (const char* set_point : {"craneSetPoint1", "craneSetPoint2"}) {
    const std::string n = set_point;
    refine(n + "[1]").unit("rad/s").within_limit("slew_speed_max");
    for (int k = 1; k <= 3; ++k) {
      refine(n + "[" + std::to_string(k + 1) + "]").unit("m/s").within_limit("cylinder_speed_max[" + std::to_string(k) + "]");
    }
  }
  real("winchSetPoint", &winch_set_point_m_per_s_, Causality::input, "m/s", "winch payout speed (operator)")
      .within_limit("winch_speed_max");
  real("loadSetPoint", &load_set_point_m_per_s_, Causality::input, "m/s", "winch payout speed (AHC), added")
      .within_limit("winch_speed_max");
  boolean("release", &release_, Causality::input, "drop the load (latched)");
  real_vector({"shipMotionNorth", "shipMotionEast", "shipMotionDown"}, ship_.position_ned_m.data(), Causality::input,
              {"m"}, "vessel CG position, NED");
  real_vector({"shipMotionRoll", "shipMotionPitch", "shipMotionYaw"}, ship_.euler_rad.data(), Causality::input, {"rad"},
              "vessel roll, pitch and yaw");
  real_vector({"shipMotionNorthSpeed", "shipMotionEastSpeed", "shipMotionDownSpeed"}, ship_.velocity_ned_m_per_s.data(),
              Causality::input, {"m/s"}, "vessel CG velocity, NED");
  real_vector({"shipMotionRollSpeed", "shipMotionPitchSpeed", "shipMotionYawSpeed"}, ship_.rate_body_rad_per_s.data(),
              Causality::input, {"rad/s"}, "vessel body rates p, q, r");
  real_vector({"shipMotionSurgeAcceleration", "shipMotionSwayAcceleration", "shipMotionHeaveAcceleration"},
              ship_.acceleration_body_m_per_s2.data(), Causality::input, {"m/s2"},
              "vessel d(surge, sway, heave speed)/dt (optional: second-order extrapolation)");
  real_vector({"shipMotionRollAcceleration", "shipMotionPitchAcceleration", "shipMotionYawAcceleration"},
              ship_.angular_acceleration_body_rad_per_s2.data(), Causality::input, {"rad/s2"},
              "vessel dp/dt, dq/dt, dr/dt (optional: second-order extrapolation)");
  real_vector({"input_x_rel_ap", "input_y_rel_cl", "input_z_rel_bl"}, mount_ship_m_.data(), Causality::input, {"m"},
              "crane mount rel AP/BL (x forward, y starboard, z up)");
  real_vector(cg_input_names(), cg_ship_m_.data(), Causality::input, {"m"}, cg_input_description);
  real("input_theta1_init", &theta1_init_rad_, Causality::input, "rad", "initial slew angle (read at initialize)");
  real("input_cl1_init", &cl1_init_m_, Causality::input, "m", "initial main-boom cylinder length");
  real("input_cl2_init", &cl2_init_m_, Causality::input, "m", "initial outer-boom cylinder length");
  real("input_cl3_init", &cl3_init_m_, Causality::input, "m", "initial telescope length");

  // Outputs (all from state: no direct feedthrough).
  real_array("craneForce", crane_force_ned_n_.data(), 3, Causality::output, "N",
             "NED force of the crane structure on the ship (its weight)");
  real_array("cranePosition", crane_position_ship_m_.data(), 3, Causality::output, "m",
             "structure CG rel AP/BL: x forward, y starboard, z up");
  real_array("loadForce", load_force_ned_n_.data(), 3, Causality::output, "N", "NED force of the wire on the tip");
  real_array("tipPosition", tip_position_ned_m_.data(), 3, Causality::output, "m", "tip NED position");
  real_array("tipPositionShipFrame", tip_position_ship_m_.data(), 3, Causality::output, "m",
             "tip rel AP/BL: x forward, y starboard, z up");
  real_array("loadPosition", load_position_ned_m_.data(), 3, Causality::output, "m", "payload NED position");
  real_array("tipVelocity", tip_velocity_ned_m_per_s_.data(), 3, Causality::output, "m/s", "tip NED velocity");
  real_array("loadVelocity", load_velocity_ned_m_per_s_.data(), 3, Causality::output, "m/s", "payload NED velocity");
  real_array("state", state_out_.data(), 4, Causality::output, "", "theta1 (rad), cl1, cl2, cl3 (m)");
  real_array("actuatorSpeed", actuator_speed_out_.data(), 4, Causality::output, "",
             "slew (rad/s) and cylinder (m/s) speeds");
  real("slewAngle", &slew_angle_rad_, Causality::output, "rad", "slew angle theta1 (not wrapped)");
  real("mainBoomAngle", &main_boom_angle_rad_, Causality::output, "rad", "theta2");
  real("outerBoomAngle", &outer_boom_angle_rad_, Causality::output, "rad", "theta3 (relative to the main boom)");
  real("telescopeExtension", &telescope_m_, Causality::output, "m", "d4 = cl3");
  real("outreach", &outreach_m_, Causality::output, "m", "horizontal tip distance from the slew axis");
  real("wireLength", &wire_length_out_m_, Causality::output, "m", "wire length tip to payload");
  real("winchSpeed", &winch_speed_out_m_per_s_, Causality::output, "m/s", "payout speed");
  real("wireTension", &wire_tension_n_, Causality::output, "N", "wire tension");
  real("loadMoment", &load_moment_nm_, Causality::output, "N.m", "wire tension times outreach");
  real("ratedLoadMoment", &rated_load_moment_nm_, Causality::output, "N.m", "allowed load moment at this outreach");
  real("ratedCapacity", &rated_capacity_kg_, Causality::output, "kg", "allowed payload at this outreach");
  real("loadMomentUtilisation", &utilisation_, Causality::output, "", "loadMoment / ratedLoadMoment");
  real("structureMass", &structure_mass_out_kg_, Causality::output, "kg", "mass of the four links");
  real("powerDemand", &power_demand_w_, Causality::output, "W", "electrical power of the hydraulic power pack");
  boolean("overload", &overload_, Causality::output, "load moment above the load chart");
  integer("rejectedSetPoints", &rejected_set_points_, Causality::output, "non-finite set-points replaced by 0");
  integer("clampedSetPoints", &clamped_set_points_, Causality::output, "set-points clamped to a speed limit");
  integer("lastProblem", &last_problem_, Causality::output,
          "0 none, 1 non-finite set-point -> 0, 2 set-point clamped to a limit, 3 non-finite ship input held");

  // Declared state: the actuators and winch at the end of the last macro step, the release latch, and the last finite
  // ship-motion inputs (held when an input turns non-finite). The payload is the continuous state.
  state("actuator_position", actuator_position_.data(), actuator_position_.size());
  state("actuator_speed", actuator_speed_.data(), actuator_speed_.size());
  state("wire_length", &wire_length_m_);
  state("winch_speed", &winch_speed_m_per_s_);
  state("released", &released_);
  state("ship_position_held", ship_p0_.data(), 3);
  state("ship_velocity_held", ship_v0_.data(), 3);
  state("ship_attitude_held", euler0_.data(), euler0_.size());
  state("ship_rate_held", last_rate_.data(), last_rate_.size());
  state("mount_held", last_mount_.data(), last_mount_.size());
  state("cg_held", last_cg_.data(), last_cg_.size());
  state("previous_acceleration", previous_acceleration_.data(), 3);
  state("previous_euler_acceleration", previous_euler_acceleration_.data(), 3);
  state("previous_snapshot_time", &previous_snapshot_s_);
  state("has_previous_snapshot", &has_previous_snapshot_);
}

double Crane::structure_mass_kg() const {
  return link_mass_kg_[0] + link_mass_kg_[1] + link_mass_kg_[2] + link_mass_kg_[3];
}

void Crane::initialize_model() {
  check_crane_geometry(geometry_, [this](const std::string& name, const std::string& what) { fail_parameter(name, what); });
  if (!(wire_length_min_m_ < wire_length_max_m_)) fail_parameter("wire_length_min", "must be < wire_length_max");
  if (wire_initial_length_m_ < wire_length_min_m_ || wire_initial_length_m_ > wire_length_max_m_) {
    fail_parameter("wire_initial_length", "must lie within [wire_length_min, wire_length_max]");
  }
  if (!(outreach_short_m_ < outreach_full_m_)) fail_parameter("outreach_short", "must be < outreach_full");
  const double init[4] = {theta1_init_rad_, cl1_init_m_, cl2_init_m_, cl3_init_m_};
  const char* init_names[4] = {"input_theta1_init", "input_cl1_init", "input_cl2_init", "input_cl3_init"};
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(init[i])) fail_parameter(init_names[i], "must be finite");
    if (i > 0 && (init[i] < geometry_.stroke_min_m[i - 1] - 1e-12 || init[i] > geometry_.stroke_max_m[i - 1] + 1e-12)) {
      fail_parameter(init_names[i], "must lie within the cylinder's stroke [cl" + std::to_string(i) + "_min, cl" +
                                        std::to_string(i) + "_max]");
    }
  }
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(mount_ship_m_[i])) fail_parameter("input_x_rel_ap/input_y_rel_cl/input_z_rel_bl", "must be finite");
    if (!std::isfinite(cg_ship_m_[i])) fail_parameter("input_cg_*", "must be finite");
  }
  for (int i = 0; i < 4; ++i) {
    actuator_position_[i] = init[i];
    actuator_speed_[i] = 0.0;
  }
  wire_length_m_ = wire_initial_length_m_;
  winch_speed_m_per_s_ = 0.0;
  released_ = false;
  rejected_set_points_ = 0;
  clamped_set_points_ = 0;
  last_problem_ = 0;
  structure_mass_out_kg_ = structure_mass_kg();

  step_start_s_ = to_seconds(context().start_time);
  step_length_s_ = 0.0;
  for (int i = 0; i < 4; ++i) {
    start_q_[i] = end_q_[i] = actuator_position_[i];
    start_qd_[i] = end_qd_[i] = 0.0;
  }
  start_q_[4] = end_q_[4] = wire_length_m_;
  start_qd_[4] = end_qd_[4] = 0.0;
  ship_p0_.setZero();
  ship_v0_.setZero();
  ship_a0_.setZero();
  euler0_ = {};
  last_rate_ = {};
  last_mount_ = mount_ship_m_;
  last_cg_ = cg_ship_m_;
  snapshot_ship();
  has_previous_snapshot_ = false;
  estimate_jerk(step_start_s_);
}

void Crane::initial_state(double* x) {
  // The payload hangs at rest under the tip.
  const TipKinematics tip = tip_kinematics(0.0);
  const Eigen::Vector3d p = tip.position + Eigen::Vector3d(0.0, 0.0, wire_length_m_);
  for (int i = 0; i < 3; ++i) {
    x[i] = p[i];
    x[3 + i] = tip.velocity[i];
  }
}

const char* Crane::problem_text(std::int64_t code) {
  switch (code) {
    case 0: return "none";
    case 1: return "non-finite crane or winch set-point replaced by 0";
    case 2: return "crane or winch set-point beyond its speed limit clamped";
    case 3: return "non-finite ship-motion input: last finite value held";
    default: return "unknown";
  }
}

void Crane::before_step(time_ns t, time_ns dt) {
  if (release_ && !released_) released_ = true;
  tip_fit_valid_ = false;
  snapshot_ship();
  estimate_jerk(to_seconds(t));
  for (int i = 0; i < 4; ++i) {
    start_q_[i] = actuator_position_[i];
    start_qd_[i] = actuator_speed_[i];
  }
  start_q_[4] = wire_length_m_;
  start_qd_[4] = winch_speed_m_per_s_;
  step_start_s_ = to_seconds(t);
  step_length_s_ = to_seconds(dt);
  advance_actuators(step_length_s_);
  for (int i = 0; i < 4; ++i) {
    end_q_[i] = actuator_position_[i];
    end_qd_[i] = actuator_speed_[i];
  }
  end_q_[4] = wire_length_m_;
  end_qd_[4] = winch_speed_m_per_s_;
  fit_tip_motion();

  // A wire stretched far beyond its length means the ship jumped (first connected values, a reset): re-hang the load.
  if (!released_) {
    const double* x = state();
    const TipKinematics tip = tip_kinematics(0.0);
    const Eigen::Vector3d r = Eigen::Vector3d(x[0], x[1], x[2]) - tip.position;
    if (!std::isfinite(r.squaredNorm()) || r.norm() > start_q_[4] + rehang_threshold_m) {
      double y[6];
      const Eigen::Vector3d p = tip.position + Eigen::Vector3d(0.0, 0.0, start_q_[4]);
      for (int i = 0; i < 3; ++i) {
        y[i] = p[i];
        y[3 + i] = tip.velocity[i];
      }
      set_state(y);
    }
  }
}

}  // namespace marops::models::crane
