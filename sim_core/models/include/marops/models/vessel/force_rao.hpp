#pragma once
// First-order wave-excitation force RAOs (per unit wave amplitude; N/m for surge, sway, heave, N m/m for roll, pitch,
// yaw; body axes at the CG), tabulated over frequency x relative heading x DOF, complex.
//
// Relative heading beta: the direction the waves PROPAGATE, relative to the bow, clockwise (towards starboard):
// 0 following sea, pi/2 waves travelling to starboard (coming from port), pi head sea, 3 pi/2 coming from starboard.
// Phase reference: the CG; force(t) = Re{F a exp(i(omega t + phase_at_cg))} with the wave elevation at the CG
// a cos(omega t + phase_at_cg).
//
// CSV format (docs/models/vessel.md): '#' comment lines, one header line, then rows
//   omega_rad_s, beta_rad, re_surge, im_surge, re_sway, im_sway, re_heave, im_heave, re_roll, im_roll,
//   re_pitch, im_pitch, re_yaw, im_yaw
// over a full rectangular grid (every omega with every beta), omega and beta increasing, beta in [0, 2 pi).
// Interpolation of the real and imaginary parts: linear and clamped in omega, cubic Hermite in beta with Catmull-Rom
// tangents (C1, periodic).
#include <complex>
#include <string>
#include <vector>

#include "marops/core/math/constants.hpp"
#include "marops/models/gunnerus_defaults.hpp"

namespace marops::models {

class ForceRaoTable {
 public:
  std::vector<double> omegas;    // rad/s, increasing
  std::vector<double> headings;  // rad in [0, 2 pi), increasing
  std::vector<double> values;    // [omega][heading][dof][re, im]

  bool empty() const { return omegas.empty(); }
  double& re(std::size_t iw, std::size_t ih, int dof) { return values[((iw * headings.size() + ih) * 6 + dof) * 2]; }
  double& im(std::size_t iw, std::size_t ih, int dof) { return values[((iw * headings.size() + ih) * 6 + dof) * 2 + 1]; }
  double re(std::size_t iw, std::size_t ih, int dof) const { return values[((iw * headings.size() + ih) * 6 + dof) * 2]; }
  double im(std::size_t iw, std::size_t ih, int dof) const { return values[((iw * headings.size() + ih) * 6 + dof) * 2 + 1]; }
  void resize(std::size_t n_omega, std::size_t n_heading) { values.assign(n_omega * n_heading * 12, 0.0); }

  // Interpolated RAO at (omega, beta): out[2 dof] = re, out[2 dof + 1] = im, for 6 DOF. With slope and curvature:
  // also its first and second derivatives d/d(beta) in the same layout (the slope is continuous in beta; inside a
  // heading interval value + slope d + curvature d^2 / 2 is the interpolation at beta + d to third order in d).
  void interpolate(double omega, double beta, double* out, double* slope = nullptr, double* curvature = nullptr) const;
  // Interpolated in omega only, at every tabulated heading: out[ih * 12 + 2 dof + {0,1}] (size headings * 12).
  void interpolate_frequency(double omega, double* out) const;
};

ForceRaoTable load_force_rao_csv(const std::string& path);
void save_force_rao_csv(const ForceRaoTable& table, const std::string& path, const std::string& comment);

// The closed-form Froude-Krylov force on an equivalent box (Jensen, Mansour and Olsen 2004 approach): length
// waterplane_area / beam, the given beam, depth displaced_volume / waterplane_area below the actual waterline,
// centred at midship; deep water; pressure of the incident wave integrated over bottom, sides and ends. Roll and
// pitch rows are scaled so that their long-wave limits equal C44 k a and C55 k a of the model's own restoring.
// Defaults: R/V Gunnerus after 2019 (the vessel model's defaults).
struct BoxHull {
  double lpp = 33.90, beam = 9.60, draught = 2.786;
  double displaced_volume = 560.12, waterplane_area = 282.05;
  double lcg_rel_ap = gunnerus_defaults::cg_m[0], vcg_rel_bl = gunnerus_defaults::cg_m[2];
  double water_density = 1025.0, gravity = math::default_gravity_m_s2;
  double restoring_roll = 0.0, restoring_pitch = 0.0;  // N m/rad; 0: no long-wave scaling
};
ForceRaoTable box_froude_krylov_rao(const BoxHull& hull, const std::vector<double>& omegas,
                                    const std::vector<double>& headings);
// The default grid: 0.05 .. 3.0 rad/s (60 values) x 0 .. 350 deg step 10 deg.
std::vector<double> default_rao_omegas();
std::vector<double> default_rao_headings();

}  // namespace marops::models
