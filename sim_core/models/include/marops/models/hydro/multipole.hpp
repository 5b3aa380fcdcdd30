#pragma once
// Ursell-Tasai multipole solution for Lewis sections in deep water at zero speed (docs/models/hydrodynamics.md,
// "Multipoles"); for a1 = a3 = 0 it is Ursell's (1949) solution for the semicircle. Written independently of the
// panel method (its own wave-source series) as the reference the panel method is tested against. Same conventions and
// outputs as SectionBem (section_bem.hpp): time factor e^{i omega t}, per unit length, about the waterline point.
#include <complex>

#include <Eigen/Core>

#include "marops/models/hydro/lewis.hpp"
#include "marops/models/hydro/section_bem.hpp"

namespace marops::models::hydro {

struct MultipoleOptions {
  int terms = 16;        // multipoles besides the wave source (or wave dipole)
  int collocation = 80;  // least-squares points on the half contour
};

struct MultipoleSolution {
  SectionCoefficients coefficients;
  // phi_j -> far_field(j, 0) e^{Kz - iKy} for y -> +inf, far_field(j, 1) e^{Kz + iKy} for y -> -inf.
  Eigen::Matrix<std::complex<double>, 3, 2> far_field;
  // Largest residual of the normal-velocity condition at the collocation points (per unit velocity).
  double max_residual = 0.0;
};

// Valid for moderate K b (up to about 3 with the default terms). Throws marops::Error(usage) for omega <= 0.
MultipoleSolution lewis_multipole(const LewisSection& lewis, double omega, double rho, double g,
                                  MultipoleOptions options = {});

}  // namespace marops::models::hydro
