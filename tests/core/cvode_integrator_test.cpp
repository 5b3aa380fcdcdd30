#include "marops/core/cvode_integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "marops/core/error.hpp"
#include "marops/models/reference/mass_spring_damper.hpp"
#include "test_components.hpp"

namespace marops {

namespace {

// Closed form of m x'' + c x' + k x = 0 (under-damped), x(0) = x0, x'(0) = v0.
double msd_exact(double m, double k, double c, double x0, double v0, double t) {
  const double wn = std::sqrt(k / m);
  const double zeta = c / (2.0 * std::sqrt(k * m));
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  return std::exp(-zeta * wn * t) * (x0 * std::cos(wd * t) + (v0 + zeta * wn * x0) / wd * std::sin(wd * t));
}

class Harmonic : public OdeSystem {
 public:
  void derivatives(double, const double* x, double* xdot) override {
    xdot[0] = x[1];
    xdot[1] = -x[0];
  }
};

double run_msd(IntegratorOptions::Method method, double* max_error) {
  models::MassSpringDamper msd;
  SetupContext c = testing::context_for("msd");
  c.integrator_overridden = true;
  c.integrator.method = method;
  c.integrator.relative_tolerance = 1e-9;
  c.integrator.absolute_tolerance = 1e-11;
  msd.setup(c);
  const auto& d = msd.description();
  const value_ref refs[] = {d.find("m")->reference, d.find("k")->reference, d.find("c")->reference,
                            d.find("x0")->reference, d.find("v0")->reference};
  const double values[] = {2.0, 8.0, 0.4, 1.0, 0.5};
  msd.set_real(refs, 5, values);
  msd.initialize();
  const value_ref x_ref = d.find("x")->reference;
  *max_error = 0.0;
  const time_ns dt = from_seconds(0.01);
  for (int i = 0; i < 2000; ++i) {  // 20 s, about six periods
    msd.do_step(i * dt, dt);
    double x = 0;
    msd.get_real(&x_ref, 1, &x);
    *max_error = std::max(*max_error, std::fabs(x - msd_exact(2.0, 8.0, 0.4, 1.0, 0.5, to_seconds((i + 1) * dt))));
  }
  return statistic(msd.statistics(), "steps");
}

}  // namespace

TEST(CvodeIntegrator, MassSpringDamperMatchesClosedFormWithAdams) {
  // At relative tolerance 1e-9 the global error over a few periods stays well below 1e-6 (the bound); a
  // looser integrator or a wrong stop time would exceed it by orders of magnitude.
  double error = 0;
  const long steps = run_msd(IntegratorOptions::Method::adams, &error);
  EXPECT_LT(error, 1e-6);
  EXPECT_GT(steps, 0);
}

TEST(CvodeIntegrator, MassSpringDamperMatchesClosedFormWithBdf) {
  double error = 0;
  run_msd(IntegratorOptions::Method::bdf, &error);
  EXPECT_LT(error, 1e-6);
}

TEST(CvodeIntegrator, StopsExactlyAtEachMacroStep) {
  Harmonic h;
  IntegratorOptions o;
  o.method = IntegratorOptions::Method::adams;
  o.relative_tolerance = 1e-10;
  o.absolute_tolerance = 1e-12;
  CvodeIntegrator integrator("harmonic", 2, o, h);
  const double x0[] = {1.0, 0.0};
  integrator.reset(0.0, x0);
  integrator.advance_to(0.5);
  EXPECT_EQ(integrator.time(), 0.5);
  integrator.advance_to(M_PI);
  EXPECT_NEAR(integrator.state()[0], -1.0, 1e-8);  // cos(pi)
  EXPECT_NEAR(integrator.state()[1], 0.0, 1e-8);   // -sin(pi)
  const auto s = integrator.statistics();
  EXPECT_GT(statistic(s, "steps"), 0);
  EXPECT_GE(statistic(s, "rhs_evaluations"), statistic(s, "steps"));
  EXPECT_EQ(s.size(), 9u);  // every counter reported, once
}

TEST(CvodeIntegrator, FailureNamesComponentTimeAndFlag) {
  testing::Faulty f(/*throw_instead=*/false);  // returns NaN derivatives after t_fail
  f.setup(testing::context_for("faulty"));
  f.initialize();
  try {
    for (int i = 0; i < 100; ++i) f.do_step(from_seconds(0.1 * i), from_seconds(0.1));
    FAIL() << "no failure";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::solver);
    const std::string m = e.what();
    EXPECT_NE(m.find("faulty: CVODE failed at t = 0.5"), std::string::npos) << m;
    EXPECT_NE(m.find("(flag -"), std::string::npos) << m;
    EXPECT_NE(m.find("CV_"), std::string::npos) << m;
  }
  EXPECT_EQ(f.lifecycle_state(), LifecycleState::failed);
}

TEST(CvodeIntegrator, ExceptionFromRightHandSideIsRethrown) {
  testing::Faulty f(/*throw_instead=*/true);
  f.setup(testing::context_for("faulty"));
  f.initialize();
  EXPECT_THROW(
      {
        for (int i = 0; i < 100; ++i) f.do_step(from_seconds(0.1 * i), from_seconds(0.1));
      },
      std::runtime_error);
}

TEST(CvodeIntegrator, SaveRestoreReproducesTrajectory) {
  models::MassSpringDamper msd;
  msd.setup(testing::context_for("msd", 0, 1e-9));
  const value_ref x0 = msd.description().find("x0")->reference;
  const double one = 1.0;
  msd.set_real(&x0, 1, &one);
  msd.initialize();
  const time_ns dt = from_seconds(0.01);
  for (int i = 0; i < 50; ++i) msd.do_step(i * dt, dt);
  const auto saved = msd.save_state();
  const value_ref x = msd.description().find("x")->reference;
  double first = 0, second = 0;
  for (int i = 50; i < 100; ++i) msd.do_step(i * dt, dt);
  msd.get_real(&x, 1, &first);
  msd.restore_state(saved);
  for (int i = 50; i < 100; ++i) msd.do_step(i * dt, dt);
  msd.get_real(&x, 1, &second);
  // A restart of CVODE from the saved state is not bit-identical to continuing (history is lost), but within tolerance.
  EXPECT_NEAR(first, second, 1e-7);
}

}  // namespace marops
