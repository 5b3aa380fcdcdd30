#pragma once
// Viscous roll damping of a bare hull at zero forward speed by Ikeda's component method (docs/models/hydrodynamics.md,
// "Viscous roll damping"; Ikeda, Himeno & Tanaka 1978; Himeno 1981), from the hull's sections:
//   - skin friction (Kato 1958, with the Reynolds number of the roll motion), integrated over the wetted girth of
//     each section: equivalent linear B_F(w, phi_a) = (4 / 3 pi) rho w phi_a int r^3 C_f(Re(r)) dS,
//     C_f = 1.328 Re^-1/2 + 0.014 Re^-0.114, Re = 0.512 (r phi_a)^2 w / nu, r the distance from the roll axis;
//   - eddy making (Ikeda's sectional formula with the Lewis form of each section): the roll moment per unit length
//     -1/2 rho d^4 C_R |p| p, i.e. a quadratic coefficient B_q = int 1/2 rho d^4 C_R dx, whose equivalent linear
//     damping is (8 / 3 pi) w phi_a B_q;
//   - lift: zero at zero speed; bilge keels: none (the hull has none in our data); wave (radiation) damping: strip
//     theory's B44, not here (it would be counted twice).
// Section coordinates as seakeeping::Station: y to starboard, z up from the still waterline, keel to waterline.
#include <Eigen/Core>
#include <vector>

#include "marops/models/seakeeping/hull_sections.hpp"

namespace marops::models::hydro {

// Kato's skin-friction coefficient of a surface oscillating with Reynolds number re > 0 (laminar plus turbulent part).
double kato_friction_coefficient(double re);

// Ikeda's eddy-making coefficient of one section, with what it is computed from.
struct SectionEddy {
  double half_beam_m = 0.0;        // b at the waterline
  double draft_m = 0.0;            // d, keel to waterline
  double area_coefficient = 0.0;   // sigma = A / (2 b d) of the section
  double lewis_sigma = 0.0;        // sigma of the Lewis form used: min(sigma, 1), or the nearest a Lewis form reaches
  double a1 = 0.0, a3 = 0.0;       // Lewis coefficients
  double bilge_radius_m = 0.0;     // R from b, d and sigma (a quarter circle joining a vertical side and a flat bottom)
  double r_max_m = 0.0;            // largest distance of the Lewis contour from the waterline centre
  double velocity_ratio = 0.0;     // gamma: largest to mean flow speed on the hull
  double pressure_coefficient = 0.0;  // C_P(gamma)
  double eddy_coefficient = 0.0;      // C_R (>= 0)
};

// The eddy coefficient of a section of half-beam b, draft d and area A, rolling about an axis at depth og_m below
// the waterline (negative above it). Throws Error(config) for non-positive b, d or A, or og_m >= d.
SectionEddy section_eddy(double half_beam_m, double draft_m, double area_m2, double og_m);

struct RollDampingInput {
  std::vector<seakeeping::Station> stations;  // aft to forward; integrals by the trapezoidal rule over them
  double roll_axis_depth_m = 0.0;             // OG: depth of the roll axis (through G) below the waterline
  double water_density_kg_m3 = 1025.0;
  double kinematic_viscosity_m2_s = 1.19e-6;  // sea water at 15 deg C (ITTC)
};

struct RollDamping {
  double rho = 1025.0;
  double nu = 1.19e-6;
  double wetted_surface_m2 = 0.0;    // S, both sides
  double mean_radius_m = 0.0;        // int r dS / S (Ikeda's r_f)
  double eddy_quadratic_kg_m2 = 0.0;  // B_q: roll moment -B_q |p| p
  std::vector<double> station_x_m;
  std::vector<SectionEddy> sections;  // per station
  // Girth points for the friction integral: distance r from the roll axis and the surface element dS (m^2).
  std::vector<Eigen::Vector2d> friction_points;

  // Equivalent linear damping (N m s) of roll p = w phi_a cos(w t): the same energy per cycle.
  double friction(double omega, double roll_amplitude) const;
  double eddy(double omega, double roll_amplitude) const;
  double equivalent_linear(double omega, double roll_amplitude) const {
    return friction(omega, roll_amplitude) + eddy(omega, roll_amplitude);
  }
};

// Throws Error(config) naming the station for an invalid contour or a roll axis below a section's keel.
RollDamping ikeda_roll_damping(const RollDampingInput& input);

}  // namespace marops::models::hydro
