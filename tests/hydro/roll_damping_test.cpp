// Ikeda's viscous roll damping from sections (docs/models/hydrodynamics.md, "Viscous roll damping"): Kato's friction
// against a hand calculation, the eddy component of a circle (no separation) and of a box section, the equivalent
// linearisation of the quadratic eddy term.
#include <gtest/gtest.h>

#include <cmath>

#include "hydro_test_common.hpp"
#include "marops/core/error.hpp"
#include "marops/models/hydro/roll_damping.hpp"

using hydro_test::kPi;
using hydro_test::kRho;

namespace {

// A semicircle of radius a centred on the waterline, n chords, keel to waterline.
std::vector<Eigen::Vector2d> semicircle_chords(double a, int n) {
  std::vector<Eigen::Vector2d> c;
  for (int k = 0; k <= n; ++k) {
    const double t = 0.5 * kPi * k / n;
    c.emplace_back(a * std::sin(t), -a * std::cos(t));
  }
  c.front().x() = 0.0;
  c.back().y() = 0.0;
  return c;
}

hydro::RollDampingInput prism(const std::vector<Eigen::Vector2d>& contour, double length, double og) {
  hydro::RollDampingInput in;
  in.stations = {{0.0, contour}, {length, contour}};
  in.roll_axis_depth_m = og;
  in.water_density_kg_m3 = kRho;
  in.kinematic_viscosity_m2_s = 1.19e-6;
  return in;
}

}  // namespace

TEST(RollDamping, KatoFrictionOfASemicircularPrismByHand) {
  // A semicircular prism (a = 2 m, L = 10 m) rolling about its axis on the waterline: every point of the wetted
  // surface is a = 2 m from the axis, so the integral is Kato's formula with r_f = a, S = pi a L:
  //   B_F = (4 / 3 pi) rho S a^3 phi_a w C_f,  C_f = 1.328 Re^-1/2 + 0.014 Re^-0.114,  Re = 0.512 (a phi_a)^2 w / nu.
  // Hand calculation for phi_a = 0.1 rad, w = 1.2 rad/s: Re = 0.51249 * 0.04 * 1.2 / 1.19e-6 = 20671;
  // C_f = 1.328 / 143.78 + 0.014 * 20671^-0.114 = 9.2366e-3 + 4.5100e-3 = 1.37466e-2.
  // The polygon of 400 chords has its Gauss points inside the circle by at most 1 - cos(pi / 800) = 7.7e-6
  // relative and its girth short by (pi / 800)^2 / 6 = 2.6e-6: 1e-4 covers both.
  const double a = 2.0, length = 10.0, phi = 0.1, w = 1.2, nu = 1.19e-6;
  const hydro::RollDamping rd = hydro::ikeda_roll_damping(prism(semicircle_chords(a, 400), length, 0.0));
  const double re = 3.22 / (2 * kPi) * (a * phi) * (a * phi) * w / nu;
  EXPECT_NEAR(re, 20671.0, 1.0);  // the hand value above
  const double cf = 1.328 / std::sqrt(re) + 0.014 * std::pow(re, -0.114);
  EXPECT_NEAR(cf, 1.37466e-2, 2e-7);
  EXPECT_NEAR(hydro::kato_friction_coefficient(re), cf, 1e-15);
  const double s = kPi * a * length;
  const double hand = 4.0 / (3.0 * kPi) * kRho * s * a * a * a * phi * w * cf;
  EXPECT_NEAR(rd.wetted_surface_m2 / s, 1.0, 1e-4);
  EXPECT_NEAR(rd.mean_radius_m / a, 1.0, 1e-4);
  EXPECT_NEAR(rd.friction(w, phi) / hand, 1.0, 1e-4);
  // Small amplitudes: the laminar part alone, 0.787 rho S a^2 sqrt(w nu) (Ikeda's form of Kato's), continuous at 0.
  const double laminar = 4.0 / (3.0 * kPi) * 1.328 / std::sqrt(3.22 / (2 * kPi)) * kRho * s * a * a * std::sqrt(w * nu);
  EXPECT_NEAR(4.0 / (3.0 * kPi) * 1.328 / std::sqrt(3.22 / (2 * kPi)), 0.787, 1e-3);
  EXPECT_NEAR(rd.friction(w, 0.0) / laminar, 1.0, 1e-4);
  EXPECT_NEAR(rd.friction(w, 1e-9) / rd.friction(w, 0.0), 1.0, 1e-3);
  // Friction grows with the amplitude only through the turbulent part (here 1/3 of the total).
  EXPECT_GT(rd.friction(w, 2 * phi), rd.friction(w, phi));
}

TEST(RollDamping, CircleShedsNoEddies) {
  // A circle rolling about its centre moves no fluid: no separation, no eddy damping. Ikeda's formula gives a
  // velocity ratio of exactly 1 (sqrt(pi) / (2 sqrt(pi / 4))), where C_P = 0.0016, and a lever of order 1e-3 (the
  // bilge radius equals the draught): C_R of order 1e-6, against about 1 for a box section (below).
  const double a = 2.0;
  const hydro::SectionEddy c = hydro::section_eddy(a, a, 0.5 * kPi * a * a, 0.0);
  EXPECT_NEAR(c.a1, 0.0, 1e-9);
  EXPECT_NEAR(c.a3, 0.0, 1e-9);
  EXPECT_NEAR(c.bilge_radius_m, a, 1e-9);
  EXPECT_NEAR(c.velocity_ratio, 1.0, 1e-9);
  EXPECT_NEAR(c.pressure_coefficient, 0.5 * (0.87 * std::exp(-1.0) - 4 * std::exp(-0.187) + 3), 1e-12);
  EXPECT_LT(c.eddy_coefficient, 1e-5);
  const hydro::RollDamping rd = hydro::ikeda_roll_damping(prism(semicircle_chords(a, 400), 10.0, 0.0));
  // Per the same roll, eddy damping below 0.1 % of the friction (itself tiny at full scale).
  EXPECT_LT(rd.eddy(1.2, 0.1), 1e-3 * rd.friction(1.2, 0.1));
}

TEST(RollDamping, BoxSectionShedsStrongEddies) {
  // A box-like section (H0 = 1.25, sigma = 0.99: a sharp bilge, R = 0.1 d) separates at the bilge: C_R of order 1
  // (Ikeda 1978 measured C_R about 1-2 for rectangular cylinders of this beam-draught ratio); a rounder section of
  // the same proportions (sigma 0.9) sheds less.
  const double b = 2.5, d = 2.0;
  const hydro::SectionEddy box = hydro::section_eddy(b, d, 2 * b * d * 0.99, 0.0);
  const hydro::SectionEddy round = hydro::section_eddy(b, d, 2 * b * d * 0.9, 0.0);
  std::printf("box: sigma %.3f (Lewis %.3f) R %.3f m gamma %.3f C_P %.3f C_R %.3f; sigma 0.9: R %.3f C_R %.3f\n",
              box.area_coefficient, box.lewis_sigma, box.bilge_radius_m, box.velocity_ratio, box.pressure_coefficient,
              box.eddy_coefficient, round.bilge_radius_m, round.eddy_coefficient);
  // Bilge radius: 2 b d - (4 - pi) R^2 / 2 = A.
  EXPECT_NEAR(2 * b * d - (4 - kPi) * box.bilge_radius_m * box.bilge_radius_m / 2, 2 * b * d * 0.99, 1e-9);
  EXPECT_GT(box.eddy_coefficient, 0.3);
  EXPECT_LT(box.eddy_coefficient, 5.0);
  EXPECT_LT(round.eddy_coefficient, box.eddy_coefficient);
}

TEST(RollDamping, EddyIsQuadraticInTheRollRate) {
  // B_q = int 1/2 rho d^4 C_R dx; its equivalent linear damping (8 / 3 pi) w phi_a B_q (equal work per cycle of
  // B_q |p| p with p = w phi_a cos w t: int |cos| cos^2 = 8/3 over a period of 2 pi).
  const double b = 2.5, d = 2.0, length = 8.0;
  std::vector<Eigen::Vector2d> rect = {{0.0, -d}, {b, -d}, {b, 0.0}};
  const hydro::RollDamping rd = hydro::ikeda_roll_damping(prism(rect, length, 0.3));
  const hydro::SectionEddy s = hydro::section_eddy(b, d, 2 * b * d, 0.3);
  EXPECT_NEAR(rd.eddy_quadratic_kg_m2, length * 0.5 * kRho * std::pow(d, 4) * s.eddy_coefficient, 1e-9);
  // The work of B_q |p| p over one period, by quadrature, equals that of the linearised term.
  const double w = 1.1, phi = 0.07;
  double work = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double p = w * phi * std::cos(2 * kPi * (i + 0.5) / n);
    work += rd.eddy_quadratic_kg_m2 * std::fabs(p) * p * p * (2 * kPi / w) / n;
  }
  const double linear_work = rd.eddy(w, phi) * w * w * phi * phi * kPi / w;  // B w^2 phi^2 T / 2
  EXPECT_NEAR(work / linear_work, 1.0, 1e-6);
  // The roll axis must lie above every keel.
  EXPECT_THROW(hydro::ikeda_roll_damping(prism(rect, length, 2.5)), marops::Error);
}
