#pragma once
// A hull offsets table as a closed triangle mesh for drawing (docs/models/hull.md, "Mesh"). Each station's hull runs
// from the lowest waterline to its highest cell with hull (a missing cell below that counts as zero width, as in the
// hydrostatics); between two stations the mesh has
//   - both sides: the cells' quads, each split into two triangles along the same diagonal on both sides (port is the
//     mirror image of starboard);
//   - the bottom on the lowest waterline, across the centreline, where it has breadth (a flat keel);
//   - the deck at the lower of the two stations' highest waterlines, across the centreline;
// and every station closes its cells that its neighbour does not reach (the transom, the stem, a step in the sheer)
// with a transverse face. Vertices on the centreline (zero half-breadth) are shared by both sides, so the surface is
// closed: every edge is used as often in one direction as in the other. Triangles with all three corners on the
// centreline (a zero-width fin, e.g. forward of the stem) or with a repeated corner have no area and are left out;
// so are vertices no triangle uses. The result depends only on the table (deterministic order).
#include <Eigen/Core>
#include <array>
#include <vector>

#include "marops/models/seakeeping/hull_offsets.hpp"

namespace marops::models::seakeeping {

struct HullMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  // indices into vertices
};

// In the table's frame: x forward of the aft end, y to starboard (negative to port), z above the baseline. Each
// triangle (a, b, c) has (b - a) x (c - a) pointing out of the hull. Validates the table (Error config).
HullMesh hull_mesh(const HullOffsets& hull);

// The same mesh in a vessel's body axes: x forward and z down from an origin at (x_origin_m forward of the table's
// aft end, on the centreline, z_origin_m above the baseline), y to starboard: (x - x_origin, y, z_origin - z). The
// z flip is a reflection, so each triangle's winding is reversed: (b - a) x (c - a) still points out of the hull.
HullMesh to_body_axes(const HullMesh& mesh, double x_origin_m, double z_origin_m);

}  // namespace marops::models::seakeeping
