#include "marops/models/seakeeping/hull_placement.hpp"

namespace marops::models::seakeeping {

HullPlacement place_hull(const HullOffsets& hull, const VesselParticulars& v,
                         std::optional<double> ap_from_aft_end_m) {
  HullPlacement p;
  p.draught_m = v.draught_m;
  p.kg_m = v.kg_m;
  p.lcg_rel_ap_m = v.lcg_rel_ap_m;
  p.ap_from_aft_end_m = ap_from_aft_end_m
                            ? *ap_from_aft_end_m
                            : compute_hydrostatics(hull, v.draught_m).waterline_fwd_m - v.length_between_perpendiculars_m;
  RestoringParameters r;
  r.draught_m = v.draught_m;
  r.volume_m3 = v.displaced_volume_m3;
  r.restoring_heave_n_per_m = v.water_density_kg_m3 * v.gravity_m_s2 * v.waterplane_area_m2;
  r.restoring_heave_pitch_n = v.restoring_heave_pitch_n;
  r.lcg_rel_ap_m = v.lcg_rel_ap_m;
  r.ap_from_aft_end_m = p.ap_from_aft_end_m;
  r.water_density_kg_m3 = v.water_density_kg_m3;
  r.gravity_m_s2 = v.gravity_m_s2;
  p.targets = targets_from_restoring(r);
  return p;
}

}  // namespace marops::models::seakeeping
