#include "marops/core/continuous_component.hpp"

#include <vector>

#include "marops/core/error.hpp"

namespace marops {

ContinuousComponent::ContinuousComponent(std::string type_name, std::string description,
                                         IntegratorOptions::Method default_method)
    : NativeComponent(std::move(type_name), std::move(description)) {
  options_.method = default_method;
  state_members_.add(DeclaredState::Member{
      "continuous_state", StateKind::real, [this] { return integrator_ ? integrator_->size() + 1 : 0; },
      [this](ComponentState& s) {
        if (!integrator_) return;
        s.reals.push_back(integrator_->time());
        for (std::size_t i = 0; i < integrator_->size(); ++i) s.reals.push_back(integrator_->state()[i]);
      },
      [this](const ComponentState& s, std::size_t offset) {
        if (!integrator_) return;
        double* y = integrator_->mutable_state();
        for (std::size_t i = 0; i < integrator_->size(); ++i) y[i] = s.reals[offset + 1 + i];
        integrator_->reset(s.reals[offset], y);
      }});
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

SolverStatistics ContinuousComponent::statistics() const {
  return integrator_ ? integrator_->statistics() : SolverStatistics{};
}

}  // namespace marops
