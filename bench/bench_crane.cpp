// Crane figures: unpaced real-time factor of scenarios/gunnerus_crane.json (vessel, DP chain, thrusters, power plant,
// crane with payload and compensation; the crane slewing at 0.5 deg/s) and of the crane alone on a fixed base, with the
// crane's CVODE statistics per macro step. Figures only, never pass/fail (target: gunnerus_crane >= 200x real time).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "marops/config/scenario.hpp"
#include "marops/models/register.hpp"

namespace {

void run_scenario(benchmark::State& state, const std::string& relative_path) {
  const std::string path = std::string(MAROPS_SOURCE_DIR) + "/" + relative_path;
  if (!std::filesystem::exists(path)) {
    state.SkipWithError((relative_path + " not found").c_str());
    return;
  }
  marops::ScenarioOverrides overrides;
  overrides.sets.emplace_back("crane.craneSetPoint1[1]", "0.0087");
  auto scenario = marops::load_scenario(path, marops::models::builtin_registry(), overrides);
  auto& execution = *scenario.execution;
  execution.initialize();
  const marops::System& system = execution.system();
  const std::size_t crane = system.instance_index("crane");
  const double step_s = marops::to_seconds(execution.base_step());
  // Warm up past the start transients.
  for (int i = 0; i < 500; ++i) execution.step();
  const auto before = system.component(crane).statistics();
  for (auto _ : state) execution.step();
  const auto after = system.component(crane).statistics();
  const double macro_steps = static_cast<double>(state.iterations());
  state.counters["real_time_factor"] = benchmark::Counter(macro_steps * step_s, benchmark::Counter::kIsRate);
  for (std::size_t i = 0; i < after.size(); ++i) {
    const auto& [name, value] = after[i];
    if (name == "steps" || name == "rhs_evaluations" || name == "error_test_failures") {
      state.counters["crane_" + name + "_per_macro"] = (value - before[i].second) / macro_steps;
    }
    if (name == "last_step_s" || name == "last_order") state.counters["crane_" + name] = value;
  }
}

void GunnerusCraneScenario(benchmark::State& state) { run_scenario(state, "scenarios/gunnerus_crane.json"); }
BENCHMARK(GunnerusCraneScenario)->Unit(benchmark::kMicrosecond)->MinTime(3.0);

void CraneAloneFixedBase(benchmark::State& state) { run_scenario(state, "scenarios/examples/crane_slew.json"); }
BENCHMARK(CraneAloneFixedBase)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

void CraneWithAhcPrescribedHeave(benchmark::State& state) {
  run_scenario(state, "scenarios/examples/crane_heave_compensation.json");
}
BENCHMARK(CraneWithAhcPrescribedHeave)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
