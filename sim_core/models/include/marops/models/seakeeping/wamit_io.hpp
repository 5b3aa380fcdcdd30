#pragma once
// WAMIT's numeric output formats (docs/models/hydro_database.md), the exchange format that WAMIT, Nemoh and Capytaine
// write: .1 added mass and damping, .3 diffraction excitation, .hst hydrostatic restoring. All values in those files
// are non-dimensional (ULEN = L, the length scale of the run, is not in them and must be given):
//   A_ij = Abar_ij rho L^k,  B_ij = Bbar_ij rho w L^k,  k = 3, 4, 5 for 0, 1, 2 rotational indices among (i, j);
//   X_i  = Xbar_i rho g a L^m,  m = 2 (forces), 3 (moments);  C_ij = Cbar_ij rho g L^m,  m = 2, 3, 4 as for k - 1.
// Columns: .1 "PER I J Abar [Bbar]" with PER = -1 for the zero-frequency limit (infinite period) and PER = 0 for the
// infinite-frequency limit (zero period), which have no damping column; .3 "PER BETA I Mod Pha Re Im" with BETA and
// Pha in degrees; .hst "I J Cbar". PER is the wave period in s (IPEROUT = 1); DOF indices 1..6 = surge ... yaw.
// Axes: WAMIT's are x forward, y to port, z up, with BETA the propagation direction from +x towards +y. With
// to_body_axes the reader turns them into the database's (x forward, y starboard, z down): y, z, pitch and yaw change
// sign (s = 1, -1, -1, 1, -1, -1; A_ij -> s_i s_j A_ij, X_i -> s_i X_i) and beta -> -BETA. The writer inverts that.
#include <string>

#include "marops/models/seakeeping/hydro_database.hpp"

namespace marops::models::seakeeping {

struct WamitOptions {
  double length_scale_m = 1.0;  // ULEN
  double water_density_kg_m3 = 1025.0;
  double gravity_m_s2 = 9.81;
  bool to_body_axes = true;
};

// Readers fill the parts of `db` their file holds (frequencies and headings are set by the first file read and must
// agree, within 1e-6 relative, in the next). Throws Error(config) naming source, line and column.
void parse_wamit_1(const std::string& text, const std::string& source, const WamitOptions& options, HydroDatabase& db);
void parse_wamit_3(const std::string& text, const std::string& source, const WamitOptions& options, HydroDatabase& db);
void parse_wamit_hst(const std::string& text, const std::string& source, const WamitOptions& options,
                     HydroDatabase& db);

// Reads <stem>.1, <stem>.3 and <stem>.hst into a validated database (rho, g and the reference length from options).
// The matrices and forces refer to the origin of the WAMIT body coordinates: set reference_point_m to that point.
HydroDatabase read_wamit(const std::string& stem, const WamitOptions& options);

std::string format_wamit_1(const HydroDatabase& db, const WamitOptions& options);
std::string format_wamit_3(const HydroDatabase& db, const WamitOptions& options);
std::string format_wamit_hst(const HydroDatabase& db, const WamitOptions& options);
// Writes <stem>.1, <stem>.3 and <stem>.hst.
void write_wamit(const HydroDatabase& db, const std::string& stem, const WamitOptions& options);

}  // namespace marops::models::seakeeping
