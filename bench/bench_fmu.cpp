// Per-step overhead of an imported FMU (figures, never pass/fail): the trivial Counter FMU of tests/fmi (x' = k
// sin(x) + u, forward Euler) driven as a connected component is, 10^6 times: set its input, doStep, get its output.
// In process, and isolated in the host process over shared memory. The "Time" column is microseconds per step.
//   bench_fmu [--benchmark_filter=Isolated]
// MAROPS_BENCH_FMU overrides the FMU (an FMU with a Real input "u" and a Real output "x"); MAROPS_BENCH_FMU_STEPS
// the number of steps (default 1000000).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include "marops/core/error.hpp"
#include "marops/fmi/fmu.hpp"

namespace {

std::string fmu_path() {
  const char* env = std::getenv("MAROPS_BENCH_FMU");
  return env && *env ? env : MAROPS_BENCH_FMU_DEFAULT;
}

void StepFmu(benchmark::State& state, marops::fmi::Isolation isolation) {
  using namespace marops;
  fmi::ImportOptions options;
  options.isolation = isolation;
  options.cache_directory = (std::filesystem::temp_directory_path() / "marops-bench-fmu").string();
  if (!std::getenv("MAROPS_FMU_HOST")) options.host_executable = MAROPS_BENCH_FMU_HOST;
  std::unique_ptr<Component> fmu;
  try {
    fmu = fmi::import_fmu(fmu_path(), options);
  } catch (const Error& e) {
    state.SkipWithError(e.what());
    return;
  }
  SetupContext context;
  context.instance_name = "counter";
  fmu->setup(context);
  fmu->initialize();
  const value_ref u = fmu->description().find("u")->reference;
  const value_ref x = fmu->description().find("x")->reference;
  const time_ns dt = 1'000'000;  // 1 ms
  time_ns t = 0;
  double input = 0.0, output = 0.0;
  for (auto _ : state) {
    fmu->set_real(&u, 1, &input);
    fmu->do_step(t, dt);
    fmu->get_real(&x, 1, &output);
    benchmark::DoNotOptimize(output);
    input = 1e-3 * output;
    t += dt;
  }
  fmu->terminate();
  state.counters["steps"] = static_cast<double>(state.iterations());
}

void InProcess(benchmark::State& state) { StepFmu(state, marops::fmi::Isolation::in_process); }
void Isolated(benchmark::State& state) { StepFmu(state, marops::fmi::Isolation::process); }

}  // namespace

int main(int argc, char** argv) {
  const char* env = std::getenv("MAROPS_BENCH_FMU_STEPS");
  const long long steps = env && *env ? std::atoll(env) : 1'000'000;
  benchmark::RegisterBenchmark("InProcess", InProcess)->Iterations(steps)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("Isolated", Isolated)->Iterations(steps)->Unit(benchmark::kMicrosecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
