#pragma once
// Scaling an approximate offsets table to documented hydrostatics (docs/models/hull.md). The half-breadths become
//   y' = y + c(x, z) g(y),  c = a0 + a1 xi + (b0 + b1 xi) phi(z),  xi = (x - x_mid) / L,  phi = max(0, 1 - z / T),
// with g(y) = y (proportional) or g(y) = y (1 - y / y_max) (beam-preserving: the widest half-breadth stays, sections
// grow fuller instead of wider). The integrals are linear in (a0, a1, b0, b1); a0, a1 set the waterplane area and its
// centre (phi = 0 at the waterline), b0, b1 the volume and its centre. One 4x4 linear solve matches all four exactly.
#include <array>

#include "marops/models/seakeeping/hydrostatics.hpp"

namespace marops::models::seakeeping {

// Targets at one draught; x from the aft end of the table.
struct HydrostaticTargets {
  double draught_m = 0.0;
  double volume_m3 = 0.0;
  double waterplane_area_m2 = 0.0;
  double lcb_m = 0.0;
  double lcf_m = 0.0;
};

// Targets from a parameter set in the vessel model's body axes (x forward, z down, origin at the CG, pitch bow up):
// the restoring force there is -(C33 z + C35 theta) with C35 = -rho g int x_cg b dx = -C33 x_F, so the centre of
// flotation lies x_F = -C35 / C33 forward of the CG. Upright equilibrium puts the centre of buoyancy under the CG.
struct RestoringParameters {
  double draught_m = 0.0;
  double volume_m3 = 0.0;
  double restoring_heave_n_per_m = 0.0;  // C33
  double restoring_heave_pitch_n = 0.0;  // C35 = C53, per rad
  double lcg_rel_ap_m = 0.0;             // CG forward of the aft perpendicular
  double ap_from_aft_end_m = 0.0;        // aft perpendicular forward of the table's x = 0
  double water_density_kg_m3 = 1025.0;
  double gravity_m_s2 = 9.81;
};
HydrostaticTargets targets_from_restoring(const RestoringParameters& p);

enum class ScalingMode { proportional, beam_preserving };

struct HullScaling {
  HullOffsets hull;                      // the scaled table (with the draught as a waterline)
  std::array<double, 4> coefficients{};  // a0, a1, b0, b1
  Hydrostatics raw;                      // of the input table
  Hydrostatics scaled;                   // of the scaled table
  double min_factor = 1.0;               // extremes of y' / y over the cells with y > 0
  double max_factor = 1.0;
};

// Throws Error(config) when the system is singular or a scaled half-breadth would turn negative.
HullScaling scale_hull_to_targets(const HullOffsets& hull, const HydrostaticTargets& targets, ScalingMode mode);

}  // namespace marops::models::seakeeping
