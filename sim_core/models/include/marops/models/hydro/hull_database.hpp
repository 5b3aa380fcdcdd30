#pragma once
// The hydrodynamic database of a hull from its offsets table (docs/models/hydrodynamics.md, "Hull database"): the
// table scaled to documented hydrostatics (seakeeping's scale_hull_to_targets, optional), its stations, strip theory
// (strip_theory.hpp, WAMIT axes: x forward, y port, z up, origin on the waterline) and the conversion into a
// seakeeping::HydroDatabase (body axes x forward, y starboard, z down, about the centre of gravity):
//   - reference point: the CG, (lcg_rel_ap, 0, KG) in the database's hull-point convention; strip theory runs with its
//     origin at the CG's x on the waterline, and the matrices move up to the CG by xi_O = T xi_G, f_G = T^T f_O,
//     T = [I, S(r); 0, I] with r = G - O = (0, 0, KG - T) (A_G = T^T A_O T, likewise B; X_G = T^T X_O);
//   - axes: s = (1, -1, -1, 1, -1, -1), A_ij -> s_i s_j A_ij (B, A(inf) too), X_i -> s_i X_i;
//   - heading: the database's psi (propagation direction clockwise from the bow, 0 following) is strip theory's
//     beta = -psi (anticlockwise, 0 following); the wave phase refers to the CG's horizontal position in both;
//   - restoring: seakeeping::restoring_matrix of the (scaled) hull about the CG, for a weight equal to rho V;
//   - motion RAOs (when radii of gyration are given): rigid-body mass rho V about the CG, no viscous damping;
//   - forward speed U (forward_speed_m_s != 0): the zero-speed sums made symmetric, moved and flipped as above, then
//     seakeeping::with_forward_speed at the listed frequency (the encounter frequency); the excitation per wave
//     frequency and heading from strip theory at speed; the RAOs solved at each (omega, heading)'s encounter
//     frequency with A(U), B(U) there. At U = 0 nothing changes, the content hash included;
//   - viscous roll damping (when roll_damping is set; needs the radii): Ikeda's friction and eddy components of the
//     (scaled) stations about the CG's axis (roll_damping.hpp): the friction as a linear term at the natural roll
//     frequency and the reference amplitude, the eddy term as the quadratic coefficient.
// The content hash covers the offsets file's bytes and canonical_settings_text(settings).
#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "marops/models/hydro/roll_damping.hpp"
#include "marops/models/seakeeping/hull_scaling.hpp"
#include "marops/models/seakeeping/hydro_database.hpp"

namespace marops::models::hydro {

struct RollDampingSettings {
  double kinematic_viscosity_m2_s = 1.19e-6;     // sea water, 15 deg C (ITTC)
  double reference_amplitude_rad = 3.0 * 0.017453292519943295;  // the friction's linear term is taken here
};

struct HullDatabaseSettings {
  seakeeping::HullOffsets hull;        // the offsets table as read
  std::string hull_bytes;              // the offsets file's bytes (hashed; e.g. seakeeping::read_file_bytes)
  double draught_m = 0.0;              // above the baseline
  double kg_m = 0.0;                   // centre of gravity above the baseline
  double ap_from_aft_end_m = 0.0;      // aft perpendicular, forward of the table's x = 0
  std::optional<double> lcg_rel_ap_m;  // CG forward of the AP; empty: above the (scaled) centre of buoyancy
  std::optional<seakeeping::HydrostaticTargets> targets;  // scale the table to these first (x from the aft end)
  seakeeping::ScalingMode scaling = seakeeping::ScalingMode::proportional;
  double water_density_kg_m3 = 1025.0;
  double gravity_m_s2 = 9.81;
  std::vector<double> frequencies_rad_s = default_frequencies();  // > 0, increasing
  std::vector<double> headings_rad = default_headings();          // database convention, increasing in [0, 2 pi)
  int panels_per_section = 24;
  double forward_speed_m_s = 0.0;                // along +x (forward); hashed only when != 0
  double min_encounter_frequency_rad_s = 0.05;   // strip theory's lower bound of |omega_e| (used only at speed)
  std::optional<Eigen::Vector3d> radii_of_gyration_m;  // roll, pitch, yaw about the CG: fills motion_rao
  std::optional<RollDampingSettings> roll_damping;      // fills viscous_roll_damping (needs the radii)
  // Called after each frequency with (done, total); not part of the hash.
  std::function<void(std::size_t, std::size_t)> progress;

  // n frequencies equally spaced from lo to hi (n >= 2) and headings every step from 0 (step divides 360 deg).
  static std::vector<double> linear_frequencies(std::size_t n, double lo_rad_s, double hi_rad_s);
  static std::vector<double> headings_every(double step_rad);
  static std::vector<double> default_frequencies() { return linear_frequencies(40, 0.2, 3.0); }
  static std::vector<double> default_headings();  // every 10 deg
};

// Everything in the settings that changes the result except the hull's bytes, one "key value" line each with 17
// significant digits, plus the method's version: the second part of the content hash.
std::string canonical_settings_text(const HullDatabaseSettings& settings);
std::string hull_database_hash(const HullDatabaseSettings& settings);

// The table the database is computed from: scaled to the targets when given, with the draught as a waterline.
seakeeping::HullOffsets database_hull(const HullDatabaseSettings& settings);

// Ikeda's input for the database hull: its stations (scaled when targets are given) at the draught, the roll axis
// through the CG (depth draught - KG below the waterline), rho and the viscosity of roll_damping (default without).
RollDampingInput hull_roll_damping_input(const HullDatabaseSettings& settings);

// The undamped natural roll frequency of a database about its reference point for the roll inertia I44 (kg m^2):
// w = sqrt(C44 / (I44 + A44(w))), A44 linear between the database's frequencies (clamped), by fixed-point iteration.
double natural_roll_frequency(const seakeeping::HydroDatabase& db, double roll_inertia_kg_m2);

// Throws Error(config) for invalid settings (naming the item) and what the scaling or strip theory throw.
seakeeping::HydroDatabase compute_hull_database(const HullDatabaseSettings& settings);

}  // namespace marops::models::hydro
