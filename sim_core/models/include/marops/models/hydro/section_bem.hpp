#pragma once
// Frank's close-fit pulsating-source method for a symmetric section in deep water at zero speed
// (docs/models/hydrodynamics.md, "Sectional hydrodynamics"). Constant source strength on each straight panel of the
// contour and its mirror image, collocation at the panel midpoints; symmetric (heave) and antisymmetric (sway, roll)
// problems solved separately. Irregular frequencies are removed by sources on the interior free surface (the "lid",
// |y| < b, z = 0) on which the vertical velocity below the lid is required to vanish (docs: why this makes the
// interior problem, and so the solution, unique at every frequency).
//
// Conventions: time factor e^{i omega t}; body velocity Re[v e^{i omega t}]; the radiation potential phi_j per unit
// velocity has d phi_j / dn = n_j on the contour with n out of the body, n_2 = n_y, n_3 = n_z, n_4 = y n_z - z n_y
// (roll about the x axis through the waterline point y = z = 0). The radiation force on the section is
// f_i = -(i omega a_ij + b_ij) v_j with a_ij = -rho Re int phi_j n_i dl, b_ij = rho omega Im int phi_j n_i dl.
#include <array>
#include <complex>
#include <vector>

#include <Eigen/Core>

#include "marops/models/hydro/section.hpp"

namespace marops::models::hydro {

// Index of the 2-D modes in the 3x3 matrices and vectors below.
enum SectionMode : int { kSway = 0, kHeave = 1, kRoll = 2 };

// Added mass and damping per unit length about the waterline point: rows the force (sway, heave) or moment (roll),
// columns the motion. Units kg/m, kg (sway-roll), kg m (roll-roll); damping the same divided by s.
struct SectionCoefficients {
  double omega = 0.0;
  Eigen::Matrix3d added_mass = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d damping = Eigen::Matrix3d::Zero();
};

struct RadiationSolution {
  SectionCoefficients coefficients;
  // Radiation potentials at the midpoints of the half-contour panels (SectionBem::panels()), per unit velocity;
  // columns kSway, kHeave, kRoll. On the mirror half phi_3 is even, phi_2 and phi_4 odd.
  Eigen::Matrix<std::complex<double>, Eigen::Dynamic, 3> potential;
  // Far field: phi_j -> far_field(j, 0) e^{Kz - iKy} as y -> +inf, far_field(j, 1) e^{Kz + iKy} as y -> -inf.
  Eigen::Matrix<std::complex<double>, 3, 2> far_field;
};

// Wave force on a section per unit wave amplitude for the incident wave
// zeta = Re[e^{i (omega t - k y sin(beta))}] (the x-dependence e^{-i k x cos(beta)} left to the caller), split into the
// Froude-Krylov part and the diffraction part (Haskind form with the radiation potentials, as in strip theory).
struct SectionExcitation {
  Eigen::Vector3cd froude_krylov = Eigen::Vector3cd::Zero();
  Eigen::Vector3cd diffraction = Eigen::Vector3cd::Zero();
  Eigen::Vector3cd total() const { return froude_krylov + diffraction; }
};

struct BemOptions {
  bool irregular_frequency_lid = true;
  // Lid panel length relative to the mean panel length of the contour.
  double lid_panel_ratio = 2.0;
};

class SectionBem {
 public:
  // rho in kg/m^3, g in m/s^2. Precomputes everything that does not depend on the frequency.
  SectionBem(SectionContour contour, double rho, double g, BemOptions options = {});

  const SectionContour& contour() const { return contour_; }
  const std::vector<Panel>& panels() const { return panels_; }
  int lid_panel_count() const { return static_cast<int>(lid_.size()); }

  // Radiation problem at circular frequency omega > 0 (rad/s). Throws marops::Error(usage) for omega <= 0.
  RadiationSolution solve(double omega) const;

  // Added mass for omega -> infinity (phi = 0 on the free surface).
  Eigen::Matrix3d infinite_frequency_added_mass() const;
  // Added mass for omega -> 0 of the antisymmetric modes (d phi / dz = 0 on the free surface, the double body). Only
  // the sway/roll entries are filled; the heave entries are NaN (the 2-D heave added mass diverges like ln omega).
  Eigen::Matrix3d zero_frequency_added_mass() const;

  // Excitation of the incident wave of SectionExcitation from the radiation potentials (Froude-Krylov + Haskind).
  SectionExcitation excitation(const RadiationSolution& radiation, double sin_beta) const;
  // The same for a section moving with the hull (strip theory at forward speed): the incident wave has the frequency
  // omega_wave (its wavenumber k = omega_wave^2 / g in the Froude-Krylov pressure and in d phi_0 / dn), the radiation
  // potentials are those of the encounter frequency omega_e = radiation.coefficients.omega (negative when the hull
  // overtakes the waves: then the caller passes the complex conjugate of the potentials at |omega_e|). Diffraction
  // f_k^D = rho omega_e omega_wave int phi_k(omega_e) e^{kz - i k y sin beta} (n_3 - i sin(beta) n_2) dl; the
  // overload above is this with omega_wave = omega_e.
  SectionExcitation excitation(const RadiationSolution& radiation, double omega_wave, double sin_beta) const;
  // The same force for a beam sea travelling towards +y (sin beta = 1) by solving the diffraction problem directly
  // (an independent check of the Haskind form).
  Eigen::Vector3cd diffraction_excitation_direct(double omega) const;

 private:
  struct Influence;
  Influence influence(double K) const;
  Eigen::Vector3d normal_modes(const Panel& p) const;

  SectionContour contour_;
  double rho_;
  double g_;
  BemOptions options_;
  std::vector<Panel> panels_;  // half contour
  std::vector<Panel> lid_;     // half lid, y from 0 to b at z = 0
  std::vector<Panel> sources_; // panels_ then lid_
  int n_body_ = 0;
  int n_all_ = 0;
  // Frequency-independent parts: integrals of ln r1 and ln r2 over source j (m = 0 itself, m = 1 its mirror image)
  // at collocation point i: value and normal derivative (on the lid d/dz).
  std::array<Eigen::MatrixXd, 2> log1_value_, log2_value_, log1_normal_, log2_normal_;
  // Gauss points (y, z, weight * length) of each source panel and its mirror: 8, 4 and 2 points, and which rule
  // (2, 1, 0) each collocation point uses for each source.
  std::array<std::vector<std::vector<Eigen::Vector3d>>, 2> gauss_near_, gauss_mid_, gauss_far_;
  std::array<Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic>, 2> near_;
};

}  // namespace marops::models::hydro
