// The hull mesh for drawing: vertices from the table, mirrored, every triangle facing out of the hull.
#include "marops/models/seakeeping/hull_mesh.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace sk = marops::models::seakeeping;

TEST(HullMesh, BoxIsClosedExceptTheDeckAndFacesOut) {
  // A 3-station, 2-waterline box 10 x 4 x 2 m: 2 x 2 side quads, 2 end quads, 2 bottom quads = 16 triangles.
  sk::HullOffsets box;
  box.stations_m = {0.0, 5.0, 10.0};
  box.waterlines_m = {0.0, 2.0};
  box.half_breadth_m.assign(2, std::vector<double>(3, 2.0));
  const auto mesh = sk::hull_mesh(box);
  EXPECT_EQ(mesh.vertices.size(), 12u);
  ASSERT_EQ(mesh.triangles.size(), 16u);
  const Eigen::Vector3d centre(5.0, 0.0, 1.0);
  double area = 0.0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    area += 0.5 * n.norm();
    // Convex box: an outward normal points away from the centre (exact arithmetic on small integers).
    EXPECT_GT(n.dot((a + b + c) / 3.0 - centre), 0.0);
  }
  EXPECT_NEAR(area, 2 * 10 * 2 + 2 * 4 * 2 + 10 * 4, 1e-12);  // sides + ends + bottom, no deck
}

TEST(HullMesh, MissingCellsLeaveTheirQuadsOut) {
  sk::HullOffsets hull;
  hull.stations_m = {0.0, 1.0, 2.0};
  hull.waterlines_m = {0.0, 1.0};
  hull.half_breadth_m = {{std::nan(""), 0.0, 0.0}, {0.0, 1.0, 1.0}};
  const auto mesh = sk::hull_mesh(hull);
  EXPECT_EQ(mesh.vertices.size(), 10u);
  // Sides: only the quad between stations 1 and 2 on each side; the fwd end has breadth: 1 quad; no bottom
  // (the keel has zero width).
  EXPECT_EQ(mesh.triangles.size(), 6u);
}
