#include "marops/models/crane/compensation.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Dense>

namespace marops::models::crane {

namespace {
// Replaces a non-finite value by 0, counting it.
double checked(double value, std::int64_t& rejected) {
  if (std::isfinite(value)) return value;
  ++rejected;
  return 0.0;
}
}  // namespace

// ---------------------------------------------------------------- TipCompensator

TipCompensator::TipCompensator(std::string type_name, std::string description)
    : NativeComponent(std::move(type_name), std::move(description)) {
  parameter("gain", &gain_, 1.0, "", "compensation gain (1: full)").range(0.0, 2.0).variability(Variability::tunable);
}

void TipCompensator::declare_tip_position() {
  real_array("tipPositionShipFrame", tip_ship_m_.data(), 3, Causality::input, "m", "tip rel AP/BL (x fwd, y stbd, z up)");
}

void TipCompensator::declare_cg() {
  real_vector(cg_input_names(), cg_ship_m_.data(), Causality::input, {"m"}, cg_input_description);
}

void TipCompensator::declare_cmd(const std::string& description) {
  boolean("cmd", &cmd_, Causality::input, description);
}

void TipCompensator::declare_rejected() {
  integer("rejectedInputs", &rejected_, Causality::output, "non-finite inputs treated as 0");
}

double TipCompensator::tip_from_cg(std::size_t i) {
  const double tip = checked(tip_ship_m_[i], rejected_);
  const double cg = checked(cg_ship_m_[i], rejected_);
  return tip - cg;
}

// ---------------------------------------------------------------- TipSetPoint

TipSetPoint::TipSetPoint() : TipCompensator("TipSetPoint", "tip velocity that cancels the vessel-induced tip motion") {
  parameter("washout_time_constant", &washout_time_constant_s_, 0.0, "s",
            "high-pass of the induced velocity so slow vessel drift is not followed (0: off)")
      .min(0.0);
  declare_tip_position();
  real_vector({"shipMotionSurgeSpeed", "shipMotionSwaySpeed", "shipMotionHeaveSpeed"}, ship_speed_body_.data(),
              Causality::input, {"m/s"}, "vessel speeds in surge, sway, heave (down)");
  real_vector({"shipMotionRollSpeed", "shipMotionPitchSpeed", "shipMotionYawSpeed"}, ship_rate_body_.data(),
              Causality::input, {"rad/s"}, "vessel body rates p, q, r");
  declare_cg();
  declare_cmd("enable tip compensation");
  for (int i = 0; i < 3; ++i) {
    real("tipSetPoint[" + std::to_string(i + 1) + "]", &tip_set_point_[i], Causality::output, "m/s",
         "desired tip velocity rel ship (x fwd, y stbd, z up)")
        .depends_on({"tipPositionShipFrame[1]", "tipPositionShipFrame[2]", "tipPositionShipFrame[3]",
                     "shipMotionSurgeSpeed", "shipMotionSwaySpeed", "shipMotionHeaveSpeed", "shipMotionRollSpeed",
                     "shipMotionPitchSpeed", "shipMotionYawSpeed", "input_cg_x_rel_ap", "input_cg_y_rel_cl",
                     "input_cg_z_rel_bl", "cmd"});
  }
  declare_rejected();
  state("washout", low_pass_.data(), low_pass_.size());
}

void TipSetPoint::on_initialize() {
  low_pass_ = {};
  on_step(0, 0);
}

void TipSetPoint::on_step(time_ns, time_ns dt) {
  Eigen::Vector3d r, v, w;
  for (int i = 0; i < 3; ++i) {
    r[i] = tip_from_cg(static_cast<std::size_t>(i));
    v[i] = checked(ship_speed_body_[i], rejected_);
    w[i] = checked(ship_rate_body_[i], rejected_);
  }
  r.z() = -r.z();  // ship axes (z up) -> body axes (z down)
  Eigen::Vector3d induced = v + w.cross(r);
  if (washout_time_constant_s_ > 0.0) {
    // First-order high-pass: subtract the low-passed induced velocity (exact discretization of the lag).
    const double a = 1.0 - std::exp(-to_seconds(dt) / washout_time_constant_s_);
    for (int i = 0; i < 3; ++i) {
      low_pass_[i] += a * (induced[i] - low_pass_[i]);
      induced[i] -= low_pass_[i];
    }
  }
  const double k = active_gain();
  tip_set_point_[0] = -k * induced.x();
  tip_set_point_[1] = -k * induced.y();
  tip_set_point_[2] = k * induced.z();  // body z down -> ship z up, negated
}

// ---------------------------------------------------------------- TipController

TipController::TipController() : NativeComponent("TipController", "actuator speeds for a desired tip velocity") {
  declare_crane_geometry(geometry_, [this](const std::string& name, double* member, const char* unit,
                                           const char* description) {
    return real(name, member, Causality::parameter, unit, description);
  });
  parameter("damping", &damping_, 0.05, "", "damped least squares mu (weighted units)").range(0.0, 10.0);
  parameter("stroke_margin", &stroke_margin_m_, 0.002, "m", "distance from a stop treated as at the stop").min(0.0);
  real_array("tipSetPoint", tip_set_point_.data(), 3, Causality::input, "m/s", "desired tip velocity rel ship");
  real_array("state", state_.data(), 4, Causality::input, "", "crane state theta1 (rad), cl1, cl2, cl3 (m)");
  for (int i = 0; i < 4; ++i) {
    real("craneSetPoint[" + std::to_string(i + 1) + "]", &crane_set_point_[i], Causality::output, "",
         "slew (rad/s) and cylinder (m/s) speeds")
        .depends_on({"tipSetPoint[1]", "tipSetPoint[2]", "tipSetPoint[3]", "state[1]", "state[2]", "state[3]", "state[4]"});
  }
  integer("rejectedInputs", &rejected_, Causality::output, "non-finite inputs treated as 0");
}

void TipController::on_initialize() {
  check_crane_geometry(geometry_, [this](const std::string& name, const std::string& what) { fail_parameter(name, what); });
  on_step(0, 0);
}

std::array<double, 4> TipController::solve(const std::array<double, 3>& tip_velocity,
                                           const std::array<double, 4>& state) const {
  const JointPosition q = joints_from_actuators(state[0], state[1], state[2], state[3]);
  Eigen::Matrix<double, 3, 4> j = tip_jacobian(geometry_.links, q);
  j.row(1) *= -1.0;  // crane y (port) -> ship y (starboard)
  // Joint angles -> actuator coordinates, then weighted by the speed limits.
  const double limit[4] = {geometry_.slew_speed_max, geometry_.cylinder_speed_max[0], geometry_.cylinder_speed_max[1],
                           geometry_.cylinder_speed_max[2]};
  j.col(1) *= main_boom_angle_rate_per_length(state[1]);
  j.col(2) *= outer_boom_angle_rate_per_length(state[2]);
  for (int k = 0; k < 4; ++k) j.col(k) *= limit[k];
  const Eigen::Vector3d v(tip_velocity[0], tip_velocity[1], tip_velocity[2]);
  bool locked[4] = {false, false, false, false};
  Eigen::Vector4d rate = Eigen::Vector4d::Zero();
  for (int pass = 0; pass < 4; ++pass) {
    Eigen::Matrix<double, 3, 4> jw = j;
    for (int k = 0; k < 4; ++k) {
      if (locked[k]) jw.col(k).setZero();
    }
    const Eigen::Matrix3d a = jw * jw.transpose() + damping_ * damping_ * Eigen::Matrix3d::Identity();
    const Eigen::Vector4d u = jw.transpose() * a.ldlt().solve(v);
    for (int k = 0; k < 4; ++k) rate[k] = u[k] * limit[k];
    bool changed = false;
    for (int k = 1; k < 4; ++k) {
      const bool at_max = state[k] >= geometry_.stroke_max_m[k - 1] - stroke_margin_m_;
      const bool at_min = state[k] <= geometry_.stroke_min_m[k - 1] + stroke_margin_m_;
      if (!locked[k] && ((at_max && rate[k] > 0.0) || (at_min && rate[k] < 0.0))) {
        locked[k] = true;
        changed = true;
      }
    }
    if (!changed) break;
  }
  for (int k = 0; k < 4; ++k) {
    if (locked[k]) rate[k] = 0.0;
  }
  double scale = 1.0;
  for (int k = 0; k < 4; ++k) scale = std::max(scale, std::fabs(rate[k]) / limit[k]);
  std::array<double, 4> out{};
  for (int k = 0; k < 4; ++k) out[k] = std::isfinite(rate[k]) ? rate[k] / scale : 0.0;
  return out;
}

void TipController::on_step(time_ns, time_ns) {
  std::array<double, 3> v{};
  std::array<double, 4> s{};
  for (int i = 0; i < 3; ++i) v[i] = checked(tip_set_point_[i], rejected_);
  for (int i = 0; i < 4; ++i) s[i] = checked(state_[i], rejected_);
  for (int i = 1; i < 4; ++i) s[i] = std::clamp(s[i], geometry_.stroke_min_m[i - 1], geometry_.stroke_max_m[i - 1]);
  crane_set_point_ = solve(v, s);
}

// ---------------------------------------------------------------- AHCController

AHCController::AHCController() : TipCompensator("AHCController", "winch speed cancelling the tip's heave") {
  parameter("winch_speed_max", &winch_speed_max_, 1.0, "m/s", "output limit").min(1e-6);
  parameter("use_tip_velocity", &use_tip_velocity_, false,
            "true: tip heave from the tipVelocity input; false: from the ship speeds");
  declare_tip_position();
  real("shipMotionRollSpeed", &roll_rate_, Causality::input, "rad/s", "vessel roll rate p");
  real("shipMotionPitchSpeed", &pitch_rate_, Causality::input, "rad/s", "vessel pitch rate q");
  real("shipMotionHeaveSpeed", &heave_speed_, Causality::input, "m/s", "vessel heave speed (down)");
  declare_cg();
  real_array("tipVelocity", tip_velocity_ned_.data(), 3, Causality::input, "m/s", "tip NED velocity (from the crane)");
  declare_cmd("enable heave compensation");
  real("loadSetPoint", &load_set_point_, Causality::output, "m/s", "winch payout speed")
      .depends_on({"tipPositionShipFrame[1]", "tipPositionShipFrame[2]", "tipPositionShipFrame[3]", "shipMotionRollSpeed",
                   "shipMotionPitchSpeed", "shipMotionHeaveSpeed", "input_cg_x_rel_ap", "input_cg_y_rel_cl",
                   "input_cg_z_rel_bl", "tipVelocity[1]", "tipVelocity[2]", "tipVelocity[3]", "cmd"});
  declare_rejected();
}

void AHCController::on_initialize() {
  on_step(0, 0);
}

void AHCController::on_step(time_ns, time_ns) {
  double tip_down_velocity = 0.0;
  if (use_tip_velocity_) {
    tip_down_velocity = checked(tip_velocity_ned_[2], rejected_);
  } else {
    // Body vector CG -> tip (x forward, y starboard, z down); down velocity w + (omega x r)_z for small angles.
    const double rx = tip_from_cg(0);
    const double ry = tip_from_cg(1);
    const double p = checked(roll_rate_, rejected_);
    const double q = checked(pitch_rate_, rejected_);
    tip_down_velocity = checked(heave_speed_, rejected_) + p * ry - q * rx;
  }
  const double k = active_gain();
  load_set_point_ = std::clamp(-k * tip_down_velocity, -winch_speed_max_, winch_speed_max_);
}

}  // namespace marops::models::crane
