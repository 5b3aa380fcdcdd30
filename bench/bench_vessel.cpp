// VesselModel cost: one right-hand-side evaluation versus the number of wave components, and the vessel-alone
// real-time factor at 0.01 s steps (JONSWAP Hs 1.25 m, Tp 10 s, beam sea, current 0.2 m/s, wind 3 m/s).
// Figures only; run: ./bench_vessel (from the build folder's bench/ directory).
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "marops/models/vessel/vessel_model.hpp"

namespace {

std::unique_ptr<marops::models::VesselModel> make_vessel(int components) {
  auto m = std::make_unique<marops::models::VesselModel>();
  marops::SetupContext c;
  c.instance_name = "vesselModel";
  c.seed = 1;
  c.tolerance = 1e-6;
  m->setup(c);
  auto set = [&](const std::string& name, double v) {
    const auto* d = m->description().find(name);
    if (d->type == marops::VariableType::integer) {
      const std::int64_t i = static_cast<std::int64_t>(v);
      m->set_integer(&d->reference, 1, &i);
    } else {
      m->set_real(&d->reference, 1, &v);
    }
  };
  set("wave_components", components > 0 ? components : 1);
  set("wave_spectrum", components > 0 ? 1 : 0);
  set("wave_height", 1.25);
  set("peak_period", 10.0);
  set("wave_direction", 1.5707963267948966);
  set("global_cur_vel", 0.2);
  set("input_global_wind_vel", 3.0);
  m->initialize();
  return m;
}

void BM_VesselRhs(benchmark::State& state) {
  auto m = make_vessel(static_cast<int>(state.range(0)));
  double x[12] = {1.0, 2.0, 0.01, 0.01, 0.005, 0.3, 0.5, 0.1, 0.0, 0.01, 0.0, 0.001};
  double xdot[12];
  double t = 0.0;
  for (auto _ : state) {
    m->evaluate_derivatives(t, x, xdot);
    benchmark::DoNotOptimize(xdot);
    t += 1e-3;
  }
  state.counters["components"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_VesselRhs)->Arg(0)->Arg(50)->Arg(100)->Arg(200)->Arg(400);

void BM_VesselRealTime(benchmark::State& state) {
  const marops::time_ns dt = 10'000'000;  // 0.01 s
  const long steps = 6000;                // 60 s of simulated time per iteration
  double simulated = 0.0;
  long rhs = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto m = make_vessel(static_cast<int>(state.range(0)));
    state.ResumeTiming();
    marops::time_ns t = 0;
    for (long i = 0; i < steps; ++i, t += dt) m->do_step(t, dt);
    simulated += 60.0;
    rhs += marops::statistic(m->statistics(), "rhs_evaluations");
  }
  // rtf: simulated seconds per wall-clock second.
  state.counters["rtf"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["rhs_per_step"] = static_cast<double>(rhs) / (static_cast<double>(state.iterations()) * steps);
}
BENCHMARK(BM_VesselRealTime)->Arg(100)->Arg(400)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
