// Save and restore: a component restored to a saved state continues exactly as it did the first time (bit-identical),
// and the full scenario is deterministic for a given seed.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "harness.hpp"
#include "marops/config/scenario.hpp"

using marops::test::Harness;

namespace {

// Steps h with inputs(k) for n steps and returns the listed outputs after each step.
std::vector<double> run(Harness& h, int first, int n, const std::function<void(Harness&, int)>& inputs,
                        const std::vector<std::string>& outputs) {
  std::vector<double> values;
  for (int k = first; k < first + n; ++k) {
    inputs(h, k);
    h.step(0.01);
    for (const auto& o : outputs) values.push_back(h.get(o));
  }
  return values;
}

void check_restore(const std::string& type, const std::function<void(Harness&, int)>& inputs,
                   const std::vector<std::string>& outputs, const std::function<void(Harness&)>& configure = {}) {
  Harness h(type);
  if (configure) configure(h);
  h.initialize();
  run(h, 0, 300, inputs, outputs);
  const marops::ComponentState saved = h.component().save_state();
  const auto first = run(h, 300, 300, inputs, outputs);
  h.component().restore_state(saved);
  const auto second = run(h, 300, 300, inputs, outputs);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) ASSERT_EQ(first[i], second[i]) << type << " value " << i;
}

TEST(ShipState, ObserverRestoresExactly) {
  check_restore("NonlinearPassiveObserver", [](Harness& h, int k) {
    h.set("sensor.northPosition", 3.0 + 0.4 * std::sin(0.9 * 0.01 * k));
    h.set("sensor.headingAngle", 0.2);
    h.set("force.surge", 1e4);
  }, {"est.north", "est.surge.vel", "est.bias.north"});
}

TEST(ShipState, ControllerRestoresExactly) {
  check_restore("DPController", [](Harness& h, int k) {
    h.set("enable", 1.0);
    h.set("sensor.northPosition", 2.0 - 0.001 * k);
    h.set("ref.psi", 0.1);
  }, {"cmd.force.x", "cmd.force.psi", "desired.north"});
}

TEST(ShipState, PowerPlantRestoresExactlyIncludingTrips) {
  check_restore("PowerPlant", [](Harness& h, int k) {
    h.set("hotel_load", 100e3 + 200.0 * k);
    if (k == 350) h.set("genset_trip[2]", 1.0);
  }, {"bus_frequency", "P1", "P2", "online_count"},
  [](Harness& h) { h.set("genset_count", 3); });
}

TEST(ShipState, AllocatorAndDriveRestoreExactly) {
  check_restore("Allocator", [](Harness& h, int k) {
    h.set("enable", 1.0);
    h.set("desiredGenForce.east", 3e4 * std::sin(0.003 * k));
    h.set("desiredGenForce.north", 1e4);
  }, {"azimuth0.angle", "azimuth1.force", "tunnel.force"});
  check_restore("ThrusterDrive", [](Harness& h, int k) { h.set("ThrustCom", 50.0 * k); }, {"Shaft.f"});
}

}  // namespace
