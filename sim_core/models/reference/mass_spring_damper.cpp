#include "marops/models/reference/mass_spring_damper.hpp"

namespace marops::models {

MassSpringDamper::MassSpringDamper()
    : ContinuousComponent("MassSpringDamper", "m x'' + c x' + k x = force", IntegratorOptions::Method::adams) {
  parameter("m", &mass_kg_, 1.0, "kg", "mass").min(1e-12);
  parameter("k", &stiffness_n_per_m_, 1.0, "N/m", "spring stiffness").min(0.0);
  parameter("c", &damping_ns_per_m_, 0.0, "N.s/m", "damping coefficient").min(0.0);
  parameter("x0", &x0_m_, 0.0, "m", "initial position");
  parameter("v0", &v0_m_per_s_, 0.0, "m/s", "initial velocity");
  real("force", &force_n_, Causality::input, "N", "external force (bounded: far beyond any use, far from overflow)")
      .range(-1.0e9, 1.0e9);
  real("x", &x_m_, Causality::output, "m", "position");
  real("v", &v_m_per_s_, Causality::output, "m/s", "velocity");
  real("a", &a_m_per_s2_, Causality::output, "m/s2", "acceleration").depends_on({"force"});
}

void MassSpringDamper::initial_state(double* x) {
  x[0] = x0_m_;
  x[1] = v0_m_per_s_;
}

void MassSpringDamper::derivatives(double, const double* x, double* xdot) {
  xdot[0] = x[1];
  xdot[1] = (force_n_ - damping_ns_per_m_ * x[1] - stiffness_n_per_m_ * x[0]) / mass_kg_;
}

void MassSpringDamper::update_outputs(double, const double* x) {
  x_m_ = x[0];
  v_m_per_s_ = x[1];
  a_m_per_s2_ = (force_n_ - damping_ns_per_m_ * x[1] - stiffness_n_per_m_ * x[0]) / mass_kg_;
}

}  // namespace marops::models
