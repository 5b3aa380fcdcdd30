#pragma once
// The linear hydrostatic restoring matrix of a freely floating hull (docs/models/hull.md), in the vessel model's body
// axes (x forward, y starboard, z down; pitch bow up), about a reference point on the centreline, for a weight equal
// to the displacement (m = rho V) with its centre of gravity at height KG:
//   C33 = rho g A_wp,  C35 = C53 = -rho g A_wp (x_F - x_ref),
//   C44 = rho g V GM_T,  C55 = rho g (I_L + A_wp (x_F - x_ref)^2) + rho g V (KB - KG) = rho g V GM_L + C35^2 / C33.
// With heave free the pitch stiffness is C55 - C35^2 / C33 = rho g V GM_L for any x_ref. The height of the reference
// point does not enter (the gravity and buoyancy lever terms cancel for m = rho V).
#include "marops/models/seakeeping/hydro_database.hpp"
#include "marops/models/seakeeping/hydrostatics.hpp"

namespace marops::models::seakeeping {

// x_ref_m: the reference point, m from the aft end of the table (the x of Hydrostatics).
Matrix6d restoring_matrix(const Hydrostatics& h, double kg_m, double x_ref_m, double water_density_kg_m3,
                          double gravity_m_s2);

}  // namespace marops::models::seakeeping
