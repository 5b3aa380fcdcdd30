// Every component of the ship chain rejects bad parameters at initialize, naming the parameter.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "harness.hpp"

using marops::test::Harness;

namespace {

struct BadParameter {
  const char* type;
  const char* parameter;
  double value;
};

class RejectsBadParameter : public ::testing::TestWithParam<BadParameter> {};

TEST_P(RejectsBadParameter, NamesTheParameter) {
  const BadParameter& p = GetParam();
  Harness h(p.type, "ship_part");
  h.set(p.parameter, p.value);
  try {
    h.initialize();
    FAIL() << p.type << "." << p.parameter << " = " << p.value << " was accepted";
  } catch (const marops::Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(e.category(), marops::ErrorCategory::config);
    EXPECT_NE(message.find(std::string("'") + p.parameter + "'"), std::string::npos) << message;
    EXPECT_NE(message.find("ship_part"), std::string::npos) << message;
  }
}

const double nan = std::numeric_limits<double>::quiet_NaN();

INSTANTIATE_TEST_SUITE_P(
    ShipChain, RejectsBadParameter,
    ::testing::Values(BadParameter{"PMAzimuth", "input_prop_diam", -1.9}, BadParameter{"PMAzimuth", "max_thrust", nan},
                      BadParameter{"PMAzimuth", "water_density", 0.0},
                      BadParameter{"TunnelThruster", "input_prop_diam", 0.0},
                      BadParameter{"TunnelThruster", "input_max_pitch", -1.0},
                      BadParameter{"ThrusterDrive", "time_constant", -1.0},
                      BadParameter{"ThrusterDrive", "efficiency", 1.5},
                      BadParameter{"ThrusterDrive", "prop_diam", nan},
                      BadParameter{"ThrusterDrive", "initial_shaft_speed", 1e3},
                      BadParameter{"PowerPlant", "genset_count", 0}, BadParameter{"PowerPlant", "genset_rating", -475e3},
                      BadParameter{"PowerPlant", "inertia_constant", nan},
                      BadParameter{"PowerPlant", "underfrequency_trip", 59.0},
                      BadParameter{"NonlinearPassiveObserver", "mass", -574128.0},
                      BadParameter{"NonlinearPassiveObserver", "damping.sway", nan},
                      BadParameter{"NonlinearPassiveObserver", "notch_damping", 0.05},
                      BadParameter{"DPController", "autopilot.surge.kp", -1.0},
                      BadParameter{"DPController", "autopilot.heading.kd", nan},
                      BadParameter{"DPController", "ref.natural_frequency", 0.0},
                      BadParameter{"WaypointProvider", "acceptance_radius", -1.0},
                      BadParameter{"WaypointProvider", "mode", 1},  // mode 1 with no waypoints
                      BadParameter{"Allocator", "azimuth0.max_force", -75e3},
                      BadParameter{"Allocator", "max_azimuth_rate", nan},
                      BadParameter{"Allocator", "tunnel_weight", 0.0}));

}  // namespace
