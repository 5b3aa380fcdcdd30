// The Crane on a fixed or prescribed-motion base: statics against an independent centre of gravity, actuators against
// the first-order-lag solution, the payload pendulum against 2 pi sqrt(L/g) and energy conservation, motion transfer
// against the rigid-body formula, winch, release, load chart and bad inputs.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "crane_harness.hpp"
#include "marops/core/math/constants.hpp"
#include "marops/core/error.hpp"

namespace mc = marops::models::crane;
using crane_test::Harness;
using crane_test::vec;
using crane_test::make_crane;

namespace {

using marops::math::pi;
constexpr double g = 9.81;

// Level ship, heading north: NED force -> ship axes (x forward, y starboard, z up).
Eigen::Vector3d ned_to_ship(const Eigen::Vector3d& f) { return {f.x(), f.y(), -f.z()}; }

// Sets the payload's continuous state (NED position, velocity) through save/restore: the entry "continuous_state"
// holds the integrator's time and then the state (position, velocity).
void set_payload(Harness& h, const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  marops::ComponentState s = h.component().save_state();
  const marops::StateEntry* e = s.find("continuous_state");
  ASSERT_NE(e, nullptr);
  ASSERT_EQ(e->count, 7u);
  for (std::size_t i = 0; i < 3; ++i) {
    s.reals[e->offset + 1 + i] = p[static_cast<Eigen::Index>(i)];
    s.reals[e->offset + 4 + i] = v[static_cast<Eigen::Index>(i)];
  }
  h.component().restore_state(s);
}

}  // namespace

TEST(Crane, AtRestBaseForceIsTotalWeightAndMomentMatchesTheCentreOfGravity) {
  for (const double theta1 : {-1.57, 0.6}) {
    Harness h(make_crane());
    h.set("input_theta1_init", theta1);
    h.set("input_cl1_init", 1.5);
    h.set("input_cl2_init", 1.6);
    h.set("input_cl3_init", 6.0);
    h.initialize();
    for (int i = 0; i < 200; ++i) h.step();
    const double m_structure = 1524.0 + 2236.0 + 1264.0 + 1000.0, m_payload = 700.0;
    const Eigen::Vector3d f_crane = vec(h, "craneForce"), f_load = vec(h, "loadForce");
    const Eigen::Vector3d total = f_crane + f_load;
    // 0.1 % (the figure): the payload hangs at rest from the first step; the residual comes from the wire
    // constraint's Baumgarte term only (the tolerance-level drift, ~1e-8 relative).
    EXPECT_NEAR(total.z(), (m_structure + m_payload) * g, 1e-3 * (m_structure + m_payload) * g);
    EXPECT_LT(std::hypot(total.x(), total.y()), 1e-3 * total.z());

    // Independent moment about the mount: weights at the chain's link centres and the payload at the chain's tip.
    const mc::CraneGeometry geo;
    const auto q = mc::joints_from_actuators(theta1, 1.5, 1.6, 6.0);
    const Eigen::Isometry3d outer = crane_test::chain_to_outer_boom(geo, q);
    Eigen::Isometry3d pivot = Eigen::Isometry3d::Identity();
    pivot.rotate(Eigen::AngleAxisd(q.theta1_rad, Eigen::Vector3d::UnitZ()));
    pivot.translate(Eigen::Vector3d(-geo.a_m, -geo.b_m, geo.l0_m + geo.l1_m));
    pivot.rotate(Eigen::AngleAxisd(-q.theta2_rad, Eigen::Vector3d::UnitY()));
    const Eigen::Vector3d centres[4] = {{0, 0, 0.5 * (geo.l0_m + geo.l1_m)},
                                        pivot * Eigen::Vector3d(0.5 * geo.l2_m, 0, 0),
                                        outer * Eigen::Vector3d(0, 0, -0.5 * geo.l3_m),
                                        outer * Eigen::Vector3d(0, 0, -(geo.l3_m + 0.5 * q.d4_m))};
    const double masses[4] = {1524.0, 2236.0, 1264.0, 1000.0};
    const Eigen::Vector3d tip = outer * Eigen::Vector3d(0, 0, -(geo.l3_m + q.d4_m));
    auto to_ship = [](const Eigen::Vector3d& c) { return Eigen::Vector3d(c.x(), -c.y(), c.z()); };  // from mount
    Eigen::Vector3d expected = Eigen::Vector3d::Zero();
    for (int i = 0; i < 4; ++i) expected += to_ship(centres[i]).cross(Eigen::Vector3d(0, 0, -masses[i] * g));
    expected += to_ship(tip).cross(Eigen::Vector3d(0, 0, -m_payload * g));

    const Eigen::Vector3d mount(5.517, 3.0, 6.624);
    const Eigen::Vector3d moment = (vec(h, "cranePosition") - mount).cross(ned_to_ship(f_crane)) +
                                   (vec(h, "tipPositionShipFrame") - mount).cross(ned_to_ship(f_load));
    EXPECT_NEAR((moment - expected).norm(), 0.0, 1e-3 * expected.norm()) << "theta1 " << theta1;
    EXPECT_NEAR((vec(h, "tipPositionShipFrame") - mount - to_ship(tip)).norm(), 0.0, 1e-9);
  }
}

TEST(Crane, ConstantCylinderSpeedMovesAtThatSpeedUntilTheStopThenHolds) {
  Harness h(make_crane());
  h.set("input_cl1_init", 1.1);
  h.set("craneSetPoint1[2]", 0.05);
  h.initialize();
  const double v = 0.05, tau = 0.1;
  double max_length = 0.0;
  for (int i = 0; i < 2000; ++i) {
    h.step();
    const double t = h.time_s();
    const double cl1 = h.get("state[2]");
    max_length = std::max(max_length, cl1);
    if (std::fabs(t - 10.0) < 1e-9) {
      // First-order lag from rest: l = l0 + v (t - tau (1 - exp(-t/tau))). The exact-exponential sub-steps and the
      // trapezoidal position leave O(h^2 v / tau) ~ 1e-7 m.
      EXPECT_NEAR(cl1, 1.1 + v * (t - tau * (1.0 - std::exp(-t / tau))), 1e-5);
      EXPECT_NEAR(h.get("actuatorSpeed[2]"), v, 1e-9);
    }
  }
  EXPECT_LE(max_length, 1.8);                  // no overshoot: the integrated state is clamped
  EXPECT_DOUBLE_EQ(h.get("state[2]"), 1.8);    // holds at the stop
  EXPECT_DOUBLE_EQ(h.get("actuatorSpeed[2]"), 0.0);
  // Reverse: leaves the stop at once.
  h.set("craneSetPoint1[2]", -0.05);
  for (int i = 0; i < 100; ++i) h.step();
  EXPECT_LT(h.get("state[2]"), 1.8 - 0.04);
}

TEST(Crane, SlewAtHalfADegreePerSecondForSixtySecondsTurnsThirtyDegrees) {
  Harness h(make_crane());
  h.initialize();
  const double start = h.get("slewAngle");
  const double omega = 0.5 * pi / 180.0, tau = 0.2;
  h.set("craneSetPoint1[1]", omega);
  for (int i = 0; i < 6000; ++i) h.step();
  const double turned = h.get("slewAngle") - start;
  // Exact lag solution (1e-7 rad: sub-step discretization), and 30 deg within the lag omega tau = 0.1 deg.
  EXPECT_NEAR(turned, omega * (60.0 - tau * (1.0 - std::exp(-60.0 / tau))), 1e-7);
  EXPECT_NEAR(turned * 180.0 / pi, 30.0, 0.15);
  EXPECT_NEAR(h.get("state[1]"), h.get("slewAngle"), 1e-15);
}

TEST(Crane, SmallSwingPeriodIsTwoPiRootLOverG) {
  Harness h(make_crane());
  h.set("wire_initial_length", 10.0);
  h.initialize();
  h.step();
  const Eigen::Vector3d tip = vec(h, "tipPosition");
  const double length = 10.0, amplitude = 0.03;
  set_payload(h, tip + length * Eigen::Vector3d(std::sin(amplitude), 0, std::cos(amplitude)), Eigen::Vector3d::Zero());
  std::vector<double> crossings;
  double previous = h.get("loadPosition[1]") - tip.x();
  for (int i = 0; i < 4000; ++i) {
    h.step();
    const double x = h.get("loadPosition[1]") - tip.x();
    if (previous < 0.0 && x >= 0.0) crossings.push_back(h.time_s() - 0.01 * x / (x - previous));
    previous = x;
  }
  ASSERT_GE(crossings.size(), 5u);
  const double period = (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  // Theory with the finite-amplitude correction (1 + a^2/16 = 1.00006); the brief allows 2 %, we hold 0.2 %: the
  // crossing interpolation error is below 1e-4 of a period at 630 samples per period.
  const double theory = 2.0 * pi * std::sqrt(length / g) * (1.0 + amplitude * amplitude / 16.0);
  EXPECT_NEAR(period, theory, 2e-3 * theory);
}

TEST(Crane, UndampedSwingKeepsItsEnergyOverHundredSeconds) {
  Harness h(make_crane(), 1e-9);
  h.set("wire_initial_length", 8.0);
  h.set("payload_damping", 0.0);
  h.initialize();
  h.step();
  const Eigen::Vector3d tip = vec(h, "tipPosition");
  const double length = 8.0, a = 0.3, m = 700.0;
  // A 3-D swing: displaced north, pushed east.
  set_payload(h, tip + length * Eigen::Vector3d(std::sin(a), 0, std::cos(a)), Eigen::Vector3d(0, 0.8, 0));
  auto energy = [&] {
    const Eigen::Vector3d v = vec(h, "loadVelocity");
    return 0.5 * m * v.squaredNorm() - m * g * (h.get("loadPosition[3]") - (tip.z() + length));
  };
  // Outputs refresh at the next step; the initial energy from the set state.
  const double e0 = m * g * length * (1.0 - std::cos(a)) + 0.5 * m * 0.8 * 0.8;
  double worst = 0.0;
  for (int i = 0; i < 10000; ++i) {
    h.step();
    worst = std::max(worst, std::fabs(energy() - e0));
    ASSERT_NEAR((vec(h, "loadPosition") - tip).norm(), length, 1e-4);
  }
  // 0.1 % of the swing energy over 100 s (the figure): Adams at rtol 1e-9 and the critically damped
  // Baumgarte term keep the drift near 1e-6 relative.
  EXPECT_LT(worst, 1e-3 * e0);
}

TEST(Crane, PrescribedShipMotionMovesTheTipRigidlyAndThePayloadFeelsTheHeave) {
  Harness h(make_crane());
  h.set("wire_initial_length", 6.0);
  h.set("payload_damping", 0.0);
  const double amp = 1.0, w = 0.9, roll_amp = 0.04, wr = 1.3;
  auto apply = [&](double t) {
    h.set("shipMotionDown", amp * std::sin(w * t));
    h.set("shipMotionDownSpeed", amp * w * std::cos(w * t));
    h.set("shipMotionHeaveAcceleration", -amp * w * w * std::sin(w * t));
  };
  apply(0.0);
  h.initialize();
  const mc::CraneGeometry geo;
  double worst_tension = 0.0;
  for (int i = 0; i < 3000; ++i) {
    apply(h.time_s());
    h.step();
    const double t = h.time_s();
    // Payload follows the heave rigidly: T = m (g + A w^2 sin(w t)). The acceleration input is held over the step
    // (error A w^3 dt = 7e-3 m/s^2, 0.07 % of g); 0.5 % of m g covers it and the start transient.
    if (t > 5.0) {
      worst_tension = std::max(worst_tension,
                               std::fabs(h.get("wireTension") - 700.0 * (g + amp * w * w * std::sin(w * t))));
    }
  }
  EXPECT_LT(worst_tension, 5e-3 * 700.0 * g);

  // Roll: the tip's NED position is the CG plus R(roll) times the lever (independent rotation with Eigen).
  Harness r(make_crane());
  auto apply_roll = [&](double t) {
    r.set("shipMotionRoll", roll_amp * std::sin(wr * t));
    r.set("shipMotionRollSpeed", roll_amp * wr * std::cos(wr * t));
    r.set("shipMotionRollAcceleration", -roll_amp * wr * wr * std::sin(wr * t));
  };
  apply_roll(0.0);
  r.initialize();
  for (int i = 0; i < 500; ++i) {
    apply_roll(r.time_s());
    r.step();
  }
  const double t = r.time_s();
  const double roll = roll_amp * std::sin(wr * t);
  const Eigen::Vector3d tip_ship = vec(r, "tipPositionShipFrame");
  const Eigen::Vector3d lever(tip_ship.x() - 15.56, tip_ship.y() - 0.0, -(tip_ship.z() - 2.79));
  const Eigen::Vector3d expected = Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()) * lever;
  // The pose at the step end is extrapolated from the step start to second order: error ~ A w^3 dt^3 / 6 < 1e-7 m.
  EXPECT_NEAR((vec(r, "tipPosition") - expected).norm(), 0.0, 1e-5);
}

TEST(Crane, WinchPaysOutAndTheWireCarriesThePayload) {
  Harness h(make_crane());
  h.initialize();
  h.set("winchSetPoint", 0.5);
  for (int i = 0; i < 400; ++i) h.step();
  h.set("winchSetPoint", 0.0);
  for (int i = 0; i < 1000; ++i) h.step();
  const double length = h.get("wireLength");
  // 4 s at 0.5 m/s less the start lag (acceleration limit 5 m/s^2, tau 0.05 s): between 1.9 and 2 m paid out.
  EXPECT_GT(length, 5.0 + 1.9);
  EXPECT_LT(length, 5.0 + 2.0);
  EXPECT_NEAR((vec(h, "loadPosition") - vec(h, "tipPosition")).norm(), length, 1e-4);
  // At rest after the stop (Baumgarte settles in ~1 s, undamped vertical motion is constrained): T = m g within 0.5 %.
  EXPECT_NEAR(h.get("wireTension"), 700.0 * g, 5e-3 * 700.0 * g);
}

TEST(Crane, ReleaseDropsTheLoad) {
  Harness h(make_crane());
  h.initialize();
  for (int i = 0; i < 10; ++i) h.step();
  EXPECT_GT(h.get("wireTension"), 0.9 * 700.0 * g);
  h.set("release", 1.0);
  h.step();
  const Eigen::Vector3d held = vec(h, "loadPosition");
  h.set("release", 0.0);  // latched: stays released
  for (int i = 0; i < 100; ++i) h.step();
  EXPECT_EQ(h.get("wireTension"), 0.0);
  EXPECT_EQ(vec(h, "loadForce").norm(), 0.0);
  EXPECT_EQ((vec(h, "loadPosition") - held).norm(), 0.0);
  EXPECT_TRUE(h.outputs_finite());
}

TEST(Crane, LoadChartFlagsAnOverload) {
  // Folded (outreach ~2 m): 15 t gives 15e3 g 2 ~ 0.3 MN m < 600 kN m allowed.
  Harness folded(make_crane());
  folded.set("payload_mass", 15000.0);
  folded.initialize();
  for (int i = 0; i < 10; ++i) folded.step();
  EXPECT_LT(folded.get("outreach"), 4.0);
  EXPECT_NEAR(folded.get("ratedLoadMoment"), 600e3, 1e-6);
  EXPECT_EQ(folded.get("overload"), 0.0);
  // Stretched out (outreach > 10 m): 5 t exceeds the chart.
  Harness out(make_crane());
  out.set("payload_mass", 5000.0);
  out.set("input_cl1_init", 1.5);
  out.set("input_cl2_init", 1.9);
  out.set("input_cl3_init", 11.5);
  out.initialize();
  for (int i = 0; i < 10; ++i) out.step();
  const double reach = out.get("outreach");
  EXPECT_GT(reach, 10.0);
  const double rated = 600e3 + (reach - 4.0) / (20.3 - 4.0) * (415.9e3 - 600e3);
  EXPECT_NEAR(out.get("ratedLoadMoment"), rated, 1e-6 * rated);
  EXPECT_NEAR(out.get("loadMoment"), out.get("wireTension") * reach, 1e-6);
  EXPECT_NEAR(out.get("ratedCapacity"), rated / (g * reach), 1e-9 * rated);
  EXPECT_EQ(out.get("overload"), 1.0);
}

TEST(Crane, BadSetPointsAreClampedOrRejectedAndNeverGoNaN) {
  Harness h(make_crane());
  h.initialize();
  h.set("craneSetPoint1[1]", std::nan(""));
  h.set("craneSetPoint2[3]", std::numeric_limits<double>::infinity());
  h.set("craneSetPoint1[4]", 1e9);
  h.set("winchSetPoint", -std::numeric_limits<double>::infinity());
  h.set("loadSetPoint", 50.0);
  h.set("shipMotionRoll", std::nan(""));
  h.set("shipMotionDownSpeed", std::numeric_limits<double>::infinity());
  for (int i = 0; i < 300; ++i) {
    h.step();
    ASSERT_TRUE(h.outputs_finite()) << "at " << h.time_s();
  }
  EXPECT_GT(h.get("rejectedSetPoints"), 0.0);
  EXPECT_GT(h.get("clampedSetPoints"), 0.0);
  EXPECT_GT(h.get("lastProblem"), 0.0);
  EXPECT_STRNE(mc::Crane::problem_text(static_cast<std::int64_t>(h.get("lastProblem"))), "unknown");
  EXPECT_LE(std::fabs(h.get("actuatorSpeed[4]")), 0.5 + 1e-12);  // telescope speed limit
  EXPECT_LE(std::fabs(h.get("winchSpeed")), 1.0 + 1e-12);
  EXPECT_DOUBLE_EQ(h.get("actuatorSpeed[1]"), 0.0);  // NaN slew became 0
}

TEST(Crane, BadParametersAreRejectedAtInitializeNamingTheParameter) {
  auto message_of = [](const std::string& name, double value) {
    Harness h(make_crane());
    h.set(name, value);
    try {
      h.initialize();
    } catch (const marops::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message_of("payload_mass", -5.0).find("payload_mass"), std::string::npos);
  EXPECT_NE(message_of("cl1_min", 1.9).find("cl1_min"), std::string::npos);
  EXPECT_NE(message_of("input_cl3_init", 20.0).find("input_cl3_init"), std::string::npos);
  EXPECT_NE(message_of("wire_initial_length", 500.0).find("wire_initial_length"), std::string::npos);
  EXPECT_NE(message_of("l2", std::nan("")).find("l2"), std::string::npos);
}

TEST(Crane, PowerDemandIsIdlePlusLiftingPowerOverEfficiency) {
  Harness h(make_crane());
  h.set("wire_initial_length", 10.0);
  h.initialize();
  for (int i = 0; i < 100; ++i) h.step();
  EXPECT_NEAR(h.get("powerDemand"), 5000.0, 1e-6);  // at rest: idle only
  h.set("winchSetPoint", -0.5);                      // haul in: lifts the payload at 0.5 m/s
  for (int i = 0; i < 300; ++i) h.step();
  // P = idle + m g v / eta (the payload moves at constant speed: tension m g within the 0.5 % of the winch test).
  EXPECT_NEAR(h.get("powerDemand"), 5000.0 + 700.0 * g * 0.5 / 0.7, 0.005 * 700.0 * g * 0.5 / 0.7);
  h.set("winchSetPoint", 0.5);  // lowering is not regenerated
  for (int i = 0; i < 300; ++i) h.step();
  EXPECT_NEAR(h.get("powerDemand"), 5000.0, 1e-6);
}
