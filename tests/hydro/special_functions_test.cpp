// Special functions and the 2-D free-surface Green function against direct numerical integration.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>

#include "marops/models/hydro/green_function.hpp"
#include "marops/models/hydro/special_functions.hpp"
#include "hydro_test_common.hpp"

namespace hydro = marops::models::hydro;
using cd = std::complex<double>;

namespace {
using hydro_test::kPi;

// Composite Gauss-Legendre (8 points per sub-interval) of a complex integrand on [a, b].
cd integrate(const std::function<cd(double)>& f, double a, double b, int intervals) {
  const auto& rule = hydro::gauss_legendre(8);
  cd sum = 0.0;
  const double h = (b - a) / intervals;
  for (int i = 0; i < intervals; ++i) {
    const double c = a + (i + 0.5) * h;
    for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
      sum += rule.weights[k] * 0.5 * h * f(c + 0.5 * h * rule.nodes[k]);
    }
  }
  return sum;
}
}  // namespace

TEST(SpecialFunctions, GaussLegendreIntegratesPolynomialsExactly) {
  // An n-point rule integrates degree 2n-1 exactly: int_{-1}^{1} x^14 dx = 2/15 with 8 points.
  const auto& rule = hydro::gauss_legendre(8);
  double sum = 0.0;
  for (std::size_t k = 0; k < rule.nodes.size(); ++k) sum += rule.weights[k] * std::pow(rule.nodes[k], 14);
  EXPECT_NEAR(sum, 2.0 / 15.0, 1e-14);
}

TEST(SpecialFunctions, ExpE1MatchesTheLaplaceIntegral) {
  // e^z E1(z) = int_0^inf e^{-t} / (t + z) dt for |arg z| < pi (A&S 5.1.28 with t -> t + z). Points cover the series
  // (|z| < 20), continued-fraction (Re z > 0) and asymptotic (|z| >= 20) branches. Quadrature error < 1e-11.
  for (const cd z : {cd(-5, 3), cd(-2, 0.5), cd(1, 1), cd(0.1, 0.2), cd(-15, 10), cd(-10, 17), cd(0, 25),
                     cd(-30, 5), cd(-3, 25), cd(4, -2), cd(-19.5, 2), cd(-35, 8), cd(-50, 3), cd(-8, 7.9)}) {
    const cd ref = integrate([&](double t) { return std::exp(-t) / (t + z); }, 0.0, 80.0, 4000);
    const cd got = hydro::exp_e1(z);
    // 1e-8: the documented accuracy (the quadrature is better than 1e-11).
    EXPECT_LT(std::abs(got - ref), 1e-8 * std::abs(ref)) << "z = " << z << " got " << got << " ref " << ref;
  }
}

TEST(SpecialFunctions, ExpE1ContinuousAcrossItsBranchSwitches) {
  // Across the region borders (|z| = 4, |z| = 30, Re z = 0, |z| + Re z = 18) the branches must agree to the
  // documented accuracy (the change over a step of 1e-9 in z is far smaller).
  for (double radius : {4.0, 30.0}) {
    for (double theta : {0.3, 1.2, 1.9, 2.4, 2.6, 3.0}) {
      const cd in = std::polar(radius - 1e-9, theta);
      const cd out = std::polar(radius + 1e-9, theta);
      EXPECT_LT(std::abs(hydro::exp_e1(in) - hydro::exp_e1(out)), 2e-8 * std::abs(hydro::exp_e1(in))) << theta;
    }
  }
  for (double radius : {5.0, 12.0, 25.0}) {
    const cd in(-1e-9, radius);
    const cd out(1e-9, radius);
    EXPECT_LT(std::abs(hydro::exp_e1(in) - hydro::exp_e1(out)), 2e-8 * std::abs(hydro::exp_e1(in))) << radius;
  }
  for (double radius : {20.0, 25.0}) {
    const double re = 18.0 - radius;  // |z| + Re z = 18 along this circle
    const double theta = std::acos(re / radius);
    const cd in = std::polar(radius, theta + 1e-9);
    const cd out = std::polar(radius, theta - 1e-9);
    EXPECT_LT(std::abs(hydro::exp_e1(in) - hydro::exp_e1(out)), 2e-8 * std::abs(hydro::exp_e1(in))) << radius;
  }
  // The upper side of the cut: Im z = +0 gives the same as Im z = +1e-13.
  EXPECT_LT(std::abs(hydro::exp_e1(cd(-3.0, 0.0)) - hydro::exp_e1(cd(-3.0, 1e-13))), 1e-10);
}

TEST(GreenFunction, PrincipalValueIntegralMatchesQuadrature) {
  // Re G - ln(r1/r2) = -2 PV int_0^inf e^{kY} cos(kx) / (k - K) dk; the pole is removed by subtracting f(K).
  const double K = 0.7;
  for (const auto& pq : {std::array<double, 4>{1.3, -0.4, 0.2, -1.1}, std::array<double, 4>{-2.0, -0.1, 0.5, -0.05},
                         std::array<double, 4>{0.0, -2.0, 0.0, -0.5}}) {
    const double y = pq[0], z = pq[1], eta = pq[2], zeta = pq[3];
    const double x = y - eta, Y = z + zeta;
    auto f = [&](double k) { return std::exp(k * Y) * std::cos(k * x); };
    const double near = integrate([&](double k) { return cd((f(k) - f(K)) / (k - K), 0.0); }, 0.0, 2.0 * K, 400).real();
    const double far = integrate([&](double k) { return cd(f(k) / (k - K), 0.0); }, 2.0 * K, 2.0 * K + 60.0 / -Y,
                                 20000).real();
    const double pv = near + far;  // int_0^{2K} f(K)/(k-K) dk = 0 in the principal-value sense
    const auto g = hydro::green_function(K, y, z, eta, zeta);
    const double r1 = std::hypot(x, z - zeta), r2 = std::hypot(x, z + zeta);
    EXPECT_NEAR(g.value.real() - std::log(r1 / r2), -2.0 * pv, 1e-8) << "x " << x << " Y " << Y;
    EXPECT_NEAR(g.value.imag(), 2.0 * kPi * std::exp(K * Y) * std::cos(K * x), 1e-12);
  }
}

TEST(GreenFunction, SatisfiesTheFreeSurfaceConditionAndRadiates) {
  const double K = 1.3;
  for (double y : {-3.0, -0.4, 0.2, 1.7, 6.0}) {
    const auto g = hydro::green_function(K, y, 0.0, 0.3, -0.8);
    EXPECT_LT(std::abs(g.dz - K * g.value), 1e-9 * std::abs(g.value)) << y;  // G_z = K G on z = 0
  }
  // Far away G -> 2 pi i e^{K Y} e^{-i K |x|}; the next term decays like 1/(K x)^2.
  const double x = 400.0;
  const auto g = hydro::green_function(K, x, -0.5, 0.0, -0.3);
  const cd far = 2.0 * kPi * cd(0, 1) * std::exp(K * -0.8) * std::exp(cd(0, -K * x));
  EXPECT_LT(std::abs(g.value - far), 1e-4 * std::abs(far));
  // Gradient against central differences.
  const double h = 1e-6;
  const auto gy = hydro::green_function(K, 0.7 + h, -0.5, 0.1, -0.3).value -
                  hydro::green_function(K, 0.7 - h, -0.5, 0.1, -0.3).value;
  const auto gz = hydro::green_function(K, 0.7, -0.5 + h, 0.1, -0.3).value -
                  hydro::green_function(K, 0.7, -0.5 - h, 0.1, -0.3).value;
  const auto g0 = hydro::green_function(K, 0.7, -0.5, 0.1, -0.3);
  EXPECT_LT(std::abs(gy / (2 * h) - g0.dy), 1e-6);
  EXPECT_LT(std::abs(gz / (2 * h) - g0.dz), 1e-6);
}

TEST(GreenFunction, LogSegmentIntegralIsExact) {
  const double py = 0.3, pz = -0.2, ay = -0.5, az = -1.0, by = 1.0, bz = -0.4;
  const double L = std::hypot(by - ay, bz - az);
  auto value_at = [&](double qy, double qz) {
    return integrate([&](double s) {
      const double t = s / L;
      return cd(std::log(std::hypot(qy - (ay + t * (by - ay)), qz - (az + t * (bz - az)))), 0.0);
    }, 0.0, L, 200).real();
  };
  const auto got = hydro::log_segment_integral(py, pz, ay, az, by, bz);
  EXPECT_NEAR(got.value, value_at(py, pz), 1e-12);
  const double h = 1e-6;
  EXPECT_NEAR(got.dy, (value_at(py + h, pz) - value_at(py - h, pz)) / (2 * h), 1e-6);
  EXPECT_NEAR(got.dz, (value_at(py, pz + h) - value_at(py, pz - h)) / (2 * h), 1e-6);
}
