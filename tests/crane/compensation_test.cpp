// TipSetPoint, TipController and AHCController: the pseudo-inverse reproduces the desired tip velocity, stops and
// limits are honoured, and closed around the Crane on a prescribed moving base they cancel most of the vessel-induced
// tip and payload motion.
#include <cmath>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "crane_harness.hpp"
#include "marops/models/crane/compensation.hpp"

namespace mc = marops::models::crane;
using crane_test::Harness;
using crane_test::vec;

namespace {

// Tip velocity (ship axes) produced by actuator speeds, through the kinematics (independent of the solver).
Eigen::Vector3d tip_velocity_of(const std::array<double, 4>& rates, const std::array<double, 4>& state) {
  const mc::CraneGeometry g;
  const auto q = mc::joints_from_actuators(state[0], state[1], state[2], state[3]);
  Eigen::Vector4d joint_rates(rates[0], rates[1] * mc::main_boom_angle_rate_per_length(state[1]),
                              rates[2] * mc::outer_boom_angle_rate_per_length(state[2]), rates[3]);
  Eigen::Vector3d v = mc::tip_jacobian(g, q) * joint_rates;
  v.y() = -v.y();
  return v;
}

double rms_deviation(const std::vector<Eigen::Vector3d>& samples) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& s : samples) mean += s;
  mean /= double(samples.size());
  double sum = 0.0;
  for (const auto& s : samples) sum += (s - mean).squaredNorm();
  return std::sqrt(sum / double(samples.size()));
}

}  // namespace

TEST(TipController, PseudoInverseReproducesTheDesiredTipVelocity) {
  mc::TipController controller;
  Harness h(std::make_unique<mc::TipController>());
  h.initialize();
  const std::array<double, 4> state{-1.2, 1.5, 1.6, 5.0};
  auto* tc = dynamic_cast<mc::TipController*>(&h.component());
  for (const auto& v : {std::array<double, 3>{0.05, -0.03, 0.04}, std::array<double, 3>{0.0, 0.1, 0.0},
                        std::array<double, 3>{-0.02, 0.0, -0.08}}) {
    const auto rates = tc->solve(v, state);
    // Damped least squares with mu = 0.05 against weighted singular values of order 1: bias below 1 %.
    EXPECT_NEAR((tip_velocity_of(rates, state) - Eigen::Vector3d(v[0], v[1], v[2])).norm(), 0.0,
                0.01 * std::hypot(v[0], std::hypot(v[1], v[2])));
  }
}

TEST(TipController, StopsLockTheCylinderAndLimitsScaleTheCommand) {
  Harness h(std::make_unique<mc::TipController>());
  h.initialize();
  auto* tc = dynamic_cast<mc::TipController*>(&h.component());
  // Telescope fully out: a velocity along the outer boom cannot extend it further.
  const std::array<double, 4> out{-1.57, 1.5, 1.6, 11.5};
  const auto q = mc::joints_from_actuators(out[0], out[1], out[2], out[3]);
  Eigen::Vector3d along = mc::tip_jacobian(mc::CraneGeometry{}, q).col(3);
  along.y() = -along.y();
  const Eigen::Vector3d v = 0.05 * along.normalized();
  const auto rates = tc->solve({v.x(), v.y(), v.z()}, out);
  EXPECT_EQ(rates[3], 0.0);
  // A huge request is scaled into the limits, keeping its direction.
  const std::array<double, 4> mid{-1.2, 1.5, 1.6, 5.0};
  const auto big = tc->solve({30.0, -20.0, 10.0}, mid);
  const double limits[4] = {0.2, 0.1, 0.1, 0.5};
  double worst = 0.0;
  for (int k = 0; k < 4; ++k) worst = std::max(worst, std::fabs(big[k]) / limits[k]);
  EXPECT_NEAR(worst, 1.0, 1e-12);
  const auto small = tc->solve({0.003, -0.002, 0.001}, mid);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(big[k] / worst, small[k] * (big[0] / worst) / small[0], 1e-3 * limits[k]);
  // Non-finite inputs are treated as 0 and counted.
  h.set("tipSetPoint[1]", std::nan(""));
  h.set("state[3]", std::numeric_limits<double>::infinity());
  h.step();
  EXPECT_GT(h.get("rejectedInputs"), 0.0);
  for (int k = 1; k <= 4; ++k) EXPECT_TRUE(std::isfinite(h.get("craneSetPoint[" + std::to_string(k) + "]")));
}

TEST(TipSetPoint, CancelsTheRigidBodyVelocityOfTheTip) {
  Harness h(std::make_unique<mc::TipSetPoint>());
  h.initialize();
  h.set("tipPositionShipFrame[1]", 5.0);
  h.set("tipPositionShipFrame[2]", 9.0);
  h.set("tipPositionShipFrame[3]", 8.0);
  h.set("shipMotionRollSpeed", 0.1);
  h.set("shipMotionHeaveSpeed", 0.3);
  h.step();
  EXPECT_EQ(vec(h, "tipSetPoint").norm(), 0.0);  // cmd off
  h.set("cmd", 1.0);
  h.step();
  // Body lever r = (5 - 15.56, 9, -(8 - 2.79)); v = w + p x r: (0, -p r_z, w + p r_y) in body (z down).
  const double rz = -(8.0 - 2.79);
  EXPECT_NEAR(h.get("tipSetPoint[1]"), 0.0, 1e-12);
  EXPECT_NEAR(h.get("tipSetPoint[2]"), 0.1 * rz, 1e-12);
  EXPECT_NEAR(h.get("tipSetPoint[3]"), 0.3 + 0.1 * 9.0, 1e-12);  // ship z up = -(body z)
}

TEST(TipSetPoint, WashoutForgetsASteadyDrift) {
  Harness h(std::make_unique<mc::TipSetPoint>());
  h.set("washout_time_constant", 10.0);
  h.set("cmd", 1.0);
  h.initialize();
  h.set("shipMotionSwaySpeed", 0.1);  // steady drift to starboard
  h.step();
  EXPECT_NEAR(h.get("tipSetPoint[2]"), -0.1 * std::exp(-0.001), 1e-9);  // first step: passes the step change
  for (int i = 1; i < 5000; ++i) h.step();
  // High-pass of a step: exp(-t / T) = exp(-5) after 50 s (exact discretization).
  EXPECT_NEAR(h.get("tipSetPoint[2]"), -0.1 * std::exp(-5.0), 1e-9);
}

TEST(AHCController, WinchSpeedCancelsTheTipHeave) {
  Harness h(std::make_unique<mc::AHCController>());
  h.initialize();
  h.set("tipPositionShipFrame[1]", 15.56);
  h.set("tipPositionShipFrame[2]", 10.0);
  h.set("shipMotionHeaveSpeed", 0.2);
  h.set("shipMotionRollSpeed", 0.01);
  h.set("cmd", 1.0);
  h.step();
  // Tip down velocity w + p r_y = 0.2 + 0.1; payout the opposite.
  EXPECT_NEAR(h.get("loadSetPoint"), -0.3, 1e-12);
  h.set("shipMotionHeaveSpeed", 50.0);
  h.step();
  EXPECT_NEAR(h.get("loadSetPoint"), -1.0, 1e-12);  // clamped to winch_speed_max
  h.set("cmd", 0.0);
  h.step();
  EXPECT_EQ(h.get("loadSetPoint"), 0.0);
}

namespace {

// Crane with TipSetPoint, TipController and AHCController on a base that heaves, rolls and pitches harmonically.
// The loop is Jacobi-like: the controllers see the crane's outputs of the previous step.
struct CompensatedCrane {
  Harness crane{crane_test::make_crane()};
  Harness tip_set_point{std::make_unique<mc::TipSetPoint>()};
  Harness tip_controller{std::make_unique<mc::TipController>()};
  Harness ahc{std::make_unique<mc::AHCController>()};
  double heave = 0.5, roll = 0.05, pitch = 0.02, w = 0.8;

  // Euler angles and their rates at t; body rates and their derivatives follow from the kinematic relation.
  void ship_at(double t, double* eta, double* nu) const {
    const double phi = roll * std::sin(w * t + 0.5), theta = pitch * std::sin(w * t + 1.0);
    const double phid = roll * w * std::cos(w * t + 0.5), thetad = pitch * w * std::cos(w * t + 1.0);
    const double z = heave * std::sin(w * t), zd = heave * w * std::cos(w * t);
    eta[0] = z;
    eta[1] = phi;
    eta[2] = theta;
    // Body rates with psi_dot = 0: p = phi_dot, q = cos(phi) theta_dot, r = -sin(phi) theta_dot.
    nu[3] = phid;
    nu[4] = std::cos(phi) * thetad;
    nu[5] = -std::sin(phi) * thetad;
    const Eigen::Matrix3d r = (Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX())).toRotationMatrix();
    const Eigen::Vector3d body = r.transpose() * Eigen::Vector3d(0, 0, zd);
    nu[0] = body.x();
    nu[1] = body.y();
    nu[2] = body.z();
    eta[3] = zd;
  }
  void apply_ship(double t) {
    double eta[4], nu[6], eta_p[4], nu_p[6], eta_m[4], nu_m[6];
    ship_at(t, eta, nu);
    const double h = 1e-5;
    ship_at(t + h, eta_p, nu_p);
    ship_at(t - h, eta_m, nu_m);
    crane.set("shipMotionDown", eta[0]);
    crane.set("shipMotionRoll", eta[1]);
    crane.set("shipMotionPitch", eta[2]);
    crane.set("shipMotionDownSpeed", eta[3]);
    const char* acc[6] = {"shipMotionSurgeAcceleration", "shipMotionSwayAcceleration", "shipMotionHeaveAcceleration",
                          "shipMotionRollAcceleration", "shipMotionPitchAcceleration", "shipMotionYawAcceleration"};
    for (int i = 0; i < 6; ++i) crane.set(acc[i], (nu_p[i] - nu_m[i]) / (2 * h));
    crane.set("shipMotionRollSpeed", nu[3]);
    crane.set("shipMotionPitchSpeed", nu[4]);
    crane.set("shipMotionYawSpeed", nu[5]);
    const char* speeds[6] = {"shipMotionSurgeSpeed", "shipMotionSwaySpeed", "shipMotionHeaveSpeed",
                             "shipMotionRollSpeed", "shipMotionPitchSpeed", "shipMotionYawSpeed"};
    for (int i = 0; i < 6; ++i) tip_set_point.set(speeds[i], nu[i]);
    ahc.set("shipMotionHeaveSpeed", nu[2]);
    ahc.set("shipMotionRollSpeed", nu[3]);
    ahc.set("shipMotionPitchSpeed", nu[4]);
  }
  void init(bool tip_on, bool ahc_on) {
    crane.set("input_theta1_init", -1.4);
    crane.set("input_cl1_init", 1.5);
    crane.set("input_cl2_init", 1.6);
    crane.set("input_cl3_init", 5.0);
    crane.set("payload_damping", 50.0);
    tip_set_point.set("cmd", tip_on ? 1.0 : 0.0);
    ahc.set("cmd", ahc_on ? 1.0 : 0.0);
    ahc.set("use_tip_velocity", 1.0);
    apply_ship(0.0);
    crane.initialize();
    tip_set_point.initialize();
    tip_controller.initialize();
    ahc.initialize();
  }
  void step() {
    const double t = crane.time_s();
    apply_ship(t);
    for (int i = 1; i <= 3; ++i) {
      const std::string k = "[" + std::to_string(i) + "]";
      tip_set_point.set("tipPositionShipFrame" + k, crane.get("tipPositionShipFrame" + k));
      ahc.set("tipPositionShipFrame" + k, crane.get("tipPositionShipFrame" + k));
      ahc.set("tipVelocity" + k, crane.get("tipVelocity" + k));
    }
    tip_set_point.step();
    for (int i = 1; i <= 3; ++i) {
      const std::string k = "[" + std::to_string(i) + "]";
      tip_controller.set("tipSetPoint" + k, tip_set_point.get("tipSetPoint" + k));
    }
    for (int i = 1; i <= 4; ++i) {
      const std::string k = "[" + std::to_string(i) + "]";
      tip_controller.set("state" + k, crane.get("state" + k));
    }
    tip_controller.step();
    ahc.step();
    for (int i = 1; i <= 4; ++i) {
      const std::string k = "[" + std::to_string(i) + "]";
      crane.set("craneSetPoint2" + k, tip_controller.get("craneSetPoint" + k));
    }
    crane.set("loadSetPoint", ahc.get("loadSetPoint"));
    crane.step();
  }
};

struct Motion {
  double tip_rms, payload_heave_rms;
};

Motion run(bool tip_on, bool ahc_on) {
  CompensatedCrane c;
  c.init(tip_on, ahc_on);
  std::vector<Eigen::Vector3d> tip;
  std::vector<Eigen::Vector3d> payload_down;
  for (int i = 0; i < 6000; ++i) {
    c.step();
    if (c.crane.time_s() > 20.0) {
      tip.push_back(vec(c.crane, "tipPosition"));
      payload_down.emplace_back(0.0, 0.0, c.crane.get("loadPosition[3]"));
      EXPECT_TRUE(c.crane.outputs_finite());
    }
  }
  return {rms_deviation(tip), rms_deviation(payload_down)};
}

}  // namespace

TEST(Compensation, TipCompensationCancelsMostOfTheTipMotionOnAMovingBase) {
  const Motion off = run(false, false), on = run(true, false);
  ASSERT_GT(off.tip_rms, 0.2);
  // The issue asks for 70 %; the remaining motion comes from the actuator lag (omega tau = 0.08) and one step of delay.
  EXPECT_LT(on.tip_rms, 0.3 * off.tip_rms) << "off " << off.tip_rms << " on " << on.tip_rms;
}

TEST(Compensation, HeaveCompensationCancelsMostOfThePayloadHeaveOnAMovingBase) {
  const Motion off = run(false, false), on = run(false, true);
  ASSERT_GT(off.payload_heave_rms, 0.2);
  // The issue asks for 80 %; the winch lag (omega tau = 0.04) and one step of delay leave a few per cent.
  EXPECT_LT(on.payload_heave_rms, 0.2 * off.payload_heave_rms)
      << "off " << off.payload_heave_rms << " on " << on.payload_heave_rms;
}
