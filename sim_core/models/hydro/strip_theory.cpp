#include "marops/models/hydro/strip_theory.hpp"

#include <cmath>
#include <memory>
#include <utility>
#include <vector>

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

// Adds a station's wave force (its phase and weight in `phase`) into the 6-DOF vectors; the diffraction's pitch and
// yaw moments take the moment arm `arm` (x at zero speed, x + U / (i omega_e) at speed U).
template <typename Arm>
void add_excitation(Vector6cd& fk, Vector6cd& diff, const SectionExcitation& f, const cd& phase, double x, Arm arm) {
  for (int part = 0; part < 2; ++part) {
    const Eigen::Vector3cd& s = part == 0 ? f.froude_krylov : f.diffraction;
    Vector6cd& X = part == 0 ? fk : diff;
    X(kDofSway) += phase * s(kSway);
    X(kDofHeave) += phase * s(kHeave);
    X(kDofRoll) += phase * s(kRoll);
    if (part == 0) {
      X(kDofPitch) += -x * phase * s(kHeave);
      X(kDofYaw) += x * phase * s(kSway);
    } else {
      X(kDofPitch) += -arm * phase * s(kHeave);
      X(kDofYaw) += arm * phase * s(kSway);
    }
  }
}

// A section's radiation solution at the encounter frequency omega_e (|omega_e| solved, cached per frequency in
// `cache`): for omega_e < 0 the potentials are the complex conjugates (the radiation condition of e^{i omega_e t}).
RadiationSolution encounter_solution(const SectionBem& section, double omega_e,
                                     std::vector<std::pair<double, RadiationSolution>>& cache) {
  const double w = std::fabs(omega_e);
  const RadiationSolution* found = nullptr;
  for (const auto& [key, sol] : cache) {
    if (std::fabs(key - w) <= 1e-12 * w) found = &sol;
  }
  if (!found) {
    cache.emplace_back(w, section.solve(w));
    found = &cache.back().second;
  }
  RadiationSolution out = *found;
  if (omega_e < 0.0) {
    out.coefficients.omega = omega_e;
    out.potential = out.potential.conjugate().eval();
    out.far_field = out.far_field.conjugate().eval();
  }
  return out;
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
  const double speed = input.speed_m_s;
  if (!std::isfinite(speed) || !(input.min_encounter_frequency_rad_s > 0.0))
    throw_config("strip theory: the speed must be finite and the lowest encounter frequency > 0 rad/s, got " +
                 std::to_string(speed) + " m/s and " + std::to_string(input.min_encounter_frequency_rad_s) + " rad/s");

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
  if (speed != 0.0) {
    out.encounter_frequency.assign(n_w, std::vector<double>(n_h, 0.0));
    out.encounter_added_mass.assign(n_w, std::vector<Matrix6d>(n_h, Matrix6d::Zero()));
    out.encounter_damping.assign(n_w, std::vector<Matrix6d>(n_h, Matrix6d::Zero()));
    for (std::size_t i = 0; i < n_w; ++i) {
      for (std::size_t h = 0; h < n_h; ++h) {
        const double omega = input.omegas[i];
        double we = omega - omega * omega / input.g * speed * std::cos(input.headings[h]);
        if (std::fabs(we) < input.min_encounter_frequency_rad_s)
          we = we < 0.0 ? -input.min_encounter_frequency_rad_s : input.min_encounter_frequency_rad_s;
        out.encounter_frequency[i][h] = we;
      }
    }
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
      std::vector<std::pair<double, RadiationSolution>> cache;  // at speed: solutions per |omega_e|
      for (std::size_t h = 0; h < n_h; ++h) {
        const double beta = input.headings[h];
        // The incident wave's phase at the station, e^{-i k x cos(beta)}.
        const cd phase = std::exp(cd(0.0, -wavenumber * x * std::cos(beta))) * weight[k];
        if (speed == 0.0) {
          const SectionExcitation f = sections[k]->excitation(rad, std::sin(beta));
          add_excitation(out.froude_krylov[i][h], out.diffraction[i][h], f, phase, x, x);
          continue;
        }
        const double we = out.encounter_frequency[i][h];
        const RadiationSolution rad_e = encounter_solution(*sections[k], we, cache);
        add_section(out.encounter_added_mass[i][h], rad_e.coefficients.added_mass, x, weight[k]);
        add_section(out.encounter_damping[i][h], rad_e.coefficients.damping, x, weight[k]);
        const SectionExcitation f = sections[k]->excitation(rad_e, omega, std::sin(beta));
        // STF: the pressure -rho (i omega_e - U d/dx) phi_7 integrated by parts along the hull (no transom).
        add_excitation(out.froude_krylov[i][h], out.diffraction[i][h], f, phase, x, x + speed / cd(0.0, we));
      }
    }
  }
  return out;
}

}  // namespace marops::models::hydro
