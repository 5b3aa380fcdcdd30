#pragma once
// Special functions of the 2-D free-surface Green function (docs/models/hydrodynamics.md, "Green function").
#include <complex>
#include <vector>

namespace marops::models::hydro {

// The imaginary unit.
constexpr std::complex<double> kI{0.0, 1.0};

// Euler-Mascheroni constant.
inline constexpr double kEulerGamma = 0.57721566490153286061;

// e^z E1(z) for complex z != 0, E1 the exponential integral on its principal branch (cut along the negative real axis;
// on the cut the value of the upper side, Im z = +0). Power series, continued fraction or asymptotic series by region
// (special_functions.cpp); relative accuracy 1e-8 or better (tested against the Laplace integral). Throws
// marops::Error(usage) for z = 0.
std::complex<double> exp_e1(std::complex<double> z);
// The same with e^z supplied by the caller (who often has it already).
std::complex<double> exp_e1(std::complex<double> z, std::complex<double> exp_z);

// Gauss-Legendre nodes and weights on [-1, 1] for n points (n >= 1), computed once per n and cached.
struct GaussRule {
  std::vector<double> nodes;
  std::vector<double> weights;
};
const GaussRule& gauss_legendre(int points);

}  // namespace marops::models::hydro
