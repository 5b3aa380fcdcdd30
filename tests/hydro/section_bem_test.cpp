// Frank close-fit method: limits, energy balance, Haskind relation, reciprocity and irregular frequencies.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

#include "hydro_test_common.hpp"

namespace {
using hydro_test::kG;
using hydro_test::kPi;
using hydro_test::kRho;

hydro::SectionContour semicircle(double radius, int panels) {
  std::vector<Eigen::Vector2d> pts;
  for (int k = 0; k <= panels; ++k) {
    const double t = 0.5 * kPi * k / panels;
    pts.emplace_back(radius * std::sin(t), -radius * std::cos(t));
  }
  return hydro::SectionContour(pts);
}

hydro::SectionContour rectangle(double half_beam, double draft, int panels) {
  return hydro::SectionContour({{0.0, -draft}, {half_beam, -draft}, {half_beam, 0.0}}).refined(panels);
}
}  // namespace

TEST(SectionBem, InfiniteAndZeroFrequencyLimitsOfTheSemicircle) {
  // omega -> inf (phi = 0 on z = 0): heave is half the added mass of a circle in infinite fluid, rho pi R^2 / 2; sway
  // sees the odd extension (upper half moving the other way), 2 rho R^2 / pi by its Fourier series
  // (docs/models/hydrodynamics.md). omega -> 0 sway: the double body, rho pi R^2 / 2. Constant-strength panels with
  // midpoint collocation converge to first order: the error measured for N = 10 ... 160 panels on the half is
  // +0.34 / N to +0.38 / N (heave, sway), so 60 panels must land within 0.45 / N = 0.75 %.
  const double R = 2.0;
  const int n = 60;
  const hydro::SectionBem bem(semicircle(R, n), kRho, kG);
  const Eigen::Matrix3d a_inf = bem.infinite_frequency_added_mass();
  EXPECT_NEAR(a_inf(kHeave, kHeave) / (kRho * kPi * R * R / 2), 1.0, 0.45 / n);
  EXPECT_NEAR(a_inf(kSway, kSway) / (2 * kRho * R * R / kPi), 1.0, 0.45 / n);
  // Roll of a circle about its centre displaces no fluid.
  EXPECT_LT(std::abs(a_inf(kRoll, kRoll)), 1e-3 * kRho * std::pow(R, 4));
  const Eigen::Matrix3d a0 = bem.zero_frequency_added_mass();
  EXPECT_NEAR(a0(kSway, kSway) / (kRho * kPi * R * R / 2), 1.0, 0.45 / n);
  // And the finite-frequency solution tends to the limit: at K R = 20 the heave added mass is within 3 % of it.
  const double omega_high = std::sqrt(20.0 * kG / R);
  EXPECT_NEAR(bem.solve(omega_high).coefficients.added_mass(kHeave, kHeave) / a_inf(kHeave, kHeave), 1.0, 0.03);
  EXPECT_TRUE(std::isnan(a0(kHeave, kHeave)));
}

TEST(SectionBem, DampingIsNonNegativeAndMatchesTheRadiatedEnergy) {
  // Energy balance: the power absorbed by the damping, b |v|^2 / 2, leaves as waves on both sides:
  // b_jj = rho omega / 2 (|C+|^2 + |C-|^2) for phi_j -> C e^{Kz -+ iKy} (per unit velocity).
  // 80 panels: the measured energy-balance and reciprocity errors at 80 are below 1 % (they converge to first order
  // from about 3 % at 20 panels), so 3 % and 1 % of sqrt(a22 a44) leave room without hiding a wrong factor.
  const hydro::SectionBem bem(rectangle(5.0, 2.5, 80), kRho, kG);
  for (double omega : {0.3, 0.7, 1.1, 1.6, 2.4}) {
    const auto sol = bem.solve(omega);
    for (int j : {kSway, kHeave, kRoll}) {
      const double b = sol.coefficients.damping(j, j);
      EXPECT_GE(b, 0.0) << omega;
      const double far = 0.5 * kRho * omega * (std::norm(sol.far_field(j, 0)) + std::norm(sol.far_field(j, 1)));
      EXPECT_NEAR(b, far, 0.03 * far + 1e-6 * kRho) << "mode " << j << " omega " << omega;
    }
    // Reciprocity a24 = a42, b24 = b42 (Green's second identity for two radiation potentials).
    const auto& a = sol.coefficients.added_mass;
    const auto& bb = sol.coefficients.damping;
    EXPECT_NEAR(a(kSway, kRoll), a(kRoll, kSway), 0.01 * std::sqrt(a(kSway, kSway) * a(kRoll, kRoll)));
    EXPECT_NEAR(bb(kSway, kRoll), bb(kRoll, kSway), 0.01 * std::sqrt(bb(kSway, kSway) * bb(kRoll, kRoll)));
  }
}

TEST(SectionBem, HaskindRelationAndDirectDiffraction) {
  // 2-D Haskind-Newman relation for a symmetric section (derived in docs/models/hydrodynamics.md):
  // b_jj = omega |X_j|^2 / (rho g^2), X_j the exciting force per unit wave amplitude in beam seas. X_j here from the
  // directly solved diffraction problem (independent of the radiation solution); and the Haskind form with the
  // radiation potentials (used by strip theory) must give the same force.
  const hydro::SectionBem bem(rectangle(4.0, 3.0, 44), kRho, kG);
  for (double omega : {0.4, 0.8, 1.2, 1.8}) {
    const auto sol = bem.solve(omega);
    const Eigen::Vector3cd direct = bem.diffraction_excitation_direct(omega);
    const Eigen::Vector3cd haskind = bem.excitation(sol, 1.0).total();
    for (int j : {kSway, kHeave, kRoll}) {
      const double b = sol.coefficients.damping(j, j);
      const double from_x = omega * std::norm(direct(j)) / (kRho * kG * kG);
      EXPECT_NEAR(b, from_x, 0.03 * from_x + 1e-3 * kRho) << "mode " << j << " omega " << omega;
      EXPECT_LT(std::abs(direct(j) - haskind(j)), 0.02 * std::abs(direct(j)) + 1e-3 * kRho * kG)
          << "mode " << j << " omega " << omega << " direct " << direct(j) << " haskind " << haskind(j);
    }
  }
}

TEST(SectionBem, LidRemovesTheFirstIrregularFrequencyOfARectangle) {
  // Without the lid the source method fails where the interior problem (phi = 0 on the contour, phi_z = K phi on the
  // interior free surface) has an eigenvalue: for a rectangle of beam B, draft T, symmetric mode 1,
  // K = (pi / B) coth(pi T / B). Scan 2 % either side of it: with the lid the heave coefficients must be smooth (the
  // deviation from the straight line through the scan's neighbours below 0.5 % of the value, the curvature of the
  // physical curve over the step being far smaller); without the lid the same measure must show the spike (> 5 %),
  // so the check can fail.
  const double b = 5.0, T = 2.5, B = 2.0 * b;
  const double K_irr = kPi / B / std::tanh(kPi * T / B);
  const double omega_irr = std::sqrt(K_irr * kG);
  auto worst_kink = [&](bool lid) {
    hydro::BemOptions opt;
    opt.irregular_frequency_lid = lid;
    const hydro::SectionBem bem(rectangle(b, T, 40), kRho, kG, opt);
    std::vector<double> a, d;
    for (int k = -20; k <= 20; ++k) {
      const auto c = bem.solve(omega_irr * (1.0 + 0.001 * k)).coefficients;
      a.push_back(c.added_mass(kHeave, kHeave));
      d.push_back(c.damping(kHeave, kHeave));
    }
    double worst = 0.0;
    for (std::size_t k = 1; k + 1 < a.size(); ++k) {
      worst = std::max(worst, std::abs(a[k] - 0.5 * (a[k - 1] + a[k + 1])) / std::abs(a[k]));
      worst = std::max(worst, std::abs(d[k] - 0.5 * (d[k - 1] + d[k + 1])) / std::abs(d[k]));
    }
    return worst;
  };
  const double with_lid = worst_kink(true);
  const double without = worst_kink(false);
  std::cout << "irregular frequency omega = " << omega_irr << " rad/s: worst kink with lid " << with_lid
            << ", without " << without << "\n";
  EXPECT_LT(with_lid, 0.005);
  EXPECT_GT(without, 0.05);
}
