#pragma once
// Strip theory at zero forward speed after Salvesen, Tuck & Faltinsen (1970) (docs/models/hydrodynamics.md, "Strip
// theory"): the hull's 6x6 added mass and damping and its wave excitation (Froude-Krylov plus diffraction in the
// Haskind form with the sectional radiation potentials) from 2-D sections solved by the close-fit panel method.
//
// Axes (the same as WAMIT's): x forward, y to port, z up, origin on the still waterline; degrees of freedom
// 0 surge, 1 sway, 2 heave, 3 roll, 4 pitch, 5 yaw (rotations right-handed about x, y, z: positive pitch is bow down,
// positive yaw bow to port). Forces in N, moments in N m, about the origin. Time factor e^{i omega t}: a motion
// xi_j(t) = Re[xi_j e^{i omega t}] feels the radiation force -(-omega^2 A_ij + i omega B_ij) xi_j.
// Waves: heading beta is the direction the waves travel TO, anticlockwise from +x towards +y (0 following seas,
// pi/2 waves travelling from starboard to port, pi head seas); unit-amplitude incident wave
//   zeta(x, y, t) = Re[e^{i (omega t - k x cos(beta) - k y sin(beta))}],  k = omega^2 / g,
// and the exciting force Re[X_j e^{i omega t}] per metre of wave amplitude: X_j's phase is relative to the wave crest
// at the origin. Surge is not computed by strip theory: row and column 0 are zero (see the docs).
//
// Forward speed U along +x (docs/models/hydrodynamics.md, "Forward speed"): the hull oscillates at the encounter
// frequency omega_e = omega - k U cos(beta). added_mass and damping stay the zero-speed sums of the sectional
// coefficients at the listed frequency, read as an encounter frequency; the speed terms follow from them by
// seakeeping::with_forward_speed (applied by the caller, after making the zero-speed sums symmetric). The excitation
// at U != 0 uses per (omega, beta) the sections' radiation potentials at omega_e and STF's diffraction moment arm
// x + U / (i omega_e) for pitch and yaw; Froude-Krylov is unchanged. No transom terms.
#include <complex>
#include <vector>

#include <Eigen/Core>

#include "marops/models/hydro/section_bem.hpp"

namespace marops::models::hydro {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6cd = Eigen::Matrix<std::complex<double>, 6, 1>;

struct Station {
  double x = 0.0;  // m, positive forward of the origin
  // Half contour in (y, z) as for SectionContour, keel to waterline; empty for a station with no section (an end).
  std::vector<Eigen::Vector2d> contour;
};

struct StripTheoryInput {
  std::vector<Station> stations;  // x strictly increasing; integrals by the trapezoidal rule over them
  double rho = 1025.0;            // kg/m^3
  double g = 9.81;                // m/s^2
  std::vector<double> omegas;     // rad/s, each > 0
  std::vector<double> headings;   // rad, beta as above
  int panels_per_section = 24;    // each contour refined to this many panels (0: the given points as panels)
  BemOptions bem;
  double speed_m_s = 0.0;  // forward speed along +x; 0: exactly the zero-speed computation
  // |omega_e| is raised to at least this (sign kept, + at 0): strip theory has no meaning as omega_e -> 0, where the
  // 2-D heave potential diverges; reached only in following and quartering seas at speed.
  double min_encounter_frequency_rad_s = 0.05;
};

struct StripTheoryResult {
  std::vector<double> omegas;
  std::vector<double> headings;
  std::vector<Matrix6d> added_mass;  // per omega
  std::vector<Matrix6d> damping;     // per omega
  Matrix6d added_mass_infinite = Matrix6d::Zero();
  // [omega index][heading index]
  std::vector<std::vector<Vector6cd>> froude_krylov;
  std::vector<std::vector<Vector6cd>> diffraction;
  // The 2-D coefficients behind the sums: [station index][omega index] (all zero for a station without a section).
  std::vector<std::vector<SectionCoefficients>> section_coefficients;
  // At U != 0 only (empty at zero speed): [omega index][heading index] the encounter frequency (after the lower
  // bound of min_encounter_frequency_rad_s) and the zero-speed sums A0, B0 at |omega_e|, for the motions.
  std::vector<std::vector<double>> encounter_frequency;
  std::vector<std::vector<Matrix6d>> encounter_added_mass;
  std::vector<std::vector<Matrix6d>> encounter_damping;
  Vector6cd excitation(std::size_t omega_index, std::size_t heading_index) const {
    return froude_krylov[omega_index][heading_index] + diffraction[omega_index][heading_index];
  }
};

// Throws marops::Error(config) naming the station and the problem for an invalid contour, stations not increasing in
// x, fewer than two stations, or a frequency <= 0.
StripTheoryResult strip_theory(const StripTheoryInput& input);

}  // namespace marops::models::hydro
