// The full ship chain of scenarios/gunnerus_dp.json (vessel in 6 DOF with 100 wave components, observer, DP
// controller, waypoints, allocator, three thrusters with drives, power plant: 12 components at 0.01 s) run unpaced on
// one thread. Figures: real-time factor (simulated seconds per wall second, counter "rtf") and base steps per second.
#include <string>

#include <benchmark/benchmark.h>

#include "marops/config/scenario.hpp"
#include "marops/models/register.hpp"

namespace {

void run_gunnerus_dp(benchmark::State& state, double duration_s) {
  const std::string path = std::string(MAROPS_SOURCE_DIR) + "/scenarios/gunnerus_dp.json";
  double simulated_s = 0.0;
  std::int64_t steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    marops::ScenarioOverrides overrides;
    overrides.duration_s = duration_s;
    marops::Scenario scenario = marops::load_scenario(path, marops::models::builtin_registry(), overrides);
    scenario.execution->initialize();
    state.ResumeTiming();
    scenario.execution->run_until(scenario.start_time + scenario.duration);
    state.PauseTiming();
    simulated_s += marops::to_seconds(scenario.execution->time() - scenario.start_time);
    steps += scenario.execution->step_count();
    scenario.execution->terminate();
    state.ResumeTiming();
  }
  state.counters["rtf"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["component_steps_per_s"] =
      benchmark::Counter(12.0 * static_cast<double>(steps), benchmark::Counter::kIsRate);
}

// The scenario as written: DP enabled at 50 s, slight sea (Hs 0.5 m, Tp 10 s).
void BM_GunnerusDp600s(benchmark::State& state) { run_gunnerus_dp(state, 600.0); }
BENCHMARK(BM_GunnerusDp600s)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
