#pragma once
// A hull offsets table as a triangle mesh for drawing (docs/models/hull.md, "Mesh"): the hull's two sides (the
// bilinear surface through the cells, each cell quad split into two triangles, mirrored to port) and the end stations
// and each station pair's flat bottom closed across the centreline where they have breadth (e.g. a transom). The
// deck is left open. Vertices in the
// table's frame: x forward of the aft end, y to starboard (negative to port), z above the baseline; triangles wound
// counter-clockwise seen from outside the hull.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "marops/models/seakeeping/hull_offsets.hpp"

namespace marops::models::seakeeping {

struct HullMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  // indices into vertices
};

// Quads with a missing corner (NaN cell) are left out.
HullMesh hull_mesh(const HullOffsets& hull);

}  // namespace marops::models::seakeeping
