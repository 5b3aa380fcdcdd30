#pragma once
// Base for models given by ODEs. A model writes
//   state_size()                      number of continuous states
//   initial_state(x)                  at initialize(), after parameters are set
//   derivatives(t, x, xdot)           the right-hand side; inputs are constant over a macro step
//   update_outputs(t, x)              outputs from state (and inputs) at t
// and optionally before_step(t, dt) for discrete updates at the start of a macro step.
// The base owns one CvodeIntegrator, integrates to the end of each macro step, and exposes its statistics. The
// integrator's time and state are a declared state of their own, "continuous_state" (t, x[0..n-1]; empty before
// initialize); a restore restarts the integrator from them.
// The default method is chosen by the model (Adams for non-stiff, BDF for stiff); a scenario may override it and the
// tolerances per instance ("integrator": {...}).
#include <memory>

#include "marops/core/cvode_integrator.hpp"
#include "marops/core/native_component.hpp"

namespace marops {

class ContinuousComponent : public NativeComponent, private OdeSystem {
 public:
  SolverStatistics statistics() const override;  // the integrator's (CvodeIntegrator::statistics); empty before initialize

 protected:
  ContinuousComponent(std::string type_name, std::string description, IntegratorOptions::Method default_method);

  virtual std::size_t state_size() const = 0;
  virtual void initial_state(double* x) = 0;
  void derivatives(double t, const double* x, double* xdot) override = 0;
  virtual void update_outputs(double t, const double* x) = 0;
  virtual void before_step(time_ns /*t*/, time_ns /*dt*/) {}
  // In place of NativeComponent's on_setup / on_initialize: setup_model sees the context; initialize_model runs after
  // parameters were set and checked, before initial_state() is asked for.
  virtual void setup_model(const SetupContext& /*context*/) {}
  virtual void initialize_model() {}

  // Current continuous state (valid after initialize). The declarations state(name, member, ...) stay visible.
  const double* state() const;
  using NativeComponent::state;
  // Change the state between steps (e.g. a reset input); the integrator restarts from it.
  void set_state(const double* x);

 private:
  void on_setup(const SetupContext& context) final;
  void on_initialize() final;
  void on_step(time_ns t, time_ns dt) final;
  IntegratorOptions options_;
  std::unique_ptr<CvodeIntegrator> integrator_;
};

}  // namespace marops
