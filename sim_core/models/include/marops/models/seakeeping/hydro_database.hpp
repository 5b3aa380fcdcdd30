#pragma once
// A first-order hydrodynamic database of one rigid body (docs/models/hydro_database.md): frequency-dependent added
// mass and radiation damping, restoring, wave excitation per frequency and heading, optionally mean drift and motion
// RAOs. SI units. Axes: the vessel model's body axes (x forward, y starboard, z down; rotations roll, pitch, yaw about
// them), about the reference point. Complex amplitudes use the e^{i w t} convention: a quantity is Re{X e^{i w t}} for
// a wave whose elevation at the reference point is Re{a e^{i w t}}, per unit amplitude a = 1 m.
#include <Eigen/Core>
#include <complex>
#include <optional>
#include <string>
#include <vector>

namespace marops::models::seakeeping {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Vector6cd = Eigen::Matrix<std::complex<double>, 6, 1>;

// Viscous (non-radiation) roll damping about the reference point's longitudinal axis: the roll moment
// -(linear p + quadratic |p| p) for the roll rate p. A hull database computes it by Ikeda's method
// (hydro/roll_damping.hpp); panel codes do not give it.
struct ViscousRollDamping {
  double linear_n_m_s = 0.0;
  double quadratic_kg_m2 = 0.0;
};

struct HydroDatabase {
  double water_density_kg_m3 = 1025.0;
  double gravity_m_s2 = 9.81;
  double length_reference_m = 1.0;  // the length that non-dimensional exports scale by (e.g. WAMIT's ULEN)
  // The point the matrices and forces refer to: x forward of the aft perpendicular, y to starboard of the centreline,
  // z up from the baseline (the vessel model's convention for points on the hull).
  Eigen::Vector3d reference_point_m = Eigen::Vector3d::Zero();
  // Forward speed along +x the database was computed for, m/s (0: zero speed, as every panel-code import). At U != 0
  // (seakeeping/forward_speed.hpp) added_mass and damping are A(w_e), B(w_e) at the encounter frequency w_e = the
  // listed frequency; excitation, mean_drift and motion_rao are per WAVE frequency w (the listed frequency) and
  // heading, their response oscillating at w_e(w, heading) = w - (w^2 / g) U cos(heading).
  double forward_speed_m_s = 0.0;

  std::vector<double> frequencies_rad_s;  // strictly increasing, > 0
  // Wave propagation direction relative to the bow, clockwise seen from above (towards starboard): 0 following sea,
  // pi/2 waves travelling to starboard, pi head sea. Strictly increasing in [0, 2 pi).
  std::vector<double> headings_rad;

  Matrix6d restoring = Matrix6d::Zero();        // C (N/m, N, N m per rad)
  std::optional<Matrix6d> added_mass_zero;      // A(0), where the source has it
  std::optional<Matrix6d> added_mass_infinite;  // A(inf)
  std::vector<Matrix6d> added_mass;             // A(w), one per frequency
  std::vector<Matrix6d> damping;                // B(w), one per frequency
  // Indexed [heading * frequencies + frequency] (see at()): N/m and N m/m per metre of wave amplitude.
  std::vector<Vector6cd> excitation;
  std::vector<Vector6d> mean_drift;   // optional (empty): mean second-order force per amplitude^2, N/m^2
  std::vector<Vector6cd> motion_rao;  // optional (empty): m/m and rad/m
  std::optional<ViscousRollDamping> viscous_roll_damping;  // optional; kept as is by move_reference_point
  std::string content_hash;           // identifies the inputs it was computed from (empty: unknown)

  std::size_t frequency_count() const { return frequencies_rad_s.size(); }
  std::size_t heading_count() const { return headings_rad.size(); }
  std::size_t at(std::size_t heading, std::size_t frequency) const {
    return heading * frequencies_rad_s.size() + frequency;
  }
  // Checks sizes, ordering and finiteness; throws Error(config) naming `what`.
  void validate(const std::string& what) const;
};

// Degrees of freedom 0..5: surge, sway, heave, roll, pitch, yaw.
const char* dof_name(int dof);

// A 64-bit FNV-1a hash of the parts (each length-prefixed), as 16 hex digits: the cache key of a computed database
// (e.g. the hull file's bytes and a canonical text of the solver settings). Not a cryptographic hash.
std::string content_hash(const std::vector<std::string>& parts);

}  // namespace marops::models::seakeeping
