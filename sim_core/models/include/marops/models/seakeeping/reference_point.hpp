#pragma once
// Moving a hydrodynamic database to another reference point (docs/models/hydro_database.md). With d the old point
// seen from the new one in body axes (x forward, y starboard, z down), the velocities transform as
// nu_old = T nu_new, T = [I, -S(d); 0, I], and the loads as tau_new = T^T tau_old (the moment gains d x F), so
//   A_new = T^T A_old T,  B_new = T^T B_old T,  C_new = T^T C_old T,  drift_new = T^T drift_old,
// and the excitation, whose phase refers to the wave elevation at the reference point, gains the phase of the
// incident wave between the points: X_new = T^T X_old exp(-i k (d_x cos beta + d_y sin beta)), k = w^2 / g (deep
// water). Motion RAOs are dropped (recompute them about the new point).
#include "marops/models/seakeeping/hydro_database.hpp"

namespace marops::models::seakeeping {

// new_point_m: x forward of the aft perpendicular, y to starboard of the centreline, z up from the baseline.
HydroDatabase move_reference_point(const HydroDatabase& db, const Eigen::Vector3d& new_point_m);

// A database tabulated over headings in [0, pi] only, completed to [0, 2 pi) by port-starboard symmetry (beta ->
// 2 pi - beta flips the sign of sway, roll and yaw). A database that already has a heading above pi is returned as is.
HydroDatabase complete_headings_by_symmetry(const HydroDatabase& db);

}  // namespace marops::models::seakeeping
