#pragma once
// Small components for the core tests (in the spirit of libcosim's mock slaves).
#include <cmath>
#include <memory>
#include <stdexcept>

#include "marops/core/continuous_component.hpp"
#include "marops/core/native_component.hpp"

namespace marops::testing {

// y = gain * u, sampled at the start of each step (a one-step "sample and hold"); counts its steps.
class Gain : public NativeComponent {
 public:
  Gain() : NativeComponent("Gain", "y = gain * u") {
    parameter("gain", &gain, 1.0, "", "gain");
    real("u", &u, Causality::input, "", "input");
    real("y", &y, Causality::output, "", "output");
    integer("steps", &steps, Causality::output, "steps taken");
    boolean("flag", &flag, Causality::input, "boolean input");
    integer("count_in", &count_in, Causality::input, "integer input");
    string("label", &label, Causality::parameter, "a string");
  }
  double gain, u = 0.0, y = 0.0;
  std::int64_t steps = 0, count_in = 0;
  bool flag = false;
  std::string label;
  time_ns last_dt = 0;

 protected:
  void on_step(time_ns, time_ns dt) override {
    y = gain * u;
    ++steps;
    last_dt = dt;
  }
};

// Outputs the simulation time at the end of its step; optional direct feedthrough declaration.
class Clock : public NativeComponent {
 public:
  explicit Clock(bool feedthrough = false) : NativeComponent("Clock", "t") {
    real("t", &t, Causality::output, "s", "time at the end of the step");
    real("u", &u, Causality::input, "", "an input");
    auto b = real("y", &y, Causality::output, "", "y = u");
    if (feedthrough) b.depends_on({"u"});
  }
  double t = 0.0, u = 0.0, y = 0.0;

 protected:
  void on_step(time_ns t0, time_ns dt) override {
    t = to_seconds(t0 + dt);
    y = u;
  }
};

// x' = rate; throws from derivatives after t_fail, or returns NaN to provoke a CVODE failure.
class Faulty : public ContinuousComponent {
 public:
  explicit Faulty(bool throw_instead) : ContinuousComponent("Faulty", "fails at t_fail", IntegratorOptions::Method::bdf),
                                        throw_(throw_instead) {
    real("t_fail", &t_fail, Causality::parameter, "s", "failure time");
    real("x", &x_out, Causality::output, "", "state");
  }
  double t_fail = 0.5, x_out = 0.0;

 protected:
  std::size_t state_size() const override { return 1; }
  void initial_state(double* x) override { x[0] = 0.0; }
  void derivatives(double t, const double*, double* xdot) override {
    if (t > t_fail) {
      if (throw_) throw std::runtime_error("model blew up");
      xdot[0] = std::nan("");
      return;
    }
    xdot[0] = 1.0;
  }
  void update_outputs(double, const double* x) override { x_out = x[0]; }

 private:
  bool throw_;
};

inline SetupContext context_for(const std::string& name, time_ns stop = 0, double tolerance = 1e-8) {
  SetupContext c;
  c.instance_name = name;
  c.stop_time = stop;
  c.tolerance = tolerance;
  return c;
}

}  // namespace marops::testing
