#pragma once
// Motion compensation for the crane (names after the public Gunnerus FMUs; docs/models/crane.md):
//
// TipSetPoint   desired tip velocity relative to the ship that cancels the vessel-induced tip velocity:
//                 v_induced (body) = v_cg + omega x r_tip,  tipSetPoint = -gain * v_induced in ship axes (x forward,
//                 y starboard, z up), so the tip's NED velocity R (v_induced + v_rel) is zero when tracked. cmd = false
//                 outputs zero. Added inputs: the vessel CG (input_cg_*) to place r_tip. With washout_time_constant T > 0
//                 the induced velocity is high-passed (s T / (1 + s T)) so slow drift (DP) is not followed.
// TipController actuator speeds from a desired tip velocity (ship axes): weighted damped pseudo-inverse
//                 u = J_w^T (J_w J_w^T + mu^2 I)^-1 v, J_w = J W, W = diag(speed limits), qdot = W u, over the actuators
//                 (slew, three cylinders) with J the tip Jacobian in cylinder coordinates; an actuator at its stroke that
//                 would be driven into it is locked and the rest re-solved; the result is scaled down uniformly to the
//                 speed limits. Output craneSetPoint[1..4] goes to the crane's craneSetPoint2.
// AHCController winch payout speed cancelling the tip's heave: loadSetPoint = -gain * (tip NED down velocity), from the
//                 crane's tipVelocity[3] input when use_tip_velocity is set, otherwise from the ship speeds
//                 (w + p r_y - q r_x, small angles). Clamped to winch_speed_max; zero when cmd is false.
// Non-finite inputs are treated as 0 and counted in rejectedInputs; outputs stay finite.
#include <array>
#include <cstddef>
#include <string>

#include "marops/core/native_component.hpp"
#include "marops/models/crane/crane_kinematics.hpp"
#include "marops/models/gunnerus_defaults.hpp"
#include "marops/models/vessel_cg.hpp"

namespace marops::models::crane {

// What TipSetPoint and AHCController share: a gain applied while cmd is set, the tip's and the vessel CG's positions in
// ship axes (the lever arm of the vessel's rotation at the tip) and the count of non-finite inputs. The constructor
// declares the gain; the derived class declares the rest at its place in its own list.
class TipCompensator : public NativeComponent {
 protected:
  TipCompensator(std::string type_name, std::string description);
  void declare_tip_position();  // input tipPositionShipFrame[1..3]
  void declare_cg();            // inputs input_cg_* (vessel_cg.hpp)
  void declare_cmd(const std::string& description);
  void declare_rejected();      // output rejectedInputs
  // The gain while cmd is set, 0 otherwise.
  double active_gain() const { return cmd_ ? gain_ : 0.0; }
  // Component i of the tip's position relative to the CG in ship axes (x forward, y starboard, z up); a non-finite
  // input counts as 0 (rejected_).
  double tip_from_cg(std::size_t i);

  double gain_;
  std::array<double, 3> tip_ship_m_{};
  std::array<double, 3> cg_ship_m_ = gunnerus_defaults::cg_m;
  bool cmd_ = false;
  std::int64_t rejected_ = 0;
};

class TipSetPoint : public TipCompensator {
 public:
  TipSetPoint();

 protected:
  void on_initialize() override;
  void on_step(time_ns t, time_ns dt) override;

 private:
  double washout_time_constant_s_;
  std::array<double, 3> low_pass_{};  // low-passed induced velocity (washout)
  std::array<double, 3> ship_speed_body_{};  // surge, sway, heave
  std::array<double, 3> ship_rate_body_{};   // roll, pitch, yaw rates
  std::array<double, 3> tip_set_point_{};
};

class TipController : public NativeComponent {
 public:
  TipController();
  // Actuator speeds for a desired tip velocity (ship axes) at the given actuator state (theta1, cl1, cl2, cl3).
  std::array<double, 4> solve(const std::array<double, 3>& tip_velocity, const std::array<double, 4>& state) const;

 protected:
  void on_initialize() override;
  void on_step(time_ns t, time_ns dt) override;

 private:
  CraneGeometryParameters geometry_;  // as the Crane's (crane_geometry.hpp)
  double damping_;
  double stroke_margin_m_;
  std::array<double, 3> tip_set_point_{};
  std::array<double, 4> state_{-1.57, 1.8, 1.2, 1.5};
  std::array<double, 4> crane_set_point_{};
  std::int64_t rejected_ = 0;
};

class AHCController : public TipCompensator {
 public:
  AHCController();

 protected:
  void on_initialize() override;
  void on_step(time_ns t, time_ns dt) override;

 private:
  double winch_speed_max_;
  bool use_tip_velocity_;
  std::array<double, 3> tip_velocity_ned_{};
  double roll_rate_ = 0.0, pitch_rate_ = 0.0, heave_speed_ = 0.0;
  double load_set_point_ = 0.0;
};

}  // namespace marops::models::crane
