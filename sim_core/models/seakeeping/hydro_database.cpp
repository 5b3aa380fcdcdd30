#include "marops/models/seakeeping/hydro_database.hpp"
#include "marops/core/math/constants.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "marops/core/error.hpp"

namespace marops::models::seakeeping {
namespace {

using math::two_pi;

bool finite(const Matrix6d& m) { return m.allFinite(); }
bool finite_complex(const Vector6cd& v) { return v.real().allFinite() && v.imag().allFinite(); }

}  // namespace

const char* dof_name(int dof) {
  static const char* names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  return dof >= 0 && dof < 6 ? names[dof] : "?";
}

void HydroDatabase::validate(const std::string& what) const {
  auto fail = [&](const std::string& m) { throw_config("hydrodynamic database " + what + ": " + m); };
  if (!(water_density_kg_m3 > 0.0) || !(gravity_m_s2 > 0.0) || !(length_reference_m > 0.0))
    fail("water density, gravity and reference length must be positive");
  if (!reference_point_m.allFinite()) fail("reference point must be finite");
  if (!std::isfinite(forward_speed_m_s)) fail("forward speed must be finite");
  if (frequencies_rad_s.empty()) fail("no frequencies");
  for (std::size_t i = 0; i < frequencies_rad_s.size(); ++i) {
    if (!(frequencies_rad_s[i] > 0.0) || !std::isfinite(frequencies_rad_s[i]))
      fail("frequency " + std::to_string(i + 1) + " must be positive and finite");
    if (i > 0 && !(frequencies_rad_s[i] > frequencies_rad_s[i - 1]))
      fail("frequencies must increase (frequency " + std::to_string(i + 1) + ")");
  }
  for (std::size_t i = 0; i < headings_rad.size(); ++i) {
    if (!(headings_rad[i] >= 0.0 && headings_rad[i] < two_pi))
      fail("heading " + std::to_string(i + 1) + " must lie in [0, 2 pi) rad");
    if (i > 0 && !(headings_rad[i] > headings_rad[i - 1]))
      fail("headings must increase (heading " + std::to_string(i + 1) + ")");
  }
  const std::size_t nf = frequencies_rad_s.size(), nw = nf * headings_rad.size();
  if (added_mass.size() != nf || damping.size() != nf)
    fail("one added-mass and one damping matrix per frequency expected (" + std::to_string(nf) + "), found " +
         std::to_string(added_mass.size()) + " and " + std::to_string(damping.size()));
  if (!finite(restoring)) fail("restoring matrix not finite");
  if (added_mass_zero && !finite(*added_mass_zero)) fail("A(0) not finite");
  if (added_mass_infinite && !finite(*added_mass_infinite)) fail("A(inf) not finite");
  for (std::size_t i = 0; i < nf; ++i)
    if (!finite(added_mass[i]) || !finite(damping[i]))
      fail("added mass or damping not finite at frequency " + std::to_string(i + 1));
  if (excitation.size() != nw)
    fail("excitation: " + std::to_string(nw) + " entries (headings x frequencies) expected, found " +
         std::to_string(excitation.size()));
  for (const auto& x : excitation)
    if (!finite_complex(x)) fail("excitation not finite");
  if (!mean_drift.empty() && mean_drift.size() != nw) fail("mean drift: headings x frequencies entries expected");
  for (const auto& d : mean_drift)
    if (!d.allFinite()) fail("mean drift not finite");
  if (!motion_rao.empty() && motion_rao.size() != nw) fail("motion RAO: headings x frequencies entries expected");
  for (const auto& r : motion_rao)
    if (!finite_complex(r)) fail("motion RAO not finite");
  if (viscous_roll_damping) {
    const double l = viscous_roll_damping->linear_n_m_s, q = viscous_roll_damping->quadratic_kg_m2;
    if (!(l >= 0.0 && q >= 0.0 && std::isfinite(l) && std::isfinite(q)))
      fail("viscous roll damping must be finite and >= 0");
  }
}

std::string content_hash(const std::vector<std::string>& parts) {
  std::uint64_t h = 14695981039346656037ull;
  auto mix = [&](unsigned char c) {
    h ^= c;
    h *= 1099511628211ull;
  };
  for (const auto& p : parts) {
    std::uint64_t n = p.size();
    for (int i = 0; i < 8; ++i) mix(static_cast<unsigned char>(n >> (8 * i)));
    for (char c : p) mix(static_cast<unsigned char>(c));
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace marops::models::seakeeping
