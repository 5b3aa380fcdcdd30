#include "marops/models/seakeeping/hydrostatics.hpp"

#include <algorithm>
#include <cstdio>

#include "marops/core/error.hpp"

namespace marops::models::seakeeping {
namespace {

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Exact integrals over one interval [x0, x1] of quantities linear in x (the table's surface is bilinear in each cell,
// so section properties are linear between stations): int a dx, int a x dx, int a x^2 dx and int a^3 dx.
double int_a(double x0, double x1, double a0, double a1) { return 0.5 * (x1 - x0) * (a0 + a1); }
double int_ax(double x0, double x1, double a0, double a1) {
  return (x1 - x0) * (a0 * (2.0 * x0 + x1) + a1 * (x0 + 2.0 * x1)) / 6.0;
}
double int_axx(double x0, double x1, double a0, double a1) {
  return (x1 - x0) * (a0 * (3.0 * x0 * x0 + 2.0 * x0 * x1 + x1 * x1) + a1 * (x0 * x0 + 2.0 * x0 * x1 + 3.0 * x1 * x1)) /
         12.0;
}
double int_aaa(double x0, double x1, double a0, double a1) {
  return 0.25 * (x1 - x0) * (a0 * a0 * a0 + a0 * a0 * a1 + a0 * a1 * a1 + a1 * a1 * a1);
}

// Sum of an interval integral over the stations.
template <typename F>
double along_x(const std::vector<double>& x, const std::vector<double>& a, F interval) {
  double sum = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i) sum += interval(x[i - 1], x[i], a[i - 1], a[i]);
  return sum;
}

}  // namespace

OffsetIntegrals integrate_offsets(const std::vector<double>& x, const std::vector<double>& z, std::size_t top,
                                  const std::vector<std::vector<double>>& y) {
  const std::size_t ns = x.size();
  auto cell = [&](std::size_t w, std::size_t s) { return std::isnan(y[w][s]) ? 0.0 : y[w][s]; };
  // Per station: sectional area a(x) = 2 int y dz and its first moment about the baseline m(x) = 2 int y z dz, exact
  // for y linear in z on each interval: int y dz = h (y0 + y1) / 2, int y z dz = h (y0 (2 z0 + z1) + y1 (z0 + 2 z1))
  // / 6.
  std::vector<double> area(ns, 0.0), moment_z(ns, 0.0), b(ns, 0.0);
  for (std::size_t s = 0; s < ns; ++s) {
    for (std::size_t w = 1; w <= top; ++w) {
      const double h = z[w] - z[w - 1], y0 = cell(w - 1, s), y1 = cell(w, s);
      area[s] += h * (y0 + y1);
      moment_z[s] += h * (y0 * (2.0 * z[w - 1] + z[w]) + y1 * (z[w - 1] + 2.0 * z[w])) / 3.0;
    }
    b[s] = cell(top, s);
  }
  OffsetIntegrals out;
  out.volume_m3 = along_x(x, area, int_a);
  out.volume_moment_x_m4 = along_x(x, area, int_ax);
  out.volume_moment_z_m4 = along_x(x, moment_z, int_a);
  out.waterplane_area_m2 = 2.0 * along_x(x, b, int_a);
  out.waterplane_moment_x_m3 = 2.0 * along_x(x, b, int_ax);
  return out;
}

HullOffsets with_waterline(const HullOffsets& hull, double z_m) {
  const auto& z = hull.waterlines_m;
  if (std::find(z.begin(), z.end(), z_m) != z.end()) return hull;
  if (z.empty() || z_m < z.front() || z_m > z.back())
    throw_config("hull offsets: level " + fmt(z_m) + " m lies outside the waterlines " + fmt(z.front()) + " to " +
                 fmt(z.back()) + " m");
  const std::size_t above = std::size_t(std::upper_bound(z.begin(), z.end(), z_m) - z.begin());
  HullOffsets out = hull;
  std::vector<double> row(hull.stations_m.size());
  for (std::size_t s = 0; s < row.size(); ++s) {
    // A level between a cell with hull and a missing one keeps the hull (a missing cell is zero width), so the
    // interpolated cell is missing only when both neighbours are.
    const bool missing = !hull.has_hull(above - 1, s) && !hull.has_hull(above, s);
    row[s] = missing ? hull.half_breadth_m[above][s] : hull.half_breadth_at(s, z_m);
  }
  out.waterlines_m.insert(out.waterlines_m.begin() + std::ptrdiff_t(above), z_m);
  out.half_breadth_m.insert(out.half_breadth_m.begin() + std::ptrdiff_t(above), std::move(row));
  return out;
}

Hydrostatics compute_hydrostatics(const HullOffsets& input, double draught_m) {
  const auto& z_in = input.waterlines_m;
  if (!(draught_m > z_in.front()) || draught_m > z_in.back())
    throw_config("hydrostatics: draught " + fmt(draught_m) + " m must lie above the lowest waterline (" +
                 fmt(z_in.front()) + " m) and not above the highest (" + fmt(z_in.back()) + " m)");
  const HullOffsets hull = with_waterline(input, draught_m);
  const auto& x = hull.stations_m;
  const auto& z = hull.waterlines_m;
  const std::size_t top = std::size_t(std::find(z.begin(), z.end(), draught_m) - z.begin());
  const std::size_t ns = x.size();
  auto y = [&](std::size_t w, std::size_t s) { return hull.has_hull(w, s) ? hull.half_breadth_m[w][s] : 0.0; };

  // Deck check: a station whose highest cell with hull lies below the draught with a non-zero breadth would be open.
  for (std::size_t s = 0; s < ns; ++s) {
    std::size_t highest = z_in.size();
    for (std::size_t w = 0; w < z_in.size(); ++w)
      if (input.has_hull(w, s)) highest = w;
    if (highest < z_in.size() && z_in[highest] < draught_m && input.half_breadth_m[highest][s] > 0.0)
      throw_config("hydrostatics: draught " + fmt(draught_m) + " m immerses the top of station x = " + fmt(x[s]) +
                   " m (its highest waterline with hull is z = " + fmt(z_in[highest]) + " m)");
  }

  const OffsetIntegrals in = integrate_offsets(x, z, top, hull.half_breadth_m);
  std::vector<double> b(ns, 0.0);
  for (std::size_t s = 0; s < ns; ++s) b[s] = y(top, s);

  Hydrostatics h;
  h.draught_m = draught_m;
  h.volume_m3 = in.volume_m3;
  if (!(h.volume_m3 > 0.0)) throw_config("hydrostatics: no displaced volume at draught " + fmt(draught_m) + " m");
  h.lcb_m = in.volume_moment_x_m4 / h.volume_m3;
  h.vcb_m = in.volume_moment_z_m4 / h.volume_m3;
  h.waterplane_area_m2 = in.waterplane_area_m2;
  if (!(h.waterplane_area_m2 > 0.0)) throw_config("hydrostatics: no waterplane at draught " + fmt(draught_m) + " m");
  h.lcf_m = in.waterplane_moment_x_m3 / h.waterplane_area_m2;
  h.waterplane_inertia_t_m4 = 2.0 / 3.0 * along_x(x, b, int_aaa);
  h.waterplane_inertia_l_m4 = 2.0 * along_x(x, b, int_axx) - h.waterplane_area_m2 * h.lcf_m * h.lcf_m;
  h.bm_t_m = h.waterplane_inertia_t_m4 / h.volume_m3;
  h.bm_l_m = h.waterplane_inertia_l_m4 / h.volume_m3;
  bool first = true;
  for (std::size_t s = 0; s < ns; ++s) {
    if (b[s] <= 0.0) continue;
    if (first) h.waterline_aft_m = x[s > 0 ? s - 1 : s];
    first = false;
    h.waterline_fwd_m = x[s + 1 < ns ? s + 1 : s];
    h.waterline_half_breadth_max_m = std::max(h.waterline_half_breadth_max_m, b[s]);
  }
  return h;
}

}  // namespace marops::models::seakeeping
