#include "marops/models/seakeeping/hull_mesh.hpp"

#include <cmath>

namespace marops::models::seakeeping {

HullMesh hull_mesh(const HullOffsets& hull) {
  HullMesh mesh;
  const std::size_t n_s = hull.stations_m.size(), n_w = hull.waterlines_m.size();
  // Vertex index of (side, waterline, station); -1 for no hull. side 0 starboard (+y), 1 port (-y).
  std::vector<int> index(2 * n_w * n_s, -1);
  const auto at = [&](std::size_t side, std::size_t w, std::size_t s) -> int& {
    return index[(side * n_w + w) * n_s + s];
  };
  for (std::size_t side = 0; side < 2; ++side) {
    for (std::size_t w = 0; w < n_w; ++w) {
      for (std::size_t s = 0; s < n_s; ++s) {
        if (!hull.has_hull(w, s)) continue;
        const double y = hull.half_breadth_m[w][s] * (side == 0 ? 1.0 : -1.0);
        at(side, w, s) = static_cast<int>(mesh.vertices.size());
        mesh.vertices.emplace_back(hull.stations_m[s], y, hull.waterlines_m[w]);
      }
    }
  }
  const auto quad = [&](int a, int b, int c, int d) {  // a-b-c-d counter-clockwise seen from outside
    if (a < 0 || b < 0 || c < 0 || d < 0) return;
    mesh.triangles.push_back({a, b, c});
    mesh.triangles.push_back({a, c, d});
  };
  for (std::size_t w = 0; w + 1 < n_w; ++w) {
    for (std::size_t s = 0; s + 1 < n_s; ++s) {
      // Starboard seen from +y: x to the left, z up, so (s+1, w) -> (s, w) -> (s, w+1) -> (s+1, w+1).
      quad(at(0, w, s + 1), at(0, w, s), at(0, w + 1, s), at(0, w + 1, s + 1));
      quad(at(1, w, s), at(1, w, s + 1), at(1, w + 1, s + 1), at(1, w + 1, s));
    }
  }
  // The end stations: from port to starboard across the centreline, where they have breadth.
  for (std::size_t end = 0; end < 2; ++end) {
    const std::size_t s = end == 0 ? 0 : n_s - 1;
    for (std::size_t w = 0; w + 1 < n_w; ++w) {
      if (end == 0) {  // outward -x
        quad(at(1, w, s), at(1, w + 1, s), at(0, w + 1, s), at(0, w, s));
      } else {
        quad(at(0, w, s), at(0, w + 1, s), at(1, w + 1, s), at(1, w, s));
      }
    }
  }
  // The bottom: across the centreline at each station's lowest waterline with hull, where that has breadth (a flat
  // bottom; a zero-width keel needs no closing).
  const auto lowest = [&](std::size_t s) {
    for (std::size_t w = 0; w < n_w; ++w) {
      if (hull.has_hull(w, s)) return hull.half_breadth_m[w][s] > 0.0 ? w : n_w;
    }
    return n_w;
  };
  for (std::size_t s = 0; s + 1 < n_s; ++s) {
    const std::size_t w0 = lowest(s), w1 = lowest(s + 1);
    if (w0 == n_w || w0 != w1) continue;  // a step in the keel line is closed by the sides' zero-width cells
    quad(at(0, w0, s), at(0, w0, s + 1), at(1, w0, s + 1), at(1, w0, s));  // outward -z
  }
  return mesh;
}

}  // namespace marops::models::seakeeping
