#pragma once
// Upright hydrostatics of a HullOffsets table at a draught and zero trim (docs/models/hull.md). Lengths from the aft
// end of the table (x) and from the baseline (z). Integration: the table is read as the bilinear surface through its
// cells (linear in z between waterlines, linear in x between stations; the draught is inserted as an extra waterline by
// linear interpolation) and every integral is exact for that surface: trapezoid sums where the integrand is linear,
// the closed forms for x a(x), x^2 b(x) and b(x)^3 with a, b linear between stations. For a smooth hull the error is
// that of the interpolation, second order in the station and waterline spacing.
#include "marops/models/seakeeping/hull_offsets.hpp"

namespace marops::models::seakeeping {

struct Hydrostatics {
  double draught_m = 0.0;
  double volume_m3 = 0.0;  // displaced volume
  double waterplane_area_m2 = 0.0;
  double lcb_m = 0.0;                    // centre of buoyancy, x from the aft end
  double vcb_m = 0.0;                    // KB, above the baseline
  double lcf_m = 0.0;                    // centre of flotation, x from the aft end
  double waterplane_inertia_t_m4 = 0.0;  // transverse second moment of the waterplane about the centreline
  double waterplane_inertia_l_m4 = 0.0;  // longitudinal second moment about the centre of flotation
  double bm_t_m = 0.0;                   // I_T / V
  double bm_l_m = 0.0;                   // I_L / V
  double waterline_aft_m = 0.0;          // x extent of the waterplane (first and last station with breadth)
  double waterline_fwd_m = 0.0;
  double waterline_half_breadth_max_m = 0.0;

  double km_t_m() const { return vcb_m + bm_t_m; }
  double km_l_m() const { return vcb_m + bm_l_m; }
  // Metacentric heights for a centre of gravity KG (m above the baseline).
  double gm_t_m(double kg_m) const { return km_t_m() - kg_m; }
  double gm_l_m(double kg_m) const { return km_l_m() - kg_m; }
};

// The integrals that are linear in the half-breadths, over the part of a grid below waterline index `top`: y[w][s]
// on stations x and waterlines z (NaN counts as 0; values may be negative, e.g. for a scaling basis).
struct OffsetIntegrals {
  double volume_m3 = 0.0;
  double volume_moment_x_m4 = 0.0;  // int x dV
  double volume_moment_z_m4 = 0.0;  // int z dV
  double waterplane_area_m2 = 0.0;  // at waterline `top`
  double waterplane_moment_x_m3 = 0.0;
};
OffsetIntegrals integrate_offsets(const std::vector<double>& x, const std::vector<double>& z, std::size_t top,
                                  const std::vector<std::vector<double>>& y);

// Throws Error(config) when the draught lies outside the table's waterlines or above the top of a station that is
// still wide at its highest defined waterline (the deck would be immersed).
Hydrostatics compute_hydrostatics(const HullOffsets& hull, double draught_m);

// The table with the draught inserted as a waterline (linear interpolation; no change if it already is one). The
// hydrostatics of the result equal those of the input at that draught.
HullOffsets with_waterline(const HullOffsets& hull, double z_m);

}  // namespace marops::models::seakeeping
