#include "marops/models/hydro/roll_damping.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "marops/core/error.hpp"
#include "marops/core/math/constants.hpp"
#include "marops/models/hydro/lewis.hpp"
#include "marops/models/hydro/special_functions.hpp"

namespace marops::models::hydro {

namespace {

// Kato's Reynolds number of roll, 3.22 r^2 phi_a^2 / (T nu) with T = 2 pi / w: 3.22 / (2 pi) = 0.512.
constexpr double kKatoReynolds = 3.22 / (2.0 * math::pi);

// The Lewis form of the section, or, when none has its area coefficient (too full or too fine for the map at this
// beam-draught ratio), the one nearest to it: bisection on sigma towards the ellipse sigma = pi / 4, which every
// beam-draught ratio reaches.
LewisSection nearest_lewis(double b, double d, double sigma, double& used_sigma) {
  const auto attempt = [&](double s, LewisSection& out) {
    try {
      out = lewis_section(b, d, 2.0 * b * d * s);
      return true;
    } catch (const Error&) {
      return false;
    }
  };
  LewisSection l;
  if (attempt(sigma, l)) {
    used_sigma = sigma;
    return l;
  }
  double bad = sigma, good = 0.25 * math::pi;
  if (!attempt(good, l)) throw_config("roll damping: no Lewis form for half-beam " + std::to_string(b) + " m, draft " +
                                      std::to_string(d) + " m");
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (bad + good);
    LewisSection m;
    if (attempt(mid, m)) {
      good = mid;
      l = m;
    } else {
      bad = mid;
    }
  }
  used_sigma = good;
  return l;
}

double lewis_radius(const LewisSection& l, double psi) {
  return l.scale * std::hypot((1.0 + l.a1) * std::sin(psi) - l.a3 * std::sin(3.0 * psi),
                              (1.0 - l.a1) * std::cos(psi) + l.a3 * std::cos(3.0 * psi));
}

}  // namespace

double kato_friction_coefficient(double re) {
  if (!(re > 0.0)) throw_usage("kato_friction_coefficient: Reynolds number must be > 0, got " + std::to_string(re));
  return 1.328 / std::sqrt(re) + 0.014 * std::pow(re, -0.114);
}

SectionEddy section_eddy(double half_beam_m, double draft_m, double area_m2, double og_m) {
  if (!(half_beam_m > 0.0) || !(draft_m > 0.0) || !(area_m2 > 0.0)) {
    std::ostringstream m;
    m << "roll damping: section half-beam " << half_beam_m << " m, draft " << draft_m << " m, area " << area_m2
      << " m^2: all must be > 0";
    throw_config(m.str());
  }
  if (!(og_m < draft_m)) {
    std::ostringstream m;
    m << "roll damping: the roll axis " << og_m << " m below the waterline is not above the keel of a section of draft "
      << draft_m << " m";
    throw_config(m.str());
  }
  SectionEddy s;
  const double b = half_beam_m, d = draft_m;
  s.half_beam_m = b;
  s.draft_m = d;
  s.area_coefficient = area_m2 / (2.0 * b * d);
  // A section fuller than its waterline rectangle (a bulb: wider below the waterline than at it) lies outside the
  // formula's range (f2 diverges for sigma > 1): it is taken as the rectangle, sigma = 1, with a sharp bilge.
  const double sigma = std::min(s.area_coefficient, 1.0);
  const double h0 = b / d;
  const LewisSection l = nearest_lewis(b, d, sigma, s.lewis_sigma);  // sigma: the clamped value
  s.a1 = l.a1;
  s.a3 = l.a3;

  // Bilge radius of the section with a vertical side, a flat bottom and a quarter-circle bilge of the same area:
  // 2 b d - (4 - pi) R^2 / 2 = A, limited by the draught (H0 >= 1) or the half-beam.
  const double r_bilge = sigma < 1.0 ? 2.0 * d * std::sqrt(h0 * (sigma - 1.0) / (math::pi - 4.0)) : 0.0;
  s.bilge_radius_m = (r_bilge < d && r_bilge < b) ? r_bilge : (h0 >= 1.0 ? d : b);

  // The point of the Lewis contour farthest from the origin: the keel (psi = 0) or the turn of the bilge.
  double psi = 0.0;
  s.r_max_m = lewis_radius(l, 0.0);
  if (l.a3 != 0.0) {
    const double c = l.a1 * (1.0 + l.a3) / (4.0 * l.a3);
    if (std::fabs(c) <= 1.0) {
      const double psi2 = 0.5 * std::acos(c);
      const double r2 = lewis_radius(l, psi2);
      if (r2 > s.r_max_m) {
        s.r_max_m = r2;
        psi = psi2;
      }
    }
  }
  const double a1 = l.a1, a3 = l.a3;
  const double h = 1.0 + a1 * a1 + 9.0 * a3 * a3 + 2.0 * a1 * (1.0 - 3.0 * a3) * std::cos(2.0 * psi) -
                   6.0 * a3 * std::cos(4.0 * psi);
  const double a = -2.0 * a3 * std::cos(5.0 * psi) + a1 * (1.0 - a3) * std::cos(3.0 * psi) +
                   ((6.0 - 3.0 * a1) * a3 * a3 + (a1 * a1 - 3.0 * a1) * a3 + a1 * a1) * std::cos(psi);
  const double bb = -2.0 * a3 * std::sin(5.0 * psi) + a1 * (1.0 - a3) * std::sin(3.0 * psi) +
                    ((6.0 + 3.0 * a1) * a3 * a3 + (3.0 * a1 + a1 * a1) * a3 + a1 * a1) * std::sin(psi);
  // Velocity ratio gamma (largest to mean speed on the hull) with the axis depth folded into H0' and sigma'.
  const double og_d = og_m / d;
  const double h0p = h0 / (1.0 - og_d);
  const double sigma_p = std::max((sigma - og_d) / (1.0 - og_d), 1e-9);
  const double f3 = 1.0 + 4.0 * std::exp(-1.65e5 * (1.0 - sigma) * (1.0 - sigma));
  s.velocity_ratio = std::sqrt(math::pi) * f3 * (s.r_max_m + 2.0 * l.scale / h * std::hypot(a, bb)) /
                     (2.0 * d * (1.0 - og_d) * std::sqrt(h0p * sigma_p));
  const double g = s.velocity_ratio;
  s.pressure_coefficient = 0.5 * (0.87 * std::exp(-g) - 4.0 * std::exp(-0.187 * g) + 3.0);
  const double f1 = 0.5 * (1.0 + std::tanh(20.0 * (sigma - 0.7)));
  const double sp = std::sin(math::pi * sigma);
  const double f2 = 0.5 * (1.0 - std::cos(math::pi * sigma)) - 1.5 * (1.0 - std::exp(-5.0 * (1.0 - sigma))) * sp * sp;
  const double rd = s.bilge_radius_m / d;
  const double lever = (1.0 - f1 * rd) * (1.0 - og_d - f1 * rd) + f2 * (h0 - f1 * rd) * (h0 - f1 * rd);
  // The fit of C_P goes slightly negative for gamma < 1 (no separation): the coefficient is then zero.
  s.eddy_coefficient = std::max(0.0, (s.r_max_m / d) * (s.r_max_m / d) * lever * s.pressure_coefficient);
  return s;
}

double RollDamping::friction(double omega, double roll_amplitude) const {
  if (!(omega > 0.0)) return 0.0;
  // (4 / 3 pi) rho w phi_a r^3 C_f per unit area; the laminar part written without phi_a (its limit phi_a -> 0).
  double sum = 0.0;
  for (const auto& p : friction_points) {
    const double r = p.x(), ds = p.y();
    double v = 1.328 * r * r * std::sqrt(omega * nu / kKatoReynolds);
    if (roll_amplitude > 0.0 && r > 0.0) {
      const double re = kKatoReynolds * (r * roll_amplitude) * (r * roll_amplitude) * omega / nu;
      v += 0.014 * std::pow(re, -0.114) * r * r * r * omega * roll_amplitude;
    }
    sum += v * ds;
  }
  return 4.0 / (3.0 * math::pi) * rho * sum;
}

double RollDamping::eddy(double omega, double roll_amplitude) const {
  return 8.0 / (3.0 * math::pi) * omega * roll_amplitude * eddy_quadratic_kg_m2;
}

RollDamping ikeda_roll_damping(const RollDampingInput& in) {
  if (!(in.water_density_kg_m3 > 0.0) || !(in.kinematic_viscosity_m2_s > 0.0))
    throw_config("roll damping: water density and kinematic viscosity must be > 0");
  if (in.stations.size() < 2) throw_config("roll damping: needs at least two stations");
  RollDamping out;
  out.rho = in.water_density_kg_m3;
  out.nu = in.kinematic_viscosity_m2_s;
  const std::size_t n = in.stations.size();
  // Trapezoidal weights over the stations.
  std::vector<double> wx(n, 0.0);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double dx = in.stations[k + 1].x_m - in.stations[k].x_m;
    if (!(dx > 0.0)) throw_config("roll damping: stations must increase in x (station " + std::to_string(k + 1) + ")");
    wx[k] += 0.5 * dx;
    wx[k + 1] += 0.5 * dx;
  }
  const GaussRule& gauss = gauss_legendre(4);
  const Eigen::Vector2d axis(0.0, -in.roll_axis_depth_m);
  double girth_moment = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto& st = in.stations[k];
    out.station_x_m.push_back(st.x_m);
    const auto& c = st.contour;
    if (c.size() < 2) throw_config("roll damping: station " + std::to_string(k) + " has no contour");
    const double area = seakeeping::section_area_m2(st);
    try {
      out.sections.push_back(section_eddy(c.back().x(), -c.front().y(), area, in.roll_axis_depth_m));
    } catch (const Error& e) {
      throw_config("roll damping: station " + std::to_string(k) + " at x = " + std::to_string(st.x_m) +
                   " m: " + e.what());
    }
    const SectionEddy& s = out.sections.back();
    out.eddy_quadratic_kg_m2 += wx[k] * 0.5 * out.rho * std::pow(s.draft_m, 4) * s.eddy_coefficient;
    // Both halves of the girth: Gauss points on each straight segment.
    for (std::size_t i = 0; i + 1 < c.size(); ++i) {
      const Eigen::Vector2d p0 = c[i], p1 = c[i + 1];
      const double len = (p1 - p0).norm();
      for (std::size_t q = 0; q < gauss.nodes.size(); ++q) {
        const Eigen::Vector2d p = 0.5 * (p0 + p1) + 0.5 * gauss.nodes[q] * (p1 - p0);
        const double ds = 2.0 * wx[k] * 0.5 * gauss.weights[q] * len;
        if (ds == 0.0) continue;
        const double r = (p - axis).norm();
        out.friction_points.emplace_back(r, ds);
        out.wetted_surface_m2 += ds;
        girth_moment += r * ds;
      }
    }
  }
  out.mean_radius_m = out.wetted_surface_m2 > 0.0 ? girth_moment / out.wetted_surface_m2 : 0.0;
  return out;
}

}  // namespace marops::models::hydro
