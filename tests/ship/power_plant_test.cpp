// PowerPlant: frequency dip against the linearised swing equation, restoration, power limitation, genset trip.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "harness.hpp"
#include "marops/core/math/constants.hpp"

using marops::test::Harness;

namespace {
using marops::math::pi;

// Nadir of the linearised swing equation + droop governor for a load step d (pu of the online rating), from its
// closed-form solution: 2 H T_g x'' + 2 H x' + x / R = -d, x(0) = 0, x'(0) = -d / (2 H), x = df / f0.
double analytic_nadir_pu(double h, double t_g, double r, double d) {
  const double a = 2.0 * h * t_g, b = 2.0 * h, c = 1.0 / r;
  const double sigma = b / (2.0 * a);
  const double wd = std::sqrt(c / a - sigma * sigma);
  const double x_ss = -d * r;
  const double amp_a = -x_ss;
  const double amp_b = (-d / (2.0 * h) + sigma * amp_a) / wd;
  double nadir = 0.0;
  for (double t = 0.0; t < 20.0; t += 1e-4) {
    nadir = std::min(nadir, x_ss + std::exp(-sigma * t) * (amp_a * std::cos(wd * t) + amp_b * std::sin(wd * t)));
  }
  return nadir;
}

TEST(PowerPlant, LoadStepDipMatchesTheSwingEquation) {
  Harness plant("PowerPlant");
  plant.set("genset_count", 2);
  plant.set("secondary_time_constant", 0.0);  // droop only: the linear second-order system
  plant.set("governor_rate_limit", 100.0);    // out of the way for a small step
  plant.set("hotel_load", 200e3);
  plant.initialize();
  EXPECT_DOUBLE_EQ(plant.get("bus_frequency"), 60.0);
  plant.set("hotel_load", 247.5e3);  // +0.05 pu of the 950 kW online
  double f_min = 60.0;
  for (int k = 0; k < 3000; ++k) {
    plant.step(0.01);
    f_min = std::min(f_min, plant.get("bus_frequency"));
  }
  const double nadir_hz = 60.0 * (1.0 + analytic_nadir_pu(1.5, 1.0, 0.04, 0.05));
  // RK4 at 10 ms on a 3 rad/s mode is exact to ~1e-7; sampling the nadir every 10 ms loses < 0.1 % of the dip.
  EXPECT_NEAR(60.0 - f_min, 60.0 - nadir_hz, 0.005 * (60.0 - nadir_hz));
  // Droop steady state: df = -R d f0 (after 30 s the oscillation has decayed by e^-15).
  EXPECT_NEAR(plant.get("bus_frequency"), 60.0 * (1.0 - 0.04 * 0.05), 1e-4);
  // Equal sharing.
  EXPECT_NEAR(plant.get("P1"), plant.get("P2"), 1e-6);
  EXPECT_NEAR(plant.get("Ptot"), 247.5e3, 1.0);
  EXPECT_EQ(plant.get("blackout"), 0.0);
}

TEST(PowerPlant, SecondaryControlRestoresTheFrequency) {
  Harness plant("PowerPlant");
  plant.set("hotel_load", 100e3);
  plant.initialize();
  plant.set("hotel_load", 400e3);
  double f_min = 60.0;
  for (int k = 0; k < 20000; ++k) {
    plant.step(0.01);
    f_min = std::min(f_min, plant.get("bus_frequency"));
  }
  EXPECT_LT(f_min, 59.5);  // a real dip happened (droop alone would settle 0.76 Hz low)
  // Isochronous restore with T_s = 20 s: after 200 s the offset is below e^-10 of the droop offset.
  EXPECT_NEAR(plant.get("bus_frequency"), 60.0, 1e-3);
}

// Two azimuths + tunnel with their drives on the plant, stepped by hand in Jacobi order (outputs of step k feed the
// inputs of step k + 1, as the master does).
struct ThrusterPlant {
  std::vector<std::unique_ptr<Harness>> drives, thrusters;
  Harness plant{"PowerPlant", "powerPlant"};
  explicit ThrusterPlant(int gensets, double hotel_w) {
    for (int i = 0; i < 3; ++i) {
      drives.push_back(std::make_unique<Harness>("ThrusterDrive"));
      thrusters.push_back(std::make_unique<Harness>(i < 2 ? "PMAzimuth" : "TunnelThruster"));
    }
    drives[2]->set("prop_diam", 1.0);
    drives[2]->set("max_shaft_speed", 55.0);
    drives[2]->set("max_shaft_acceleration", 10.0);
    plant.set("genset_count", gensets);
    plant.set("hotel_load", hotel_w);
    for (auto& d : drives) d->initialize();
    for (auto& t : thrusters) t->initialize();
    plant.initialize();
  }
  void command(double az_n, double tunnel_n) {
    drives[0]->set("ThrustCom", az_n);
    drives[1]->set("ThrustCom", az_n);
    drives[2]->set("ThrustCom", tunnel_n);
  }
  void step() {
    for (auto& d : drives) d->step(0.01);
    for (auto& t : thrusters) t->step(0.01);
    plant.step(0.01);
    for (std::size_t i = 0; i < 3; ++i) {
      const std::string k = std::to_string(i + 1);
      thrusters[i]->set("input_act_revs", drives[i]->get("Shaft.f") * 60.0 / (2.0 * pi));
      drives[i]->set("Shaft.e", thrusters[i]->get("output_torque"));
      drives[i]->set("power_limit_factor", plant.get("power_limit_factor"));
      plant.set("drive_power[" + k + "]", drives[i]->get("P_el"));
      plant.set("drive_power_demand[" + k + "]", drives[i]->get("P_demand"));
    }
  }
  double drive_power() const {
    double p = 0;
    for (const auto& d : drives) p += d->get("P_el");
    return p;
  }
};

TEST(PowerPlant, DemandAboveTheRatingIsLimitedNotABlackout) {
  ThrusterPlant ship(2, 80e3);
  ship.command(75e3, 28e3);  // full thrust everywhere: about 1.3 MW demanded, 822 kW available
  double f_min = 60.0, p_max = 0.0;
  for (int k = 0; k < 6000; ++k) {
    ship.step();
    f_min = std::min(f_min, ship.plant.get("bus_frequency"));
    p_max = std::max(p_max, ship.plant.get("Ptot"));
  }
  EXPECT_EQ(ship.plant.get("blackout"), 0.0);
  EXPECT_GT(ship.plant.get("drive_power_demand[1]") * 2 + ship.plant.get("drive_power_demand[3]"), 1.2e6);
  EXPECT_LT(ship.plant.get("power_limit_factor"), 0.8);
  // Never above the online rating; the frequency may enter the load-shedding band (58 Hz down to the 54 Hz trip),
  // where the taper cuts thrust, but stays 2 Hz clear of the trip.
  EXPECT_LE(p_max, 950e3);
  EXPECT_GT(f_min, 56.0);
  // Steady state: the limit factor (P_avail / D)^(2/3) makes the drives draw the available power (P ~ T^(3/2)),
  // to 1 % (the tunnel's speed clip makes its demand-to-power map not exactly cubic).
  const double available = ship.plant.get("available_power");
  EXPECT_NEAR(available, 0.95 * 950e3 - 80e3, 1.0);
  EXPECT_NEAR(ship.drive_power(), available, 0.01 * available);
}

TEST(PowerPlant, GensetTripIsSurvived) {
  ThrusterPlant ship(3, 100e3);
  ship.command(40e3, 10e3);
  for (int k = 0; k < 3000; ++k) ship.step();
  const double load = ship.plant.get("Ptot");
  ASSERT_GT(load, 400e3);
  ASSERT_LT(load, 0.95 * 2 * 475e3);  // the two remaining gensets can carry it
  ship.plant.set("genset_trip[1]", 1.0);
  double f_min = 60.0;
  for (int k = 0; k < 12000; ++k) {
    ship.step();
    f_min = std::min(f_min, ship.plant.get("bus_frequency"));
  }
  EXPECT_EQ(ship.plant.get("blackout"), 0.0);
  EXPECT_EQ(ship.plant.get("online_count"), 2.0);
  EXPECT_EQ(ship.plant.get("P1"), 0.0);
  // The dip of losing a third of the generation: bounded by the linear estimate for d = load / 3 on the remaining
  // rating, with a 50 % margin for the governor rate limit; and the frequency comes back.
  const double d = (load / 3.0) / (2 * 475e3);
  const double linear_dip_hz = -60.0 * analytic_nadir_pu(1.5, 1.0, 0.04, d);
  EXPECT_LT(60.0 - f_min, 1.5 * linear_dip_hz);
  EXPECT_GT(60.0 - f_min, 0.5 * linear_dip_hz);
  EXPECT_NEAR(ship.plant.get("bus_frequency"), 60.0, 0.02);
  EXPECT_NEAR(ship.plant.get("P2") + ship.plant.get("P3"), ship.plant.get("Ptot"), 1e-6);
}

TEST(PowerPlant, AllGensetsTrippedIsABlackout) {
  Harness plant("PowerPlant");
  plant.initialize();
  plant.set("genset_trip[1]", 1.0);
  plant.set("genset_trip[2]", 1.0);
  plant.step(0.01);
  EXPECT_EQ(plant.get("blackout"), 1.0);
  EXPECT_EQ(plant.get("power_limit_factor"), 0.0);
  EXPECT_EQ(plant.get("bus_frequency"), 0.0);
}

}  // namespace
