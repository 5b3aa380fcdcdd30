// Lewis forms and the Ursell-Tasai multipole reference against the close-fit panel method.
#include <gtest/gtest.h>

#include <cmath>

#include "marops/core/error.hpp"
#include "marops/models/hydro/multipole.hpp"
#include "hydro_test_common.hpp"

namespace {
using hydro_test::kG;
using hydro_test::kPi;
using hydro_test::kRho;

// Compare panel method and multipoles for all six coefficients in units of the section's natural scales rho b^2
// (a22, a33), rho b^3 (a24), rho b^4 (a44), damping the same times omega. The tolerance: the panel method's
// first-order error measured on the semicircle (0.34 / N of the added mass, 0.4 % at N = 80) plus the multipole
// truncation (its far-field and pressure damping agree to 0.1 %), with a factor 2 for the Lewis form's sharper bilge.
void expect_close(const hydro::SectionCoefficients& bem, const hydro::SectionCoefficients& mp, double b, double tol) {
  const double omega = bem.omega;
  const std::array<std::array<int, 2>, 6> pairs = {{{kSway, kSway}, {kHeave, kHeave}, {kRoll, kRoll}, {kSway, kRoll},
                                                    {kRoll, kSway}, {kHeave, kSway}}};
  for (const auto& [r, c] : pairs) {
    const int order = 2 + (r == kRoll) + (c == kRoll);
    const double scale = kRho * std::pow(b, order);
    EXPECT_NEAR(bem.added_mass(r, c) / scale, mp.added_mass(r, c) / scale, tol)
        << "a(" << r << "," << c << ") at omega " << omega;
    EXPECT_NEAR(bem.damping(r, c) / (scale * omega), mp.damping(r, c) / (scale * omega), tol)
        << "b(" << r << "," << c << ") at omega " << omega;
  }
}
}  // namespace

TEST(Lewis, CoefficientsReproduceBeamDraftAndArea) {
  const auto circle = hydro::lewis_section(2.0, 2.0, kPi * 4.0 / 2.0);
  EXPECT_NEAR(circle.a1, 0.0, 1e-12);
  EXPECT_NEAR(circle.a3, 0.0, 1e-12);
  EXPECT_NEAR(circle.scale, 2.0, 1e-12);
  for (const auto& [b, T, sigma] : {std::array<double, 3>{3.0, 2.0, 0.9}, std::array<double, 3>{4.8, 2.8, 0.95},
                                    std::array<double, 3>{1.0, 2.0, 0.6}}) {
    const double area = sigma * 2.0 * b * T;
    const auto l = hydro::lewis_section(b, T, area);
    const auto contour = hydro::lewis_contour(l, 2000);
    EXPECT_NEAR(contour.half_beam(), b, 1e-12);
    EXPECT_NEAR(contour.draft(), T, 1e-12);
    // The polygon through 2000 points of the map: area error of order (pi / 4000)^2.
    EXPECT_NEAR(contour.area() / area, 1.0, 1e-5) << b << " " << T << " " << sigma;
    // The closed-form area of the map.
    EXPECT_NEAR(kPi / 2 * l.scale * l.scale * (1 - l.a1 * l.a1 - 3 * l.a3 * l.a3) / area, 1.0, 1e-12);
  }
  EXPECT_THROW(hydro::lewis_section(3.0, 2.0, 1.2 * 12.0), marops::Error);
}

TEST(Multipole, SemicircleByPanelsMatchesUrsell) {
  const double R = 2.0;
  const auto circle = hydro::lewis_section(R, R, kPi * R * R / 2.0);
  const hydro::SectionBem bem(hydro::lewis_contour(circle, 80), kRho, kG);
  for (double KR : {0.1, 0.5, 1.0, 1.5, 2.0, 3.0}) {
    const double omega = std::sqrt(KR * kG / R);
    const auto mp = hydro::lewis_multipole(circle, omega, kRho, kG);
    const auto fem = bem.solve(omega).coefficients;
    expect_close(fem, mp.coefficients, R, 0.01);
    // Ursell's semicircle rolls without displacing fluid.
    EXPECT_NEAR(mp.coefficients.added_mass(kRoll, kRoll), 0.0, 1e-8 * kRho * std::pow(R, 4));
    // The multipole solution's own energy balance.
    for (int j : {kSway, kHeave}) {
      const double far = 0.5 * kRho * omega * (std::norm(mp.far_field(j, 0)) + std::norm(mp.far_field(j, 1)));
      EXPECT_NEAR(mp.coefficients.damping(j, j), far, 1e-3 * far) << KR;
    }
  }
}

TEST(Multipole, LewisSectionByPanelsMatchesUrsellTasai) {
  const double b = 3.0, T = 2.0;
  const auto lewis = hydro::lewis_section(b, T, 0.9 * 2.0 * b * T);
  const hydro::SectionBem bem(hydro::lewis_contour(lewis, 80), kRho, kG);
  for (double Kb : {0.1, 0.5, 1.0, 2.0, 3.0}) {
    const double omega = std::sqrt(Kb * kG / b);
    const auto mp = hydro::lewis_multipole(lewis, omega, kRho, kG);
    EXPECT_LT(mp.max_residual, 0.05) << Kb;
    expect_close(bem.solve(omega).coefficients, mp.coefficients, b, 0.01);
  }
}
