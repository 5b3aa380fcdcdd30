#include "marops/models/crane/crane.hpp"

#include <algorithm>
#include <cmath>

namespace marops::models::crane {

namespace {

constexpr double finite_difference_s = 1e-3;  // central differences of the tip's motion relative to the CG
constexpr double rehang_threshold_m = 0.5;    // wire stretched further than this: the payload is re-hung under the tip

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

Crane::Crane()
    : ContinuousComponent("Crane", "Palfinger PK 65002 M knuckle-boom crane with winch, wire and payload",
                          IntegratorOptions::Method::adams) {
  // Parameters: geometry (public Gunnerus crane model), strokes, masses, actuators, winch, payload, load chart.
  real("a", &geometry_.a_m, Causality::parameter, "m", "main-boom pivot behind the slew axis");
  real("b", &geometry_.b_m, Causality::parameter, "m", "lateral offset of the boom plane");
  real("c", &geometry_.c_m, Causality::parameter, "m", "outer-boom axis offset from the knuckle");
  real("l0", &geometry_.l0_m, Causality::parameter, "m", "pedestal height").min(0.0);
  real("l1", &geometry_.l1_m, Causality::parameter, "m", "column height to the main-boom pivot").min(0.0);
  real("l2", &geometry_.l2_m, Causality::parameter, "m", "main boom length").min(0.1);
  real("l3", &geometry_.l3_m, Causality::parameter, "m", "outer boom length to the telescope root").min(0.1);
  real("cl1_min", &stroke_min_m_[0], Causality::parameter, "m", "main-boom cylinder, shortest").range(1.0, 1.95);
  real("cl1_max", &stroke_max_m_[0], Causality::parameter, "m", "main-boom cylinder, longest").range(1.0, 1.95);
  real("cl2_min", &stroke_min_m_[1], Causality::parameter, "m", "outer-boom cylinder, shortest").range(1.1, 2.0);
  real("cl2_max", &stroke_max_m_[1], Causality::parameter, "m", "outer-boom cylinder, longest").range(1.1, 2.0);
  real("cl3_min", &stroke_min_m_[2], Causality::parameter, "m", "telescope, shortest").min(0.0);
  real("cl3_max", &stroke_max_m_[2], Causality::parameter, "m", "telescope, longest").min(0.0);
  real_array("link_mass", link_mass_kg_.data(), 4, Causality::parameter, "kg",
             "masses of column, main boom, outer boom, telescope", 0.0);
  real("payload_mass", &payload_mass_kg_, Causality::parameter, "kg", "payload mass").range(1.0, 1.0e5);
  real("payload_damping", &payload_damping_ns_per_m_, Causality::parameter, "N.s/m",
       "linear drag of the payload against still air").min(0.0);
  real("slew_time_constant", &slew_time_constant_s_, Causality::parameter, "s", "slew drive lag").min(1e-3);
  real("slew_speed_max", &slew_speed_max_rad_per_s_, Causality::parameter, "rad/s", "slew speed limit").min(1e-6);
  real("slew_acceleration_max", &slew_acceleration_max_rad_per_s2_, Causality::parameter, "rad/s2",
       "slew acceleration limit").min(1e-6);
  real_array("cylinder_time_constant", cylinder_time_constant_s_.data(), 3, Causality::parameter, "s",
             "lag of cylinders 1..3 (main, outer, telescope)", 1e-3);
  real_array("cylinder_speed_max", cylinder_speed_max_m_per_s_.data(), 3, Causality::parameter, "m/s",
             "speed limits of cylinders 1..3", 1e-6);
  real_array("cylinder_acceleration_max", cylinder_acceleration_max_m_per_s2_.data(), 3, Causality::parameter,
             "m/s2", "acceleration limits of cylinders 1..3", 1e-6);
  real("wire_initial_length", &wire_initial_length_m_, Causality::parameter, "m", "wire length tip to payload at start")
      .min(0.1);
  real("wire_length_min", &wire_length_min_m_, Causality::parameter, "m", "winch: shortest wire").min(0.1);
  real("wire_length_max", &wire_length_max_m_, Causality::parameter, "m", "winch: longest wire").min(0.1);
  real("winch_speed_max", &winch_speed_max_m_per_s_, Causality::parameter, "m/s", "winch speed limit").min(1e-6);
  real("winch_time_constant", &winch_time_constant_s_, Causality::parameter, "s", "winch drive lag").min(1e-3);
  real("winch_acceleration_max", &winch_acceleration_max_m_per_s2_, Causality::parameter, "m/s2",
       "winch acceleration limit").min(1e-6);
  real("constraint_frequency", &constraint_frequency_rad_per_s_, Causality::parameter, "rad/s",
       "Baumgarte stabilization of the wire constraint (critically damped)").range(0.0, 1000.0);
  real("g", &gravity_m_per_s2_, Causality::parameter, "m/s2", "acceleration of gravity").range(0.0, 20.0);
  real("rated_moment_short_reach", &rated_moment_short_reach_nm_, Causality::parameter, "N.m",
       "load chart: allowed load moment at the short reach").min(1.0);
  real("rated_moment_full_reach", &rated_moment_full_reach_nm_, Causality::parameter, "N.m",
       "load chart: allowed load moment at full reach").min(1.0);
  real("outreach_short", &outreach_short_m_, Causality::parameter, "m", "load chart: short reach").min(0.1);
  real("outreach_full", &outreach_full_m_, Causality::parameter, "m", "load chart: full reach").min(0.1);
  integer("actuator_substeps", &actuator_substeps_, Causality::parameter, "actuator sub-steps per macro step")
      .range(1, 1000);
  real("idle_power", &idle_power_w_, Causality::parameter, "W", "hydraulic power pack at standby").min(0.0);
  real("hydraulic_efficiency", &hydraulic_efficiency_, Causality::parameter, "", "mechanical / electrical power")
      .range(0.05, 1.0);
  real("slew_friction_torque", &slew_friction_torque_nm_, Causality::parameter, "N.m", "slew bearing friction")
      .min(0.0);

  // Inputs.
  real_array("craneSetPoint1", set_point1_.data(), 4, Causality::input, "",
             "operator: slew speed (rad/s), cylinder speeds 1..3 (m/s)");
  real_array("craneSetPoint2", set_point2_.data(), 4, Causality::input, "",
             "tip controller: slew speed (rad/s), cylinder speeds 1..3 (m/s)");
  real("winchSetPoint", &winch_set_point_m_per_s_, Causality::input, "m/s", "winch payout speed (operator)");
  real("loadSetPoint", &load_set_point_m_per_s_, Causality::input, "m/s", "winch payout speed (AHC), added");
  boolean("release", &release_, Causality::input, "drop the load (latched)");
  real("shipMotionNorth", &ship_position_ned_m_[0], Causality::input, "m", "vessel CG north");
  real("shipMotionEast", &ship_position_ned_m_[1], Causality::input, "m", "vessel CG east");
  real("shipMotionDown", &ship_position_ned_m_[2], Causality::input, "m", "vessel CG down");
  real("shipMotionRoll", &ship_euler_rad_[0], Causality::input, "rad", "vessel roll");
  real("shipMotionPitch", &ship_euler_rad_[1], Causality::input, "rad", "vessel pitch");
  real("shipMotionYaw", &ship_euler_rad_[2], Causality::input, "rad", "vessel yaw");
  real("shipMotionNorthSpeed", &ship_velocity_ned_m_per_s_[0], Causality::input, "m/s", "vessel CG NED velocity north");
  real("shipMotionEastSpeed", &ship_velocity_ned_m_per_s_[1], Causality::input, "m/s", "vessel CG NED velocity east");
  real("shipMotionDownSpeed", &ship_velocity_ned_m_per_s_[2], Causality::input, "m/s", "vessel CG NED velocity down");
  real("shipMotionRollSpeed", &ship_rate_body_rad_per_s_[0], Causality::input, "rad/s", "vessel body roll rate p");
  real("shipMotionPitchSpeed", &ship_rate_body_rad_per_s_[1], Causality::input, "rad/s", "vessel body pitch rate q");
  real("shipMotionYawSpeed", &ship_rate_body_rad_per_s_[2], Causality::input, "rad/s", "vessel body yaw rate r");
  real("shipMotionSurgeAcceleration", &ship_acceleration_body_m_per_s2_[0], Causality::input, "m/s2",
       "vessel d(surge speed)/dt (optional: second-order extrapolation)");
  real("shipMotionSwayAcceleration", &ship_acceleration_body_m_per_s2_[1], Causality::input, "m/s2",
       "vessel d(sway speed)/dt");
  real("shipMotionHeaveAcceleration", &ship_acceleration_body_m_per_s2_[2], Causality::input, "m/s2",
       "vessel d(heave speed)/dt");
  real("shipMotionRollAcceleration", &ship_angular_acceleration_body_rad_per_s2_[0], Causality::input, "rad/s2",
       "vessel dp/dt");
  real("shipMotionPitchAcceleration", &ship_angular_acceleration_body_rad_per_s2_[1], Causality::input, "rad/s2",
       "vessel dq/dt");
  real("shipMotionYawAcceleration", &ship_angular_acceleration_body_rad_per_s2_[2], Causality::input, "rad/s2",
       "vessel dr/dt");
  real("input_x_rel_ap", &mount_ship_m_[0], Causality::input, "m", "crane mount forward of AP");
  real("input_y_rel_cl", &mount_ship_m_[1], Causality::input, "m", "crane mount to starboard of the centreline");
  real("input_z_rel_bl", &mount_ship_m_[2], Causality::input, "m", "crane mount above the baseline");
  real("input_cg_x_rel_ap", &cg_ship_m_[0], Causality::input, "m", "vessel CG forward of AP");
  real("input_cg_y_rel_cl", &cg_ship_m_[1], Causality::input, "m", "vessel CG to starboard of the centreline");
  real("input_cg_z_rel_bl", &cg_ship_m_[2], Causality::input, "m", "vessel CG above the baseline");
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

  // Locals: the actuator states (saved and restored with the component).
  real_array("actuatorPositionState", actuator_position_.data(), 4, Causality::local, "", "theta1, cl1, cl2, cl3");
  real_array("actuatorSpeedState", actuator_speed_.data(), 4, Causality::local, "", "actuator speeds");
  real("wireLengthState", &wire_length_m_, Causality::local, "m", "wire length");
  real("winchSpeedState", &winch_speed_m_per_s_, Causality::local, "m/s", "payout speed");
  boolean("releasedState", &released_, Causality::local, "load released");
}

double Crane::structure_mass_kg() const {
  return link_mass_kg_[0] + link_mass_kg_[1] + link_mass_kg_[2] + link_mass_kg_[3];
}

void Crane::initialize_model() {
  for (int i = 0; i < 3; ++i) {
    const std::string n = "cl" + std::to_string(i + 1);
    if (!(stroke_min_m_[i] < stroke_max_m_[i])) fail_parameter(n + "_min", "must be < " + n + "_max");
  }
  if (!(wire_length_min_m_ < wire_length_max_m_)) fail_parameter("wire_length_min", "must be < wire_length_max");
  if (wire_initial_length_m_ < wire_length_min_m_ || wire_initial_length_m_ > wire_length_max_m_) {
    fail_parameter("wire_initial_length", "must lie within [wire_length_min, wire_length_max]");
  }
  if (!(outreach_short_m_ < outreach_full_m_)) fail_parameter("outreach_short", "must be < outreach_full");
  const double init[4] = {theta1_init_rad_, cl1_init_m_, cl2_init_m_, cl3_init_m_};
  const char* init_names[4] = {"input_theta1_init", "input_cl1_init", "input_cl2_init", "input_cl3_init"};
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(init[i])) fail_parameter(init_names[i], "must be finite");
    if (i > 0 && (init[i] < stroke_min_m_[i - 1] - 1e-12 || init[i] > stroke_max_m_[i - 1] + 1e-12)) {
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

void Crane::report(std::int64_t problem) {
  if (problem == 1) ++rejected_set_points_;
  last_problem_ = problem;
}

double Crane::sanitize_set_point(double value) {
  if (!std::isfinite(value)) {
    report(1);
    return 0.0;
  }
  return value;
}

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

void Crane::advance_actuators(double dt_s) {
  // References: operator + tip controller, sanitized and clamped to the speed limits.
  double reference[5];
  const double limit[5] = {slew_speed_max_rad_per_s_, cylinder_speed_max_m_per_s_[0], cylinder_speed_max_m_per_s_[1],
                           cylinder_speed_max_m_per_s_[2], winch_speed_max_m_per_s_};
  const double tau[5] = {slew_time_constant_s_, cylinder_time_constant_s_[0], cylinder_time_constant_s_[1],
                         cylinder_time_constant_s_[2], winch_time_constant_s_};
  const double acc_max[5] = {slew_acceleration_max_rad_per_s2_, cylinder_acceleration_max_m_per_s2_[0],
                             cylinder_acceleration_max_m_per_s2_[1], cylinder_acceleration_max_m_per_s2_[2],
                             winch_acceleration_max_m_per_s2_};
  const double lo[5] = {-1e300, stroke_min_m_[0], stroke_min_m_[1], stroke_min_m_[2], wire_length_min_m_};
  const double hi[5] = {1e300, stroke_max_m_[0], stroke_max_m_[1], stroke_max_m_[2], wire_length_max_m_};
  for (int i = 0; i < 4; ++i) reference[i] = sanitize_set_point(set_point1_[i]) + sanitize_set_point(set_point2_[i]);
  reference[4] = sanitize_set_point(winch_set_point_m_per_s_) + sanitize_set_point(load_set_point_m_per_s_);
  bool clamped = false;
  for (int i = 0; i < 5; ++i) {
    if (std::fabs(reference[i]) > limit[i]) {
      reference[i] = std::clamp(reference[i], -limit[i], limit[i]);
      clamped = true;
    }
  }
  if (clamped) {
    ++clamped_set_points_;
    report(2);
  }

  double pos[5] = {actuator_position_[0], actuator_position_[1], actuator_position_[2], actuator_position_[3],
                   wire_length_m_};
  double vel[5] = {actuator_speed_[0], actuator_speed_[1], actuator_speed_[2], actuator_speed_[3],
                   winch_speed_m_per_s_};
  const int n = static_cast<int>(actuator_substeps_);
  const double h = dt_s / n;
  for (int i = 0; i < 5; ++i) {
    const double decay = std::exp(-h / tau[i]);
    for (int k = 0; k < n; ++k) {
      // At a stop, a reference pushing into it becomes 0.
      double target = reference[i];
      if ((pos[i] >= hi[i] && target > 0.0) || (pos[i] <= lo[i] && target < 0.0)) target = 0.0;
      double v_new = target + (vel[i] - target) * decay;  // exact first-order lag over h
      v_new = std::clamp(v_new, vel[i] - acc_max[i] * h, vel[i] + acc_max[i] * h);
      double p_new = pos[i] + 0.5 * (vel[i] + v_new) * h;
      if (p_new >= hi[i]) {
        p_new = hi[i];
        v_new = std::min(v_new, 0.0);
      } else if (p_new <= lo[i]) {
        p_new = lo[i];
        v_new = std::max(v_new, 0.0);
      }
      pos[i] = p_new;
      vel[i] = v_new;
    }
  }
  for (int i = 0; i < 4; ++i) {
    actuator_position_[i] = pos[i];
    actuator_speed_[i] = vel[i];
  }
  wire_length_m_ = pos[4];
  winch_speed_m_per_s_ = vel[4];
}

void Crane::before_step(time_ns t, time_ns dt) {
  if (release_ && !released_) released_ = true;
  snapshot_ship();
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

void Crane::interpolate(double tau, double* q, double* qd, double* qdd) const {
  const double h = step_length_s_;
  if (h <= 0.0) {
    for (int i = 0; i < 5; ++i) {
      q[i] = start_q_[i];
      qd[i] = start_qd_[i];
      qdd[i] = 0.0;
    }
    return;
  }
  // Cubic Hermite between (q0, qd0) at tau = 0 and (q1, qd1) at tau = h.
  const double s = tau / h;
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  const double d00 = (6 * s2 - 6 * s) / h, d10 = 3 * s2 - 4 * s + 1, d01 = (-6 * s2 + 6 * s) / h, d11 = 3 * s2 - 2 * s;
  const double e00 = (12 * s - 6) / (h * h), e10 = (6 * s - 4) / h, e01 = (-12 * s + 6) / (h * h), e11 = (6 * s - 2) / h;
  for (int i = 0; i < 5; ++i) {
    q[i] = h00 * start_q_[i] + h10 * h * start_qd_[i] + h01 * end_q_[i] + h11 * h * end_qd_[i];
    qd[i] = d00 * start_q_[i] + d10 * start_qd_[i] + d01 * end_q_[i] + d11 * end_qd_[i];
    qdd[i] = e00 * start_q_[i] + e10 * start_qd_[i] + e01 * end_q_[i] + e11 * end_qd_[i];
  }
  // Keep the curve inside the strokes (the Hermite cubic may bulge past a stop reached inside the step).
  for (int i = 1; i < 4; ++i) q[i] = std::clamp(q[i], stroke_min_m_[i - 1], stroke_max_m_[i - 1]);
  q[4] = std::clamp(q[4], wire_length_min_m_, wire_length_max_m_);
}

void Crane::ship_attitude(double tau, double* euler) const {
  for (int i = 0; i < 3; ++i) euler[i] = euler0_[i] + euler_rate0_[i] * tau + 0.5 * euler_acc0_[i] * tau * tau;
}

Eigen::Vector3d Crane::tip_relative_ned(double tau) const {
  double q[5], qd[5], qdd[5];
  interpolate(tau, q, qd, qdd);
  const JointPosition joints = joints_from_actuators(q[0], q[1], q[2], q[3]);
  const Eigen::Vector3d tip_ship = crane_to_ship(tip_in_crane_frame(geometry_, joints), Eigen::Vector3d(mount_ship_m_.data()));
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
  const LinkCentres c = link_centres(geometry_, joints);
  const double m = structure_mass_kg();
  cg_z = m > 0.0 ? (link_mass_kg_[0] * c.column.z() + link_mass_kg_[1] * c.main_boom.z() +
                    link_mass_kg_[2] * c.outer_boom.z() + link_mass_kg_[3] * c.telescope.z()) / m
                 : 0.0;
  tip_z = tip_in_crane_frame(geometry_, joints).z();
}

void Crane::derivatives(double t, const double* x, double* xdot) {
  if (released_) {
    for (int i = 0; i < 6; ++i) xdot[i] = 0.0;
    return;
  }
  const double tau = t - step_start_s_;
  const TipKinematics tip = tip_kinematics(tau);
  double q[5], qd[5], qdd[5];
  interpolate(tau, q, qd, qdd);
  const double length = q[4], length_rate = qd[4], length_acc = qdd[4];

  const Eigen::Vector3d p(x[0], x[1], x[2]), v(x[3], x[4], x[5]);
  const Eigen::Vector3d r = p - tip.position, r_dot = v - tip.velocity;
  const Eigen::Vector3d free_acc =
      Eigen::Vector3d(0.0, 0.0, gravity_m_per_s2_) - (payload_damping_ns_per_m_ / payload_mass_kg_) * v;
  // Constraint C = (r.r - L^2)/2 with C'' = -2 w C' - w^2 C (Baumgarte, critically damped); the tension per unit mass
  // and length lambda follows from r.r'' with r'' = free_acc - a_tip - lambda r.
  const double w = constraint_frequency_rad_per_s_;
  const double c = 0.5 * (r.squaredNorm() - length * length);
  const double c_dot = r.dot(r_dot) - length * length_rate;
  const double rr = std::max(r.squaredNorm(), 1e-12);
  const double numerator = r.dot(free_acc - tip.acceleration) + r_dot.squaredNorm() - length * length_acc -
                           length_rate * length_rate + 2.0 * w * c_dot + w * w * c;
  const double lambda = std::max(0.0, numerator / rr);
  const Eigen::Vector3d a = free_acc - lambda * r;
  for (int i = 0; i < 3; ++i) {
    xdot[i] = v[i];
    xdot[3 + i] = a[i];
  }
}

void Crane::update_outputs(double t, const double* x) {
  const double tau = t - step_start_s_;
  const TipKinematics tip = tip_kinematics(tau);
  double q[5], qd[5], qdd[5];
  interpolate(tau, q, qd, qdd);
  const JointPosition joints = joints_from_actuators(q[0], q[1], q[2], q[3]);
  const Eigen::Vector3d mount(mount_ship_m_.data());
  const Eigen::Vector3d tip_ship = crane_to_ship(tip_in_crane_frame(geometry_, joints), mount);

  // Structure: weight at the CG of the posture.
  const LinkCentres centres = link_centres(geometry_, joints);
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
  outreach_m_ = outreach(geometry_, joints);
  wire_length_out_m_ = q[4];
  winch_speed_out_m_per_s_ = qd[4];
  wire_tension_n_ = tension;

  // Load chart: allowed moment linear in outreach between the short and the full reach, constant outside.
  const double s = std::clamp((outreach_m_ - outreach_short_m_) / (outreach_full_m_ - outreach_short_m_), 0.0, 1.0);
  rated_load_moment_nm_ = rated_moment_short_reach_nm_ + s * (rated_moment_full_reach_nm_ - rated_moment_short_reach_nm_);
  const double reach_for_capacity = std::max(outreach_m_, outreach_short_m_);
  rated_capacity_kg_ = gravity_m_per_s2_ > 0.0 ? rated_load_moment_nm_ / (gravity_m_per_s2_ * reach_for_capacity) : 0.0;
  load_moment_nm_ = tension * outreach_m_;
  utilisation_ = load_moment_nm_ / rated_load_moment_nm_;
  overload_ = utilisation_ > 1.0;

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
