#include "marops/models/seakeeping/hull_scaling.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "marops/core/error.hpp"

namespace marops::models::seakeeping {

HydrostaticTargets targets_from_restoring(const RestoringParameters& p) {
  if (!(p.restoring_heave_n_per_m > 0.0) || !(p.water_density_kg_m3 > 0.0) || !(p.gravity_m_s2 > 0.0))
    throw_config("hull scaling: C33, water density and gravity must be positive");
  HydrostaticTargets t;
  t.draught_m = p.draught_m;
  t.volume_m3 = p.volume_m3;
  t.waterplane_area_m2 = p.restoring_heave_n_per_m / (p.water_density_kg_m3 * p.gravity_m_s2);
  const double x_cg = p.ap_from_aft_end_m + p.lcg_rel_ap_m;
  t.lcb_m = x_cg;
  t.lcf_m = x_cg - p.restoring_heave_pitch_n / p.restoring_heave_n_per_m;
  return t;
}

HullScaling scale_hull_to_targets(const HullOffsets& input, const HydrostaticTargets& targets, ScalingMode mode) {
  HullScaling out;
  out.raw = compute_hydrostatics(input, targets.draught_m);
  const HullOffsets hull = with_waterline(input, targets.draught_m);
  const auto& x = hull.stations_m;
  const auto& z = hull.waterlines_m;
  const std::size_t top = std::size_t(std::find(z.begin(), z.end(), targets.draught_m) - z.begin());
  const double x_mid = 0.5 * (x.front() + x.back()), length = x.back() - x.front();
  const double y_max = hull.max_half_breadth_m();

  // Basis grids c_k(x, z) g(y); missing cells stay missing.
  auto basis = [&](int k, std::size_t w, std::size_t s) {
    const double xi = (x[s] - x_mid) / length;
    const double phi = z[w] < targets.draught_m ? 1.0 - z[w] / targets.draught_m : 0.0;
    const double c[4] = {1.0, xi, phi, xi * phi};
    return c[k];
  };
  auto g = [&](double y) { return mode == ScalingMode::proportional ? y : y * (1.0 - y / y_max); };
  std::array<std::vector<std::vector<double>>, 4> grids;
  for (int k = 0; k < 4; ++k) {
    grids[k] = hull.half_breadth_m;
    for (std::size_t w = 0; w < z.size(); ++w)
      for (std::size_t s = 0; s < x.size(); ++s)
        if (hull.has_hull(w, s)) grids[k][w][s] = basis(k, w, s) * g(hull.half_breadth_m[w][s]);
  }

  // Linear system: base integrals + sum_k p_k basis integrals = targets (volume, its x moment, waterplane, its moment).
  const OffsetIntegrals base = integrate_offsets(x, z, top, hull.half_breadth_m);
  auto row = [](const OffsetIntegrals& i) {
    return Eigen::Vector4d(i.volume_m3, i.volume_moment_x_m4, i.waterplane_area_m2, i.waterplane_moment_x_m3);
  };
  Eigen::Matrix4d m;
  for (int k = 0; k < 4; ++k) m.col(k) = row(integrate_offsets(x, z, top, grids[k]));
  const Eigen::Vector4d goal(targets.volume_m3, targets.volume_m3 * targets.lcb_m, targets.waterplane_area_m2,
                             targets.waterplane_area_m2 * targets.lcf_m);
  Eigen::FullPivLU<Eigen::Matrix4d> lu(m);
  if (lu.rank() < 4)
    throw_config("hull scaling: the scaling basis is singular for this table (no hull below the draught?)");
  const Eigen::Vector4d p = lu.solve(goal - row(base));
  for (int k = 0; k < 4; ++k) out.coefficients[std::size_t(k)] = p[k];

  out.hull = hull;
  out.min_factor = out.max_factor = 1.0;
  for (std::size_t w = 0; w < z.size(); ++w) {
    for (std::size_t s = 0; s < x.size(); ++s) {
      if (!hull.has_hull(w, s)) continue;
      const double y = hull.half_breadth_m[w][s];
      double dy = 0.0;
      for (int k = 0; k < 4; ++k) dy += p[k] * grids[k][w][s];
      const double scaled = y + dy;
      if (scaled < 0.0) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "hull scaling: half-breadth at x = %.4g m, z = %.4g m would become %.4g m", x[s],
                      z[w], scaled);
        throw_config(buf);
      }
      out.hull.half_breadth_m[w][s] = scaled;
      if (y > 0.0) {
        out.min_factor = std::min(out.min_factor, scaled / y);
        out.max_factor = std::max(out.max_factor, scaled / y);
      }
    }
  }
  out.scaled = compute_hydrostatics(out.hull, targets.draught_m);
  return out;
}

}  // namespace marops::models::seakeeping
