#include "marops/core/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "marops/core/error.hpp"
#include "marops/core/serial_vector_ops.hpp"

namespace marops {

struct CvodeIntegrator::Impl {
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  void* memory = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver linear_solver = nullptr;
  SUNNonlinearSolver nonlinear_solver = nullptr;
  OdeSystem* system = nullptr;
  std::exception_ptr pending;  // exception thrown by the right-hand side
  char last_message[512] = {0};

  ~Impl() {
    if (memory) CVodeFree(&memory);
    if (linear_solver) SUNLinSolFree(linear_solver);
    if (nonlinear_solver) SUNNonlinSolFree(nonlinear_solver);
    if (matrix) SUNMatDestroy(matrix);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }
};

namespace {

int rhs(realtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* impl = static_cast<CvodeIntegrator::Impl*>(user_data);
  try {
    impl->system->derivatives(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  } catch (...) {
    impl->pending = std::current_exception();
    return -1;  // unrecoverable: CVODE stops and returns CV_RHSFUNC_FAIL
  }
  // A non-finite derivative is a recoverable failure: CVODE retries with a smaller step.
  const realtype* d = N_VGetArrayPointer(ydot);
  for (sunindextype i = 0; i < N_VGetLength(ydot); ++i) {
    if (!std::isfinite(d[i])) return 1;
  }
  return 0;
}

// Keep CVODE's own message for our error instead of letting it print to stderr.
void error_handler(int /*error_code*/, const char* /*module*/, const char* function, char* message, void* user_data) {
  auto* impl = static_cast<CvodeIntegrator::Impl*>(user_data);
  std::snprintf(impl->last_message, sizeof impl->last_message, "%s: %s", function ? function : "", message ? message : "");
}

}  // namespace

#define MAROPS_CHECK_CVODE(call)                                                             \
  do {                                                                                       \
    const int flag_ = (call);                                                                \
    if (flag_ < 0) throw Error(ErrorCategory::solver, name_ + ": " #call " failed (flag " + \
                                                          std::to_string(flag_) + ")");      \
  } while (0)

CvodeIntegrator::CvodeIntegrator(std::string name, std::size_t state_size, const IntegratorOptions& options,
                                 OdeSystem& system)
    : impl_(std::make_unique<Impl>()), name_(std::move(name)), size_(state_size), options_(options), system_(system) {
  if (state_size == 0) throw_usage(name_ + ": CvodeIntegrator needs at least one state");
  impl_->system = &system_;
  if (SUNContext_Create(nullptr, &impl_->context) != 0) throw Error(ErrorCategory::solver, name_ + ": SUNContext_Create failed");
  impl_->y = N_VNew_Serial(static_cast<sunindextype>(state_size), impl_->context);
  // Before CVodeInit: CVODE's own vectors are clones of this one and take its operations (serial_vector_ops.hpp).
  detail::use_compiled_serial_vector_ops(impl_->y);
  N_VConst(0.0, impl_->y);
  const bool bdf = options.method == IntegratorOptions::Method::bdf;
  impl_->memory = CVodeCreate(bdf ? CV_BDF : CV_ADAMS, impl_->context);
  if (!impl_->memory) throw Error(ErrorCategory::solver, name_ + ": CVodeCreate failed");
  MAROPS_CHECK_CVODE(CVodeInit(impl_->memory, rhs, 0.0, impl_->y));
  MAROPS_CHECK_CVODE(CVodeSetUserData(impl_->memory, impl_.get()));
  MAROPS_CHECK_CVODE(CVodeSetErrHandlerFn(impl_->memory, error_handler, impl_.get()));
  MAROPS_CHECK_CVODE(CVodeSStolerances(impl_->memory, options.relative_tolerance, options.absolute_tolerance));
  MAROPS_CHECK_CVODE(CVodeSetMaxNumSteps(impl_->memory, options.max_steps_per_macro));
  if (options.max_step_s > 0.0) MAROPS_CHECK_CVODE(CVodeSetMaxStep(impl_->memory, options.max_step_s));
  if (bdf) {
    // Stiff: Newton iteration with a dense direct solver and a difference-quotient Jacobian.
    impl_->matrix = SUNDenseMatrix(static_cast<sunindextype>(state_size), static_cast<sunindextype>(state_size),
                                   impl_->context);
    impl_->linear_solver = SUNLinSol_Dense(impl_->y, impl_->matrix, impl_->context);
    MAROPS_CHECK_CVODE(CVodeSetLinearSolver(impl_->memory, impl_->linear_solver, impl_->matrix));
  } else {
    // Non-stiff: Adams with fixed-point iteration, no linear solver needed.
    impl_->nonlinear_solver = SUNNonlinSol_FixedPoint(impl_->y, 0, impl_->context);
    MAROPS_CHECK_CVODE(CVodeSetNonlinearSolver(impl_->memory, impl_->nonlinear_solver));
  }
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::reset(double t0, const double* x0) {
  if (x0 != N_VGetArrayPointer(impl_->y)) std::memcpy(N_VGetArrayPointer(impl_->y), x0, size_ * sizeof(double));
  t_ = t0;
  reinitialize();
}

void CvodeIntegrator::reinitialize() { MAROPS_CHECK_CVODE(CVodeReInit(impl_->memory, t_, impl_->y)); }

void CvodeIntegrator::advance_to(double t_end) {
  if (!(t_end > t_)) return;
  MAROPS_CHECK_CVODE(CVodeSetStopTime(impl_->memory, t_end));
  realtype t_reached = t_;
  const int flag = CVode(impl_->memory, t_end, impl_->y, &t_reached, CV_NORMAL);
  if (impl_->pending) {
    auto pending = impl_->pending;
    impl_->pending = nullptr;
    std::rethrow_exception(pending);
  }
  if (flag < 0) {
    char* flag_name = CVodeGetReturnFlagName(flag);
    std::ostringstream m;
    m.precision(9);
    m << name_ << ": CVODE failed at t = " << t_reached << " s while stepping to " << t_end << " s: " << flag_name
      << " (flag " << flag << ")";
    std::free(flag_name);
    if (impl_->last_message[0] != '\0') m << "; " << impl_->last_message;
    throw Error(ErrorCategory::solver, m.str());
  }
  t_ = t_end;  // CV_TSTOP_RETURN: exactly t_end
}

const double* CvodeIntegrator::state() const { return N_VGetArrayPointer(impl_->y); }
double* CvodeIntegrator::mutable_state() { return N_VGetArrayPointer(impl_->y); }

SolverStatistics CvodeIntegrator::statistics() const {
  // One row per counter: its name and the CVODE getter (a failed getter reports 0).
  struct Counter {
    const char* name;
    int (*get)(void*, long*);
  };
  static constexpr Counter counters[] = {
      {"steps", CVodeGetNumSteps},
      {"rhs_evaluations", CVodeGetNumRhsEvals},
      {"linear_solver_setups", CVodeGetNumLinSolvSetups},
      {"error_test_failures", CVodeGetNumErrTestFails},
      {"nonlinear_iterations", CVodeGetNumNonlinSolvIters},
      {"nonlinear_convergence_failures", CVodeGetNumNonlinSolvConvFails},
  };
  SolverStatistics s;
  for (const Counter& c : counters) {
    long v = 0;
    s.emplace_back(c.name, c.get(impl_->memory, &v) == CV_SUCCESS ? static_cast<double>(v) : 0.0);
  }
  long jacobians = 0;  // the Jacobian exists only with the dense linear solver (BDF)
  if (!impl_->linear_solver || CVodeGetNumJacEvals(impl_->memory, &jacobians) != CV_SUCCESS) jacobians = 0;
  s.emplace_back("jacobian_evaluations", static_cast<double>(jacobians));
  realtype h = 0;
  s.emplace_back("last_step_s", CVodeGetLastStep(impl_->memory, &h) == CV_SUCCESS ? static_cast<double>(h) : 0.0);
  int q = 0;
  s.emplace_back("last_order", CVodeGetLastOrder(impl_->memory, &q) == CV_SUCCESS ? static_cast<double>(q) : 0.0);
  return s;
}

}  // namespace marops
