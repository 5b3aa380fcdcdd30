// The full DP chain of scenarios/gunnerus_dp.json with the 6-DOF VesselModel: calm-water return from an offset and
// station keeping in the seed's moderate sea.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "marops/config/scenario.hpp"
#include "marops/models/register.hpp"

namespace {
constexpr double deg = 3.14159265358979323846 / 180.0;

struct DpRun {
  marops::Scenario scenario;
  marops::VariableHandle north, east, yaw;
  static bool available() { return marops::models::builtin_registry().contains("VesselModel"); }
  explicit DpRun(const marops::ScenarioOverrides& overrides)
      : scenario(marops::load_scenario(std::string(MAROPS_SOURCE_DIR) + "/scenarios/gunnerus_dp.json",
                                       marops::models::builtin_registry(), overrides)) {
    auto& system = scenario.execution->system();
    north = system.resolve("vesselModel.cgShipMotion.ned.north");
    east = system.resolve("vesselModel.cgShipMotion.ned.east");
    yaw = system.resolve("vesselModel.cgShipMotion.angularDisplacement.yaw");
    scenario.execution->initialize();
  }
  marops::Execution& execution() { return *scenario.execution; }
  double get(const marops::VariableHandle& h) const { return scenario.execution->get_real(h); }
  double get(const std::string& name) const {
    return scenario.execution->get_real(scenario.execution->system().resolve(name));
  }
};

marops::ScenarioOverrides dp_on_from_start(double duration_s) {
  marops::ScenarioOverrides o;
  o.duration_s = duration_s;
  o.sets = {{"dpController.enable", "true"}, {"allocator.enable", "true"}};
  return o;
}

TEST(DpWithVessel, ReturnsFromATenMetreOffsetInCalmWater) {
  if (!DpRun::available()) GTEST_SKIP() << "the vessel area is not built";
  auto o = dp_on_from_start(150.0);
  for (const char* calm : {"vesselModel.wave_spectrum", "vesselModel.wave_height", "vesselModel.global_cur_vel",
                           "vesselModel.input_global_wind_vel"}) {
    o.sets.emplace_back(calm, "0");
  }
  o.sets.emplace_back("vesselModel.initial_north_position", "8");
  o.sets.emplace_back("vesselModel.initial_east_position", "-6");  // 10 m from the set-point at the origin
  DpRun run(o);
  double max_heading_error = 0.0;
  const marops::time_ns stop = marops::from_seconds(150.0);
  while (run.execution().time() < stop) {
    run.execution().step();
    max_heading_error = std::max(max_heading_error, std::fabs(run.get(run.yaw)));
  }
  const double distance = std::hypot(run.get(run.north), run.get(run.east));
  std::printf("calm water: distance after 150 s %.3f m, max heading error %.4f deg\n", distance,
              max_heading_error / deg);
  // The reference model (w_r = 0.1 rad/s, zeta 1) has covered 1 - e^-15 (1 + 15 + 112.5) of the way by 150 s;
  // the requirement is 1 m.
  EXPECT_LT(distance, 1.0);
  EXPECT_LT(max_heading_error, 1.0 * deg);
  EXPECT_FALSE(run.execution().failed());
}

TEST(DpWithVessel, HoldsStationInTheModerateSea) {
  if (!DpRun::available()) GTEST_SKIP() << "the vessel area is not built";
  // The seed's Table 2 moderate condition: Hs 1.25 m, Tp 10 s, current 0.2 m/s, wind 3 m/s (directions of the scenario).
  auto o = dp_on_from_start(400.0);
  o.sets.emplace_back("vesselModel.wave_height", "1.25");
  o.sets.emplace_back("vesselModel.global_cur_vel", "0.2");
  o.sets.emplace_back("vesselModel.input_global_wind_vel", "3");
  DpRun run(o);
  double max_radius = 0.0, max_heading_error = 0.0, sum_r2 = 0.0;
  long samples = 0;
  const marops::time_ns settle = marops::from_seconds(150.0), stop = marops::from_seconds(400.0);
  while (run.execution().time() < stop) {
    run.execution().step();
    if (run.execution().time() >= settle) {
      const double r = std::hypot(run.get(run.north), run.get(run.east));
      max_radius = std::max(max_radius, r);
      max_heading_error = std::max(max_heading_error, std::fabs(run.get(run.yaw)));
      sum_r2 += r * r;
      ++samples;
    }
  }
  const double rms = std::sqrt(sum_r2 / static_cast<double>(samples));
  std::printf("moderate sea (150-400 s): max radius %.3f m, rms radius %.3f m, max heading error %.3f deg, "
              "P_tot %.0f W\n", max_radius, rms, max_heading_error / deg, run.get("powerPlant.Ptot"));
  // Measured with seed 2019 (docs/models/dp.md): max radius 1.06 m, rms 0.39 m, heading within 1.5 deg over
  // 150-400 s (the first 150 s are the integral action taking up the ~25 kN mean load). The bounds are about 3x and
  // 2x the measurement, leaving room for another wave realisation; they fail if the mean loads are not compensated
  // (the current alone drifts the free vessel at ~0.2 m/s, 50 m over the window).
  EXPECT_LT(max_radius, 3.0);
  EXPECT_LT(max_heading_error, 3.0 * deg);
  EXPECT_EQ(run.get("powerPlant.blackout"), 0.0);
  EXPECT_FALSE(run.execution().failed());
}

}  // namespace
