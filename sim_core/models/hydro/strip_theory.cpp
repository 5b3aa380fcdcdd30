#include "marops/models/hydro/strip_theory.hpp"

#include <cmath>
#include <memory>

#include "marops/core/error.hpp"

namespace marops::models::hydro {

namespace {

using cd = std::complex<double>;

// Indices of the 6-DOF vectors.
constexpr int kDofSway = 1;
constexpr int kDofHeave = 2;
constexpr int kDofRoll = 3;
constexpr int kDofPitch = 4;
constexpr int kDofYaw = 5;

// Adds a station's 2-D matrix (per unit length, times its trapezoidal weight) into the 6x6 matrix:
// pitch moves a section by -x in heave, yaw by +x in sway.
void add_section(Matrix6d& m, const Eigen::Matrix3d& s, double x, double weight) {
  const double ss = s(kSway, kSway), sr = s(kSway, kRoll), rs = s(kRoll, kSway), rr = s(kRoll, kRoll);
  const double hh = s(kHeave, kHeave);
  m(kDofSway, kDofSway) += weight * ss;
  m(kDofSway, kDofRoll) += weight * sr;
  m(kDofRoll, kDofSway) += weight * rs;
  m(kDofRoll, kDofRoll) += weight * rr;
  m(kDofSway, kDofYaw) += weight * x * ss;
  m(kDofYaw, kDofSway) += weight * x * ss;
  m(kDofRoll, kDofYaw) += weight * x * rs;
  m(kDofYaw, kDofRoll) += weight * x * sr;
  m(kDofYaw, kDofYaw) += weight * x * x * ss;
  m(kDofHeave, kDofHeave) += weight * hh;
  m(kDofHeave, kDofPitch) += -weight * x * hh;
  m(kDofPitch, kDofHeave) += -weight * x * hh;
  m(kDofPitch, kDofPitch) += weight * x * x * hh;
}

}  // namespace

StripTheoryResult strip_theory(const StripTheoryInput& input) {
  const auto n_st = input.stations.size();
  if (n_st < 2) throw_config("strip theory: needs at least 2 stations, got " + std::to_string(n_st));
  for (std::size_t k = 1; k < n_st; ++k) {
    if (!(input.stations[k].x > input.stations[k - 1].x)) {
      throw_config("strip theory: station x must increase, station " + std::to_string(k) + " has x = " +
                   std::to_string(input.stations[k].x) + " m after " + std::to_string(input.stations[k - 1].x) + " m");
    }
  }
  for (std::size_t i = 0; i < input.omegas.size(); ++i) {
    if (!(input.omegas[i] > 0.0)) {
      throw_config("strip theory: frequency " + std::to_string(i) + " is " + std::to_string(input.omegas[i]) +
                   " rad/s, expected > 0");
    }
  }

  // Sections (none where the contour is empty) and trapezoidal weights.
  std::vector<std::unique_ptr<SectionBem>> sections(n_st);
  std::vector<double> weight(n_st, 0.0);
  for (std::size_t k = 0; k < n_st; ++k) {
    const Station& st = input.stations[k];
    if (k > 0) weight[k] += 0.5 * (st.x - input.stations[k - 1].x);
    if (k + 1 < n_st) weight[k] += 0.5 * (input.stations[k + 1].x - st.x);
    if (st.contour.empty()) continue;
    try {
      SectionContour contour(st.contour);
      const int segments = static_cast<int>(contour.points().size()) - 1;
      if (input.panels_per_section > 0) contour = contour.refined(std::max(input.panels_per_section, segments));
      sections[k] = std::make_unique<SectionBem>(contour, input.rho, input.g, input.bem);
    } catch (const Error& e) {
      throw_config("strip theory: station " + std::to_string(k) + " (x = " + std::to_string(st.x) +
                   " m): " + e.what());
    }
  }

  StripTheoryResult out;
  out.omegas = input.omegas;
  out.headings = input.headings;
  for (std::size_t k = 0; k < n_st; ++k) {
    if (sections[k]) {
      add_section(out.added_mass_infinite, sections[k]->infinite_frequency_added_mass(), input.stations[k].x,
                  weight[k]);
    }
  }
  const auto n_w = input.omegas.size();
  const auto n_h = input.headings.size();
  out.added_mass.assign(n_w, Matrix6d::Zero());
  out.damping.assign(n_w, Matrix6d::Zero());
  out.froude_krylov.assign(n_w, std::vector<Vector6cd>(n_h, Vector6cd::Zero()));
  out.diffraction.assign(n_w, std::vector<Vector6cd>(n_h, Vector6cd::Zero()));
  out.section_coefficients.assign(n_st, std::vector<SectionCoefficients>(n_w));
  for (std::size_t k = 0; k < n_st; ++k) {
    for (std::size_t i = 0; i < n_w; ++i) out.section_coefficients[k][i].omega = input.omegas[i];
  }
  for (std::size_t k = 0; k < n_st; ++k) {
    if (!sections[k]) continue;
    const double x = input.stations[k].x;
    for (std::size_t i = 0; i < n_w; ++i) {
      const double omega = input.omegas[i];
      const double wavenumber = omega * omega / input.g;
      const RadiationSolution rad = sections[k]->solve(omega);
      out.section_coefficients[k][i] = rad.coefficients;
      add_section(out.added_mass[i], rad.coefficients.added_mass, x, weight[k]);
      add_section(out.damping[i], rad.coefficients.damping, x, weight[k]);
      for (std::size_t h = 0; h < n_h; ++h) {
        const double beta = input.headings[h];
        const SectionExcitation f = sections[k]->excitation(rad, std::sin(beta));
        // The incident wave's phase at the station, e^{-i k x cos(beta)}.
        const cd phase = std::exp(cd(0.0, -wavenumber * x * std::cos(beta))) * weight[k];
        for (int part = 0; part < 2; ++part) {
          const Eigen::Vector3cd& s = part == 0 ? f.froude_krylov : f.diffraction;
          Vector6cd& X = part == 0 ? out.froude_krylov[i][h] : out.diffraction[i][h];
          X(kDofSway) += phase * s(kSway);
          X(kDofHeave) += phase * s(kHeave);
          X(kDofRoll) += phase * s(kRoll);
          X(kDofPitch) += -x * phase * s(kHeave);
          X(kDofYaw) += x * phase * s(kSway);
        }
      }
    }
  }
  return out;
}

}  // namespace marops::models::hydro
