#include "marops/models/hydro/lewis.hpp"

#include <cmath>
#include <sstream>

#include "marops/core/error.hpp"
#include "marops/core/math/constants.hpp"

namespace marops::models::hydro {

namespace {

Eigen::Vector2d lewis_point(const LewisSection& l, double theta) {
  return {l.scale * ((1.0 + l.a1) * std::sin(theta) - l.a3 * std::sin(3.0 * theta)),
          -l.scale * ((1.0 - l.a1) * std::cos(theta) + l.a3 * std::cos(3.0 * theta))};
}
}  // namespace

LewisSection lewis_from_coefficients(double half_beam, double a1, double a3) {
  LewisSection l;
  l.half_beam = half_beam;
  l.a1 = a1;
  l.a3 = a3;
  l.scale = half_beam / (1.0 + a1 + a3);
  l.draft = l.scale * (1.0 - a1 + a3);
  return l;
}

LewisSection lewis_section(double half_beam, double draft, double area) {
  std::ostringstream what;
  what << "Lewis form for half-beam " << half_beam << " m, draft " << draft << " m, area " << area << " m^2";
  if (!(half_beam > 0.0) || !(draft > 0.0) || !(area > 0.0)) throw_config(what.str() + ": all three must be > 0");
  // Beam-draft ratio H = B / (2 T) = b / T and area coefficient sigma = A / (B T); from b / T and A (Journee & Adegeest
  // 2003, ch. 3): C1 = 3 + 4 sigma / pi + (1 - 4 sigma / pi) ((H - 1) / (H + 1))^2,
  // a3 = (-C1 + 3 + sqrt(9 - 2 C1)) / C1, a1 = (1 + a3) (H - 1) / (H + 1).
  const double H = half_beam / draft;
  const double sigma = area / (2.0 * half_beam * draft);
  const double r = (H - 1.0) / (H + 1.0);
  const double c1 = 3.0 + 4.0 * sigma / math::pi + (1.0 - 4.0 * sigma / math::pi) * r * r;
  if (9.0 - 2.0 * c1 < 0.0) {
    throw_config(what.str() + ": area coefficient A / (2 b T) = " + std::to_string(sigma) +
                 " is too full for a Lewis form (needs 9 - 2 C1 >= 0)");
  }
  const double a3 = (-c1 + 3.0 + std::sqrt(9.0 - 2.0 * c1)) / c1;
  const double a1 = (1.0 + a3) * r;
  LewisSection l = lewis_from_coefficients(half_beam, a1, a3);
  // A conventional (non-looping) form has y >= 0 and z <= 0 along the half contour.
  for (int k = 0; k <= 200; ++k) {
    const Eigen::Vector2d p = lewis_point(l, 0.5 * math::pi * k / 200.0);
    if (p.x() < -1e-12 * half_beam || p.y() > 1e-12 * draft) {
      throw_config(what.str() + ": area coefficient " + std::to_string(sigma) +
                   " gives a looping Lewis contour (a1 = " + std::to_string(a1) + ", a3 = " + std::to_string(a3) + ")");
    }
  }
  return l;
}

SectionContour lewis_contour(const LewisSection& lewis, int panels) {
  if (panels < 1) throw_usage("lewis_contour: needs at least one panel, got " + std::to_string(panels));
  std::vector<Eigen::Vector2d> pts;
  for (int k = 0; k <= panels; ++k) pts.push_back(lewis_point(lewis, 0.5 * math::pi * k / panels));
  pts.front().x() = 0.0;
  pts.back().y() = 0.0;
  return SectionContour(pts);
}

}  // namespace marops::models::hydro
