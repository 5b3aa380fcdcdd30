#pragma once
// Lewis forms (docs/models/hydrodynamics.md, "Lewis forms"): the two-parameter conformal map of the unit circle
//   y + i z = -i M (zeta - a1 / zeta + a3 / zeta^3),  zeta = e^{i theta},
// i.e. y = M ((1 + a1) sin(theta) - a3 sin(3 theta)), z = -M ((1 - a1) cos(theta) + a3 cos(3 theta)), theta = 0 at the
// keel and pi/2 at the waterline; half-beam b = M (1 + a1 + a3), draft T = M (1 - a1 + a3), full section area
// A = (pi / 2) M^2 (1 - a1^2 - 3 a3^2).
#include "marops/models/hydro/section.hpp"

namespace marops::models::hydro {

struct LewisSection {
  double half_beam = 0.0;  // b, m
  double draft = 0.0;      // T, m
  double a1 = 0.0;
  double a3 = 0.0;
  double scale = 0.0;  // M, m
};

// The Lewis form with half-beam b, draft T and full section area A (all > 0). Throws marops::Error(config) naming the
// values when no Lewis form has them (area coefficient A / (2 b T) outside what the map can reach, or a contour that
// would loop).
LewisSection lewis_section(double half_beam, double draft, double area);

// The map for given coefficients (scale from the half-beam).
LewisSection lewis_from_coefficients(double half_beam, double a1, double a3);

// Points of the half contour at equal steps of theta, keel to waterline.
SectionContour lewis_contour(const LewisSection& lewis, int panels);

}  // namespace marops::models::hydro
