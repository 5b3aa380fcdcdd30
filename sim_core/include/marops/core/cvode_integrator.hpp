#pragma once
// The one CVODE integrator of the project. It owns the SUNDIALS context, the state vector and (for BDF) a dense matrix
// with a dense linear solver (Newton iteration, difference-quotient Jacobian). Adams uses functional (fixed-point)
// iteration. advance_to() integrates to an exact stop time with CV_NORMAL and CVodeSetStopTime, so each macro step ends
// exactly where the master expects. A CVODE failure becomes Error(solver) naming the component, the time and the flag.
// Exceptions thrown by the right-hand side are caught inside the callback, CVODE is told to stop, and the exception is
// rethrown from advance_to().
#include <cstddef>
#include <exception>
#include <memory>
#include <string>

#include "marops/core/component.hpp"

namespace marops {

// The ODE x' = f(t, x) a continuous component provides.
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual void derivatives(double t, const double* x, double* xdot) = 0;
};

class CvodeIntegrator {
 public:
  // name: the component instance name, used in error messages.
  CvodeIntegrator(std::string name, std::size_t state_size, const IntegratorOptions& options, OdeSystem& system);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // (Re)starts at t0 with state x0 (state_size values).
  void reset(double t0, const double* x0);
  // Integrates from the current time to t_end exactly. Does not allocate.
  void advance_to(double t_end);

  const double* state() const;
  double* mutable_state();  // after changing it, call reinitialize()
  void reinitialize();      // restart from the current (modified) state at the current time
  double time() const { return t_; }
  std::size_t size() const { return size_; }
  // CVODE's counters since the start: steps, rhs_evaluations, linear_solver_setups, error_test_failures,
  // nonlinear_iterations, nonlinear_convergence_failures, jacobian_evaluations (0 for Adams), then last_step_s and
  // last_order. Allocates: for summaries, not for the step path.
  SolverStatistics statistics() const;
  const IntegratorOptions& options() const { return options_; }

  struct Impl;  // SUNDIALS objects; defined in the .cpp

 private:
  std::unique_ptr<Impl> impl_;
  std::string name_;
  std::size_t size_;
  IntegratorOptions options_;
  OdeSystem& system_;
  double t_ = 0.0;
};

}  // namespace marops
