// Core figures: master overhead per component-step with 100 trivial components (Jacobi stepping + batched transfer
// through a chain of connections), and CVODE mass-spring-damper macro steps per second (Adams and BDF).
#include <benchmark/benchmark.h>

#include <memory>

#include "marops/core/execution.hpp"
#include "marops/core/native_component.hpp"
#include "marops/models/reference/mass_spring_damper.hpp"

namespace {

class Trivial : public marops::NativeComponent {
 public:
  Trivial() : NativeComponent("Trivial") {
    real("u", &u_, marops::Causality::input, "", "input");
    real("y", &y_, marops::Causality::output, "", "output");
  }

 protected:
  void on_step(marops::time_ns, marops::time_ns) override { y_ = u_ + 1.0; }

 private:
  double u_ = 0.0, y_ = 0.0;
};

void MasterOverhead100Components(benchmark::State& state) {
  using namespace marops;
  const int n = 100;
  auto system = std::make_unique<System>();
  for (int i = 0; i < n; ++i) {
    auto c = std::make_unique<Trivial>();
    SetupContext ctx;
    ctx.instance_name = "c" + std::to_string(i);
    c->setup(ctx);
    system->add_component(ctx.instance_name, std::move(c));
  }
  for (int i = 1; i < n; ++i) {
    system->connect({"c" + std::to_string(i - 1) + ".y", "c" + std::to_string(i) + ".u", 1.0, 0.0, ""});
  }
  Execution e(std::move(system), from_seconds(0.01));
  e.initialize();
  for (auto _ : state) e.step();
  state.counters["ns_per_component_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["component_steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * n, benchmark::Counter::kIsRate);
}
BENCHMARK(MasterOverhead100Components);

void CvodeMassSpringDamper(benchmark::State& state) {
  using namespace marops;
  models::MassSpringDamper msd;
  SetupContext ctx;
  ctx.instance_name = "msd";
  ctx.integrator_overridden = true;
  ctx.integrator.method = state.range(0) == 0 ? IntegratorOptions::Method::adams : IntegratorOptions::Method::bdf;
  ctx.integrator.relative_tolerance = 1e-8;
  ctx.integrator.absolute_tolerance = 1e-10;
  msd.setup(ctx);
  const value_ref x0 = msd.description().find("x0")->reference;
  const double one = 1.0;
  msd.set_real(&x0, 1, &one);
  msd.initialize();
  const time_ns dt = from_seconds(0.01);
  time_ns t = 0;
  for (auto _ : state) {
    msd.do_step(t, dt);
    t += dt;
  }
  state.SetLabel(state.range(0) == 0 ? "adams" : "bdf");
  state.counters["macro_steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cvode_steps_per_macro"] =
      static_cast<double>(marops::statistic(msd.statistics(), "steps")) / static_cast<double>(state.iterations());
}
BENCHMARK(CvodeMassSpringDamper)->Arg(0)->Arg(1);

}  // namespace

BENCHMARK_MAIN();
