// Calm water at rest, static heel and trim against hydrostatics.
#include <gtest/gtest.h>

#include "vessel_harness.hpp"

using namespace vessel_test;

namespace {
// Gunnerus numbers of physics.md, written out here independently of the model's defaults.
constexpr double rho = 1025.0, g = 9.81, volume = 560.12, gm_t = 2.304, gm_l = 39.015;
constexpr double c33 = rho * g * 282.05, c35 = 4.217e6;
}  // namespace

TEST(VesselStatics, CalmWaterWithoutForcesStaysAtRest) {
  // Every load is exactly zero at rest in calm water: the state must not move by more than 1e-9 m over 100 s.
  Harness h;
  h.set("initial_north_position", 10.0);
  h.set("initial_east_position", -5.0);
  h.set("initial_heading", 0.7);
  h.initialize();
  h.run(100.0);
  EXPECT_NEAR(h.get("cgShipMotion.ned.north"), 10.0, 1e-9);
  EXPECT_NEAR(h.get("cgShipMotion.ned.east"), -5.0, 1e-9);
  EXPECT_NEAR(h.get("cgShipMotion.ned.down"), 0.0, 1e-9);
  EXPECT_NEAR(h.get("cgShipMotion.angularDisplacement.roll"), 0.0, 1e-9);
  EXPECT_NEAR(h.get("cgShipMotion.angularDisplacement.pitch"), 0.0, 1e-9);
  EXPECT_NEAR(h.get("cgShipMotion.angularDisplacement.yaw"), 0.7, 1e-9);
  EXPECT_EQ(h.get("wave_elevation"), 0.0);
}

namespace {
// Mean of a signal over the last `window` seconds of a run of `duration` seconds.
double settled_mean(Harness& h, const std::string& name, double duration, double window) {
  double sum = 0.0;
  int n = 0;
  h.run(duration, 0.05, [&](double t) {
    if (t > duration - window) {
      sum += h.get(name);
      ++n;
    }
  });
  return sum / n;
}
}  // namespace

TEST(VesselStatics, TransverseMomentGivesHeelMOverRhoGVGMT) {
  // A couple of vertical body forces +-F at ypos = +-d (same xpos as the CG): pure roll moment M = 2 d F.
  // Static heel phi = M / (rho g V GM_T) (small angle, 0.03 rad: sin phi = phi to 0.015 %). The roll mode is
  // damped at zeta ~ 0.05 (decay time ~15 s); after 300 s the residual oscillation is below 1e-8. Tolerance 2 %.
  Harness h;
  const double force = 1.0e5, d = 2.0;
  for (int i = 0; i < 2; ++i) {
    const std::string b = "additionalBodyForce[" + std::to_string(i) + "].";
    h.set(b + "force.heave", i == 0 ? force : -force);
    h.set(b + "pointOfAttackRel2APAndBL.xpos", 15.56);
    h.set(b + "pointOfAttackRel2APAndBL.ypos", i == 0 ? d : -d);
    h.set(b + "pointOfAttackRel2APAndBL.zpos", 2.79);
  }
  h.initialize();
  const double expected = 2.0 * d * force / (rho * g * volume * gm_t);
  const double heel = settled_mean(h, "cgShipMotion.angularDisplacement.roll", 300.0, 10.0);
  EXPECT_GT(heel, 0.0);  // starboard down for a downward force at starboard
  EXPECT_NEAR(heel / expected, 1.0, 0.02);
  EXPECT_NEAR(h.get("cgShipMotion.ned.down"), 0.0, 1e-6);
}

TEST(VesselStatics, LongitudinalMomentGivesTrimMOverRhoGVGML) {
  // Couple +-F at xpos = lcg -+ d (down at the stern, up at the bow): pitch moment M5 = +2 d F (bow up).
  // Without the heave-pitch coupling: theta = M5 / (rho g V GM_L). With the coupling C35 the 2x2 static solution
  // theta = M5 C33 / (C33 C55 - C35^2) (2.9 % larger). Both within 2 %.
  for (bool coupled : {false, true}) {
    Harness h;
    const double force = 2.0e5, d = 10.0;
    for (int i = 0; i < 2; ++i) {
      const std::string b = "additionalBodyForce[" + std::to_string(i) + "].";
      h.set(b + "force.heave", i == 0 ? force : -force);
      h.set(b + "pointOfAttackRel2APAndBL.xpos", i == 0 ? 15.56 - d : 15.56 + d);
      h.set(b + "pointOfAttackRel2APAndBL.zpos", 2.79);
    }
    if (!coupled) h.set("restoring_heave_pitch", 0.0);
    h.initialize();
    const double m5 = 2.0 * d * force;
    const double c55 = rho * g * volume * gm_l;
    const double expected = coupled ? m5 * c33 / (c33 * c55 - c35 * c35) : m5 / c55;
    const double trim = settled_mean(h, "cgShipMotion.angularDisplacement.pitch", 200.0, 10.0);
    EXPECT_GT(trim, 0.0);
    EXPECT_NEAR(trim / expected, 1.0, 0.02) << (coupled ? "coupled" : "uncoupled");
  }
}

TEST(VesselStatics, NedForceAtAnOffsetPointHeelsTheVessel) {
  // A downward NED force F at ypos = d (crane load to starboard) sinks and heels the vessel: heave z = F / C33 and
  // roll = F d / C44 (zero pitch lever: xpos at the CG; coupling off). 2 %.
  Harness h;
  const double force = 5.0e4, d = 3.0;
  h.set("additionalNedForce[1].force.down", force);
  h.set("additionalNedForce[1].pointOfAttackRel2APAndBL.xpos", 15.56);
  h.set("additionalNedForce[1].pointOfAttackRel2APAndBL.ypos", d);
  h.set("additionalNedForce[1].pointOfAttackRel2APAndBL.zpos", 2.79);
  h.set("restoring_heave_pitch", 0.0);
  h.initialize();
  const double heel = settled_mean(h, "cgShipMotion.angularDisplacement.roll", 300.0, 10.0);
  EXPECT_NEAR(heel / (force * d / (rho * g * volume * gm_t)), 1.0, 0.02);
  EXPECT_NEAR(h.get("cgShipMotion.ned.down") / (force / c33), 1.0, 0.02);
}
