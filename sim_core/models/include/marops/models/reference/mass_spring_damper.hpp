#pragma once
// MassSpringDamper: m x'' + c x' + k x = force. The reference problem for the integrator and the master.
// Parameters m (kg, > 0), k (N/m, >= 0), c (N s/m, >= 0), x0 (m), v0 (m/s); input force (N); outputs x (m), v (m/s),
// a (m/s^2, depends on force without delay). Default method: Adams (non-stiff).
#include "marops/core/continuous_component.hpp"

namespace marops::models {

class MassSpringDamper : public ContinuousComponent {
 public:
  MassSpringDamper();

 protected:
  std::size_t state_size() const override { return 2; }
  void initial_state(double* x) override;
  void derivatives(double t, const double* x, double* xdot) override;
  void update_outputs(double t, const double* x) override;

 private:
  // Parameters: each one's name, default, unit and range stand in its declaration row in mass_spring_damper.cpp.
  double mass_kg_;
  double stiffness_n_per_m_;
  double damping_ns_per_m_;
  double x0_m_;
  double v0_m_per_s_;
  double force_n_ = 0.0;
  double x_m_ = 0.0;
  double v_m_per_s_ = 0.0;
  double a_m_per_s2_ = 0.0;
};

}  // namespace marops::models
