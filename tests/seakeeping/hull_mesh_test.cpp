// The hull mesh for drawing: closed (every edge used as often in each direction), every triangle facing out of the
// hull, its enclosed volume that of the table's surface triangulated, and the body-axes transform.
#include "marops/models/seakeeping/hull_mesh.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "../common/mesh_checks.hpp"

namespace sk = marops::models::seakeeping;

namespace {

using marops::testing::unbalanced_edges;

// Volume enclosed by a closed surface (divergence theorem with F = (0, 0, z): V = sum over triangles of z_c n_z A).
double enclosed_volume(const sk::HullMesh& mesh) {
  double v = 0.0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    v += 0.5 * (b - a).cross(c - a).z() * (a.z() + b.z() + c.z()) / 3.0;
  }
  return v;
}

}  // namespace

TEST(HullMesh, BoxIsClosedAndFacesOut) {
  // A 3-station, 2-waterline box 10 x 4 x 2 m: 2 x 2 side quads, 2 end quads, 2 bottom and 2 deck quads = 20 triangles.
  sk::HullOffsets box;
  box.stations_m = {0.0, 5.0, 10.0};
  box.waterlines_m = {0.0, 2.0};
  box.half_breadth_m.assign(2, std::vector<double>(3, 2.0));
  const auto mesh = sk::hull_mesh(box);
  EXPECT_EQ(mesh.vertices.size(), 12u);
  ASSERT_EQ(mesh.triangles.size(), 20u);
  EXPECT_EQ(unbalanced_edges(mesh.triangles), 0);
  const Eigen::Vector3d centre(5.0, 0.0, 1.0);
  double area = 0.0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    area += 0.5 * n.norm();
    // Convex box: an outward normal points away from the centre (exact arithmetic on small integers).
    EXPECT_GT(n.dot((a + b + c) / 3.0 - centre), 0.0);
  }
  EXPECT_NEAR(area, 2 * 10 * 2 + 2 * 4 * 2 + 2 * 10 * 4, 1e-12);  // sides, ends, bottom and deck
  EXPECT_NEAR(enclosed_volume(mesh), 10.0 * 4.0 * 2.0, 1e-12);
}

TEST(HullMesh, ZeroWidthCellsCloseOnTheCentreline) {
  // Station 0 has no breadth (its lowest cell is missing: zero width), stations 1 and 2 a triangular section with
  // half-breadth 1 at z = 1. Between stations 0 and 1 the hull is the tetrahedron (0,0,1), (1,0,0), (1,+-1,1), volume
  // 1/3; between 1 and 2 a prism of section 1 m2, volume 1. The centreline vertices are shared by both sides, the fins
  // (triangles with every corner on the centreline) are left out.
  sk::HullOffsets hull;
  hull.stations_m = {0.0, 1.0, 2.0};
  hull.waterlines_m = {0.0, 1.0};
  hull.half_breadth_m = {{std::nan(""), 0.0, 0.0}, {0.0, 1.0, 1.0}};
  const auto mesh = sk::hull_mesh(hull);
  EXPECT_EQ(mesh.vertices.size(), 7u);  // station 0's keel vertex is used by no triangle
  EXPECT_EQ(mesh.triangles.size(), 10u);
  EXPECT_EQ(unbalanced_edges(mesh.triangles), 0);
  EXPECT_NEAR(enclosed_volume(mesh), 1.0 / 3.0 + 1.0, 1e-12);
  for (const auto& t : mesh.triangles) {
    const auto on_centreline = [&](int i) { return mesh.vertices[i].y() == 0.0; };
    EXPECT_FALSE(on_centreline(t[0]) && on_centreline(t[1]) && on_centreline(t[2]));
  }
}

TEST(HullMesh, StepInTheSheerIsClosedByATransverseFace) {
  // Station 0 stops at z = 1 (its z = 2 cell is missing), stations 1 and 2 go to z = 2: the aft face of station 1
  // from z = 1 to 2 closes the step; deck at z = 1 between stations 0 and 1. Wall-sided, half-breadth 1: volume
  // 2 x 2 x 1 (lower part, stations 0 to 2) + 1 x 2 x 1 (upper part, stations 1 to 2).
  sk::HullOffsets hull;
  hull.stations_m = {0.0, 1.0, 2.0};
  hull.waterlines_m = {0.0, 1.0, 2.0};
  hull.half_breadth_m = {{1.0, 1.0, 1.0}, {1.0, 1.0, 1.0}, {std::nan(""), 1.0, 1.0}};
  const auto mesh = sk::hull_mesh(hull);
  EXPECT_EQ(unbalanced_edges(mesh.triangles), 0);
  EXPECT_NEAR(enclosed_volume(mesh), 4.0 + 2.0, 1e-12);
}

TEST(HullMesh, BodyAxesMoveTheOriginFlipZAndKeepTheNormalsOutward) {
  sk::HullOffsets box;
  box.stations_m = {0.0, 10.0};
  box.waterlines_m = {0.0, 2.0};
  box.half_breadth_m.assign(2, std::vector<double>(2, 2.0));
  const auto table = sk::hull_mesh(box);
  const auto body = sk::to_body_axes(table, 4.0, 1.5);  // origin 4 m forward of the aft end, 1.5 m above the base
  ASSERT_EQ(body.vertices.size(), table.vertices.size());
  ASSERT_EQ(body.triangles.size(), table.triangles.size());
  for (std::size_t i = 0; i < body.vertices.size(); ++i) {
    EXPECT_EQ(body.vertices[i].x(), table.vertices[i].x() - 4.0);
    EXPECT_EQ(body.vertices[i].y(), table.vertices[i].y());
    EXPECT_EQ(body.vertices[i].z(), 1.5 - table.vertices[i].z());
  }
  const Eigen::Vector3d centre(1.0, 0.0, 0.5);  // the box's centre (5, 0, 1) in body axes
  for (const auto& t : body.triangles) {
    const Eigen::Vector3d a = body.vertices[t[0]], b = body.vertices[t[1]], c = body.vertices[t[2]];
    EXPECT_GT((b - a).cross(c - a).dot((a + b + c) / 3.0 - centre), 0.0);
  }
  EXPECT_EQ(unbalanced_edges(body.triangles), 0);
  EXPECT_NEAR(enclosed_volume(body), 10.0 * 4.0 * 2.0, 1e-12);
}
