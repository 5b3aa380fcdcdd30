#include "marops/core/continuous_component.hpp"

#include <vector>

#include "marops/core/error.hpp"

namespace marops {

ContinuousComponent::ContinuousComponent(std::string type_name, std::string description,
                                         IntegratorOptions::Method default_method)
    : NativeComponent(std::move(type_name), std::move(description)) {
  options_.method = default_method;
}

void ContinuousComponent::on_setup(const SetupContext& context) {
  if (context.integrator_overridden) {
    options_ = context.integrator;
  } else {
    options_.relative_tolerance = context.tolerance;
    options_.absolute_tolerance = context.tolerance * 1e-2;
  }
  setup_model(context);
}

void ContinuousComponent::on_initialize() {
  initialize_model();
  const std::size_t n = state_size();
  std::vector<double> x0(n, 0.0);
  initial_state(x0.data());
  OdeSystem& ode = *this;
  integrator_ = std::make_unique<CvodeIntegrator>(instance_name(), n, options_, ode);
  const double t0 = to_seconds(context().start_time);
  integrator_->reset(t0, x0.data());
  update_outputs(t0, integrator_->state());
}

void ContinuousComponent::on_step(time_ns t, time_ns dt) {
  before_step(t, dt);
  const double t_end = to_seconds(t + dt);
  integrator_->advance_to(t_end);
  update_outputs(t_end, integrator_->state());
}

const double* ContinuousComponent::state() const {
  if (!integrator_) throw_usage(instance_name() + ": state() before initialize()");
  return integrator_->state();
}

void ContinuousComponent::set_state(const double* x) {
  if (!integrator_) throw_usage(instance_name() + ": set_state() before initialize()");
  double* y = integrator_->mutable_state();
  for (std::size_t i = 0; i < integrator_->size(); ++i) y[i] = x[i];
  integrator_->reinitialize();
}

IntegratorStatistics ContinuousComponent::integrator_statistics() const {
  return integrator_ ? integrator_->statistics() : IntegratorStatistics{};
}

std::vector<std::pair<std::string, double>> ContinuousComponent::statistics() const {
  const auto s = integrator_statistics();
  return {{"steps", double(s.steps)},
          {"rhs_evaluations", double(s.rhs_evaluations)},
          {"jacobian_evaluations", double(s.jacobian_evaluations)},
          {"error_test_failures", double(s.error_test_failures)},
          {"nonlinear_convergence_failures", double(s.nonlinear_convergence_failures)},
          {"last_step_s", s.last_step_s},
          {"last_order", double(s.last_order)}};
}

ComponentState ContinuousComponent::save_state() const {
  ComponentState s = NativeComponent::save_state();
  if (integrator_) {
    s.reals.push_back(integrator_->time());
    for (std::size_t i = 0; i < integrator_->size(); ++i) s.reals.push_back(integrator_->state()[i]);
  }
  return s;
}

void ContinuousComponent::restore_state(const ComponentState& s) {
  NativeComponent::restore_state(s);
  if (!integrator_) return;
  // The continuous state is the last size()+1 reals.
  const std::size_t n = integrator_->size();
  if (s.reals.size() < n + 1) throw_usage(instance_name() + ": restore_state without continuous state");
  const std::size_t base = s.reals.size() - n - 1;
  double* y = integrator_->mutable_state();
  for (std::size_t i = 0; i < n; ++i) y[i] = s.reals[base + 1 + i];
  integrator_->reset(s.reals[base], y);
}

}  // namespace marops
