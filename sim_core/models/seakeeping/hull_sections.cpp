#include "marops/models/seakeeping/hull_sections.hpp"

#include <algorithm>
#include <cmath>

#include "marops/models/seakeeping/hydrostatics.hpp"

namespace marops::models::seakeeping {

std::vector<Station> station_contours(const HullOffsets& input, double draught_m) {
  const HullOffsets hull = with_waterline(input, draught_m);
  const auto& z = hull.waterlines_m;
  const std::size_t top = std::size_t(std::find(z.begin(), z.end(), draught_m) - z.begin());
  auto cell = [&](std::size_t w, std::size_t s) { return hull.has_hull(w, s) ? hull.half_breadth_m[w][s] : 0.0; };
  std::vector<Station> stations;
  for (std::size_t s = 0; s < hull.stations_m.size(); ++s) {
    if (!(cell(top, s) > 0.0)) continue;
    std::size_t first = 0;  // lowest waterline with breadth
    while (first < top && !(cell(first, s) > 0.0)) ++first;
    Station st;
    st.x_m = hull.stations_m[s];
    if (first > 0) {
      st.contour.emplace_back(0.0, z[first - 1] - draught_m);  // keel: the breadth grows linearly from zero
    } else {
      st.contour.emplace_back(0.0, z[0] - draught_m);  // flat bottom on the lowest waterline
    }
    for (std::size_t w = first; w <= top; ++w) st.contour.emplace_back(cell(w, s), z[w] - draught_m);
    stations.push_back(std::move(st));
  }
  return stations;
}

double section_area_m2(const Station& station) {
  // Closed polygon: the contour, then along the waterline back to the centreline (z = 0, y -> 0), then down the
  // centreline to the keel. Shoelace on (y, z); the contour runs keel -> waterline on the starboard side, so the
  // signed area is negative for the usual orientation.
  const auto& c = station.contour;
  if (c.size() < 2) return 0.0;
  double twice = 0.0;
  std::vector<Eigen::Vector2d> poly = c;
  poly.emplace_back(0.0, 0.0);
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& p = poly[i];
    const auto& q = poly[(i + 1) % poly.size()];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return std::abs(twice);  // 2 x half-section area = the full section area
}

}  // namespace marops::models::seakeeping
