#pragma once
// Where an offsets table sits in a vessel and what it is scaled to, from the vessel's own particulars
// (docs/models/hull.md, "Placing the table"): the one rule `marops hydro --scale-to-parameters` and a scenario's
// scene hull (docs/scenarios.md) share.
//   - the aft perpendicular lies Lpp aft of the forward end of the table's waterline at the draught;
//   - the centre of gravity lies lcg_rel_ap forward of the AP and KG above the baseline;
//   - the scaling targets are targets_from_restoring of the volume, the waterplane (C33 = rho g A_wp) and C35.
#include <optional>

#include "marops/models/seakeeping/hull_scaling.hpp"

namespace marops::models::seakeeping {

// The particulars that place and scale a hull, SI (the VesselModel's parameters of the same meaning).
struct VesselParticulars {
  double draught_m = 0.0;                 // draught
  double kg_m = 0.0;                      // vcg_rel_bl
  double lcg_rel_ap_m = 0.0;              // lcg_rel_ap
  double length_between_perpendiculars_m = 0.0;
  double displaced_volume_m3 = 0.0;
  double waterplane_area_m2 = 0.0;
  double restoring_heave_pitch_n = 0.0;   // C35 = C53, per rad
  double water_density_kg_m3 = 1025.0;
  double gravity_m_s2 = 9.81;
};

struct HullPlacement {
  double draught_m = 0.0;
  double kg_m = 0.0;
  double ap_from_aft_end_m = 0.0;  // aft perpendicular forward of the table's x = 0
  double lcg_rel_ap_m = 0.0;
  HydrostaticTargets targets;      // x from the table's aft end
  double cg_from_aft_end_m() const { return ap_from_aft_end_m + lcg_rel_ap_m; }
};

// `ap_from_aft_end_m` replaces the rule for the AP when given. Throws Error(config) for a draught outside the table
// or non-positive C33, rho or g.
HullPlacement place_hull(const HullOffsets& hull, const VesselParticulars& vessel,
                         std::optional<double> ap_from_aft_end_m = std::nullopt);

}  // namespace marops::models::seakeeping
