#include "marops/models/seakeeping/hull_mesh.hpp"

#include <algorithm>
#include <cmath>

namespace marops::models::seakeeping {

namespace {

// Builds the mesh on the grid of cells (waterline w, station s); side 0 is starboard, 1 port.
class MeshBuilder {
 public:
  explicit MeshBuilder(const HullOffsets& hull)
      : hull_(hull), n_s_(hull.stations_m.size()), n_w_(hull.waterlines_m.size()), top_(n_s_, -1),
        index_(2 * n_w_ * n_s_, -1) {
    for (std::size_t s = 0; s < n_s_; ++s)
      for (std::size_t w = 0; w < n_w_; ++w)
        if (hull.has_hull(w, s)) top_[s] = static_cast<int>(w);
  }

  HullMesh build() {
    for (std::size_t s = 0; s + 1 < n_s_; ++s) {
      const int m = std::min(top_[s], top_[s + 1]);
      if (m < 0) continue;
      for (int w = 0; w < m; ++w) {
        // Starboard seen from +y: x to the left, z up, so (s+1, w) -> (s, w) -> (s, w+1) -> (s+1, w+1); port the
        // mirror image (same diagonal, reversed).
        const int a = at(0, w, s + 1), b = at(0, w, s), c = at(0, w + 1, s), d = at(0, w + 1, s + 1);
        quad(a, b, c, d);
        const int pa = at(1, w, s + 1), pb = at(1, w, s), pc = at(1, w + 1, s), pd = at(1, w + 1, s + 1);
        triangle(pa, pc, pb);
        triangle(pa, pd, pc);
      }
      quad(at(0, 0, s), at(0, 0, s + 1), at(1, 0, s + 1), at(1, 0, s));  // bottom, outward -z
      quad(at(0, m, s), at(1, m, s), at(1, m, s + 1), at(0, m, s + 1));  // deck, outward +z
    }
    // Transverse faces where the neighbour does not reach (or there is none): outward -x aft, +x forward.
    for (std::size_t s = 0; s < n_s_; ++s) {
      const int aft_top = s == 0 ? -1 : top_[s - 1];
      const int fwd_top = s + 1 == n_s_ ? -1 : top_[s + 1];
      for (int w = 0; w < top_[s]; ++w) {
        if (w + 1 > aft_top) quad(at(1, w, s), at(1, w + 1, s), at(0, w + 1, s), at(0, w, s));
        if (w + 1 > fwd_top) quad(at(0, w, s), at(0, w + 1, s), at(1, w + 1, s), at(1, w, s));
      }
    }
    return compact();
  }

 private:
  double half_breadth(int w, std::size_t s) const {
    const double y = hull_.half_breadth_m[static_cast<std::size_t>(w)][s];
    return std::isnan(y) ? 0.0 : y;  // below the station's top (see at()), a missing cell is zero width
  }

  // The vertex of a cell on a side (created on first use); centreline vertices are shared by both sides.
  int at(int side, int w, std::size_t s) {
    const double y = half_breadth(w, s);
    if (y == 0.0) side = 0;
    int& i = index_[(static_cast<std::size_t>(side) * n_w_ + static_cast<std::size_t>(w)) * n_s_ + s];
    if (i < 0) {
      i = static_cast<int>(mesh_.vertices.size());
      const double z = hull_.waterlines_m[static_cast<std::size_t>(w)];
      mesh_.vertices.emplace_back(hull_.stations_m[s], side == 0 ? y : -y, z);
    }
    return i;
  }

  void triangle(int a, int b, int c) {
    if (a == b || b == c || c == a) return;
    const auto& v = mesh_.vertices;
    const auto on_centreline = [&](int i) { return v[static_cast<std::size_t>(i)].y() == 0.0; };
    if (on_centreline(a) && on_centreline(b) && on_centreline(c)) return;  // a zero-width fin, both sides alike
    mesh_.triangles.push_back({a, b, c});
  }
  void quad(int a, int b, int c, int d) {  // a-b-c-d counter-clockwise seen from outside
    triangle(a, b, c);
    triangle(a, c, d);
  }

  // Drops the vertices no triangle uses, keeping the order of the rest.
  HullMesh compact() const {
    std::vector<int> used(mesh_.vertices.size(), -1);
    for (const auto& t : mesh_.triangles)
      for (int i : t) used[static_cast<std::size_t>(i)] = 0;
    HullMesh out;
    for (std::size_t i = 0; i < used.size(); ++i) {
      if (used[i] < 0) continue;
      used[i] = static_cast<int>(out.vertices.size());
      out.vertices.push_back(mesh_.vertices[i]);
    }
    out.triangles.reserve(mesh_.triangles.size());
    for (const auto& t : mesh_.triangles) {
      out.triangles.push_back({used[static_cast<std::size_t>(t[0])], used[static_cast<std::size_t>(t[1])],
                               used[static_cast<std::size_t>(t[2])]});
    }
    return out;
  }

  const HullOffsets& hull_;
  std::size_t n_s_, n_w_;
  std::vector<int> top_;    // highest waterline with hull per station, -1 for none
  std::vector<int> index_;  // vertex index of (side, waterline, station), -1 until used
  HullMesh mesh_;
};

}  // namespace

HullMesh hull_mesh(const HullOffsets& hull) {
  hull.validate("hull mesh");
  return MeshBuilder(hull).build();
}

HullMesh to_body_axes(const HullMesh& mesh, double x_origin_m, double z_origin_m) {
  HullMesh out;
  out.vertices.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) out.vertices.emplace_back(v.x() - x_origin_m, v.y(), z_origin_m - v.z());
  out.triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) out.triangles.push_back({t[0], t[2], t[1]});
  return out;
}

}  // namespace marops::models::seakeeping
