// Fluid-memory identification: recovery of known 2nd- and 4th-order kernels (with A(inf) estimated), the order choice
// by fit error, stability by pole reflection, passivity, and the impulse response against its closed form.
#include "marops/models/seakeeping/radiation_fit.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>

using namespace marops::models::seakeeping;
using cd = std::complex<double>;

namespace {

// K(s) = k s / (s^2 + 2 zeta wn s + wn^2): a passive second-order kernel (B = Re K >= 0).
cd second_order(double k, double wn, double zeta, cd s) { return k * s / (s * s + 2.0 * zeta * wn * s + wn * wn); }

struct Samples {
  std::vector<double> w, a, b;
};

template <typename K>
Samples sample(K kernel, double a_inf, int n, double w_lo, double w_hi) {
  Samples out;
  for (int i = 0; i < n; ++i) {
    const double w = w_lo + (w_hi - w_lo) * i / (n - 1);
    const cd k = kernel(cd(0.0, w));
    out.w.push_back(w);
    out.b.push_back(k.real());
    out.a.push_back(a_inf + k.imag() / w);  // K = B + i w (A - A_inf)
  }
  return out;
}

bool stable(const RadiationStateSpace& m) {
  const Eigen::VectorXcd ev = m.a.eigenvalues();
  for (int k = 0; k < ev.size(); ++k)
    if (!(ev[k].real() < 0.0)) return false;
  return true;
}

void print(const char* name, const RadiationFitReport& r) {
  std::printf("%s: order %d, fit error %.3g, A_inf %.6g, min Re K %.3g; errors by order:", name, r.kernel.model.order(),
              r.kernel.fit_error, r.kernel.added_mass_infinite, r.kernel.min_real_part);
  for (const auto& e : r.error_by_order) std::printf(" %d:%.2g", e.first, e.second);
  std::printf("\n");
}

}  // namespace

TEST(RadiationFit, RecoversASecondOrderKernelAndEstimatesAInf) {
  const double k = 1.0e6, wn = 0.8, zeta = 0.3, a_inf = 1.2e6;
  const auto data = sample([&](cd s) { return second_order(k, wn, zeta, s); }, a_inf, 60, 0.1, 4.0);
  RadiationFitOptions o;
  o.target_error = 1e-6;
  const auto r = fit_radiation_kernel(data.w, data.a, data.b, std::nullopt, o);
  print("2nd order", r);
  // Exact rational data of the model class: the fit is exact to rounding (errors ~1e-12; asserted at 1e-8).
  EXPECT_EQ(r.kernel.model.order(), 2);
  EXPECT_LT(r.kernel.fit_error, 1e-8);
  EXPECT_NEAR(r.kernel.added_mass_infinite / a_inf, 1.0, 1e-8);
  EXPECT_TRUE(stable(r.kernel.model));
  EXPECT_TRUE(r.kernel.passive);
  // Poles: -zeta wn +- i wn sqrt(1 - zeta^2).
  const Eigen::VectorXcd ev = r.kernel.model.a.eigenvalues();
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(ev[i].real(), -zeta * wn, 1e-8);
    EXPECT_NEAR(std::fabs(ev[i].imag()), wn * std::sqrt(1 - zeta * zeta), 1e-8);
  }
  // Impulse response: k(t) = k e^{-zeta wn t} (cos wd t - zeta wn / wd sin wd t).
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  for (double t : {0.0, 0.5, 2.0, 7.0}) {
    const double exact = k * std::exp(-zeta * wn * t) * (std::cos(wd * t) - zeta * wn / wd * std::sin(wd * t));
    EXPECT_NEAR(r.kernel.model.impulse_response(t), exact, 1e-7 * k) << "t = " << t;
  }
}

TEST(RadiationFit, RecoversAFourthOrderKernelAndChoosesTheOrderByError) {
  auto kernel = [](cd s) { return second_order(4e5, 0.6, 0.2, s) + second_order(9e5, 1.5, 0.4, s); };
  const double a_inf = 3.0e5;
  const auto data = sample(kernel, a_inf, 80, 0.1, 4.0);
  RadiationFitOptions o;
  o.target_error = 1e-6;
  const auto r = fit_radiation_kernel(data.w, data.a, data.b, std::nullopt, o);
  print("4th order", r);
  EXPECT_EQ(r.kernel.model.order(), 4);              // order 2 and 3 miss the target, order 4 is exact
  EXPECT_GT(r.error_by_order.front().second, 1e-3);  // order 2 cannot represent two resonances
  EXPECT_LT(r.kernel.fit_error, 1e-7);
  EXPECT_NEAR(r.kernel.added_mass_infinite / a_inf, 1.0, 1e-7);
  EXPECT_TRUE(stable(r.kernel.model));
  EXPECT_TRUE(r.kernel.passive);
  // With A(inf) given the same data fit as well.
  const auto given = fit_radiation_kernel(data.w, data.a, data.b, a_inf, o);
  EXPECT_EQ(given.kernel.model.order(), 4);
  EXPECT_LT(given.kernel.fit_error, 1e-7);
  EXPECT_EQ(given.kernel.added_mass_infinite, a_inf);
}

TEST(RadiationFit, UnstablePolesAreReflected) {
  // Data of an unstable (negatively damped) resonance: the identified model must still be stable.
  auto kernel = [](cd s) { return 1e5 * s / (s * s - 0.2 * s + 1.0); };
  const auto data = sample(kernel, 0.0, 50, 0.1, 3.0);
  RadiationFitOptions o;
  o.min_order = 2;
  o.max_order = 4;
  const auto r = fit_radiation_kernel(data.w, data.a, data.b, 0.0, o, false);
  print("unstable data", r);
  EXPECT_TRUE(stable(r.kernel.model));
  // Reflection changes the phase: the error is reported, not hidden.
  EXPECT_GT(r.kernel.fit_error, 0.1);
}

TEST(RadiationFit, ImpulseResponseFromDampingMatchesTheStateSpace) {
  // k(t) = (2/pi) int B cos(w t) dw: with samples to 30 rad/s (B ~ 1/w^2 beyond: truncation ~ 2 k 2 zeta wn / (pi 30))
  // and a 0.01 rad/s step, the cosine transform agrees with C e^{At} B within 1 % of k(0).
  const double k = 1.0e6, wn = 0.8, zeta = 0.3;
  const auto data = sample([&](cd s) { return second_order(k, wn, zeta, s); }, 0.0, 3000, 0.01, 30.0);
  RadiationFitOptions o;
  const auto r = fit_radiation_kernel(data.w, data.a, data.b, 0.0, o);
  for (double t : {0.5, 1.0, 3.0, 6.0})
    EXPECT_NEAR(impulse_response_from_damping(data.w, data.b, t), r.kernel.model.impulse_response(t), 0.01 * k)
        << "t = " << t;
}

TEST(RadiationFit, DatabaseFitsTheSignificantPairs) {
  HydroDatabase db;
  for (int i = 0; i < 40; ++i) db.frequencies_rad_s.push_back(0.2 + 0.07 * i);
  db.headings_rad = {0.0};
  Matrix6d a_inf = Matrix6d::Zero();
  a_inf(2, 2) = 1.0e6;
  a_inf(3, 3) = 2.0e6;
  a_inf(2, 4) = a_inf(4, 2) = 1.0e5;
  a_inf(4, 4) = 8.0e7;
  db.added_mass_infinite = a_inf;
  for (double w : db.frequencies_rad_s) {
    Matrix6d a = a_inf, b = Matrix6d::Zero();
    const cd s(0.0, w);
    const cd k33 = second_order(1.5e6, 1.4, 0.5, s), k44 = second_order(2e5, 1.3, 0.1, s),
             k35 = second_order(3e5, 1.4, 0.5, s), k55 = second_order(6e7, 1.5, 0.5, s);
    for (auto [i, j, kk] : {std::tuple<int, int, cd>{2, 2, k33}, {3, 3, k44}, {2, 4, k35}, {4, 2, k35}, {4, 4, k55}}) {
      a(i, j) += kk.imag() / w;
      b(i, j) = kk.real();
    }
    b(2, 3) = 1.0;  // negligible: far below 1 % of sqrt(B33 B44)
    db.added_mass.push_back(a);
    db.damping.push_back(b);
  }
  db.excitation.assign(db.frequency_count(), Vector6cd::Zero());
  RadiationFitOptions o;
  const auto model = fit_radiation_model(db, o);
  ASSERT_EQ(model.kernels.size(), 5u);
  for (const auto& k : model.kernels) {
    std::printf("K%d%d: order %d, fit error %.2g, passive %d\n", k.row + 1, k.col + 1, k.model.order(), k.fit_error,
                int(k.passive));
    EXPECT_LE(k.fit_error, o.target_error);
    EXPECT_TRUE(stable(k.model));
    if (k.row == k.col) {
      EXPECT_TRUE(k.passive);
    }
  }
  EXPECT_EQ(model.added_mass_infinite, a_inf);
  EXPECT_GE(model.state_count(), 10);
}

TEST(RadiationFit, NoisyDataMeetTheTargetWithAStablePassiveModel) {
  // Two resonances plus a deterministic +-1 % perturbation of every sample (a stand-in for the discretisation noise of
  // a panel or strip code): the fit reaches the 2 % target with a low order, stays stable and passive, and A(inf) comes
  // out within 2 % (the perturbation of A is 1 %).
  auto kernel = [](cd s) { return second_order(4e5, 0.6, 0.2, s) + second_order(9e5, 1.5, 0.4, s); };
  const double a_inf = 3.0e5;
  auto data = sample(kernel, a_inf, 60, 0.2, 3.0);
  for (std::size_t i = 0; i < data.w.size(); ++i) {
    const double e = 0.01 * std::sin(12.9898 * double(i) + 0.5);
    data.b[i] *= 1.0 + e;
    data.a[i] *= 1.0 - e;
  }
  RadiationFitOptions o;
  const auto r = fit_radiation_kernel(data.w, data.a, data.b, std::nullopt, o);
  print("noisy 4th order", r);
  EXPECT_LE(r.kernel.fit_error, o.target_error);
  EXPECT_LE(r.kernel.model.order(), 6);
  EXPECT_TRUE(stable(r.kernel.model));
  EXPECT_TRUE(r.kernel.passive);
  EXPECT_NEAR(r.kernel.added_mass_infinite / a_inf, 1.0, 0.02);
}
