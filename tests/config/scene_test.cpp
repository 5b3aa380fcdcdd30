// The scenario's scene hull (docs/scenarios.md, "Scene"): the R/V Gunnerus mesh the server serves, against the scaled
// table it comes from (closed surface, counts, extents, displaced volume), and the section's errors.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "marops/config/scenario.hpp"
#include "marops/config/scene.hpp"
#include "marops/core/error.hpp"
#include "marops/models/register.hpp"
#include "marops/models/seakeeping/hull_placement.hpp"
#include "marops/models/seakeeping/hydrostatics.hpp"

#include "../common/mesh_checks.hpp"
#include "scenario_fixture.hpp"

namespace marops {

namespace fs = std::filesystem;
namespace sk = models::seakeeping;

namespace {

const std::string kSource = MAROPS_SOURCE_DIR;

Eigen::Vector3d vertex(const SceneHull& h, int i) {
  const auto& v = h.vertices[static_cast<std::size_t>(i)];
  return {v[0], v[1], v[2]};
}

// The table the scene hull must be: the offsets scaled to vesselModel's particulars (as the database's hull).
struct Reference {
  sk::HullPlacement place;
  sk::HullOffsets scaled;
};
Reference reference(const Scenario& s) {
  const System& system = s.execution->system();
  const sk::VesselParticulars v = config::vessel_particulars(
      [&](const std::string& name) { return s.execution->get_real(system.resolve("vesselModel." + name)); });
  const sk::HullOffsets raw = sk::read_hull_offsets_csv(kSource + "/scenarios/data/gunnerus_hull_offsets.csv");
  Reference r;
  r.place = sk::place_hull(raw, v);
  r.scaled = sk::scale_hull_to_targets(raw, r.place.targets, sk::ScalingMode::proportional).hull;
  return r;
}

class Scene : public test_support::ScenarioFixture {
 protected:
  Scene() : ScenarioFixture("scene_test") {}
  // gunnerus_dp.json extended with another scene.
  std::string gunnerus_with_scene(const std::string& scene) {
    return write("g.json", R"({"extends": ")" + kSource + R"(/scenarios/gunnerus_dp.json", "name": "g", "scene": )" +
                               scene + "}");
  }
};

TEST(SceneHull, GunnerusIsTheScaledTableClosedInBodyAxes) {
  const Scenario s = load_scenario(kSource + "/scenarios/gunnerus_dp.json", models::builtin_registry());
  ASSERT_TRUE(s.hull.has_value());
  const SceneHull& h = *s.hull;
  EXPECT_EQ(h.instance, "vesselModel");
  EXPECT_EQ(h.scaling, "proportional");
  const Reference ref = reference(s);
  const double kg = ref.place.kg_m, x_cg = ref.place.cg_from_aft_end_m(), T = ref.place.draught_m;
  EXPECT_EQ(h.draught_m, T);
  EXPECT_EQ(h.waterline_z_m, kg - T);

  // Counts: the table's 64 stations x 17 waterlines (16 and the draught) on both sides, less the zero-width cells
  // shared on the centreline and the fins; pinned (a separate script of the same rules gave the same numbers).
  EXPECT_EQ(h.vertices.size(), 1514u);
  EXPECT_EQ(h.triangles.size(), 3026u);
  // Closed and consistently wound: every edge is used as often in each direction.
  EXPECT_EQ(marops::testing::unbalanced_edges(h.triangles), 0);
  Eigen::Vector3d area_vector = Eigen::Vector3d::Zero();  // zero for a closed surface
  for (const auto& t : h.triangles) {
    const Eigen::Vector3d a = vertex(h, t[0]), b = vertex(h, t[1]), c = vertex(h, t[2]);
    area_vector += 0.5 * (b - a).cross(c - a);
  }
  EXPECT_LT(area_vector.norm(), 1e-9);

  // Extents against the scaled table, exactly up to one rounding of x - x_cg (1e-12 m): length = the table's
  // 36.25 m (length_overall), beam = twice its widest half-breadth, from the keel (z = KG) to the top (7.5 m).
  Eigen::Vector3d lo = vertex(h, 0), hi = lo;
  double waterline_half_beam = 0.0;
  for (int i = 0; i < static_cast<int>(h.vertices.size()); ++i) {
    lo = lo.cwiseMin(vertex(h, i));
    hi = hi.cwiseMax(vertex(h, i));
    if (h.vertices[static_cast<std::size_t>(i)][2] == h.waterline_z_m)
      waterline_half_beam = std::max(waterline_half_beam, std::abs(h.vertices[static_cast<std::size_t>(i)][1]));
  }
  const double length_overall = s.execution->get_real(s.execution->system().resolve("vesselModel.length_overall"));
  EXPECT_NEAR(hi.x() - lo.x(), length_overall, 1e-12);
  EXPECT_NEAR(lo.x(), ref.scaled.stations_m.front() - x_cg, 1e-12);
  EXPECT_NEAR(hi.y(), ref.scaled.max_half_breadth_m(), 1e-12);
  EXPECT_EQ(lo.y(), -hi.y());
  EXPECT_NEAR(hi.z() - h.waterline_z_m, T, 1e-12);  // draught: keel below the waterline
  EXPECT_NEAR(lo.z(), kg - ref.scaled.waterlines_m.back(), 1e-12);
  const sk::Hydrostatics hs = sk::compute_hydrostatics(ref.scaled, T);
  EXPECT_NEAR(waterline_half_beam, hs.waterline_half_breadth_max_m, 1e-12);
  // The documented beam (9.6 m) within 10 %: the scaling widens the waterline by 9 % to meet the waterplane area
  // and centre of the parameter set (docs/models/hull.md).
  const double beam = s.execution->get_real(s.execution->system().resolve("vesselModel.beam"));
  EXPECT_NEAR(2.0 * waterline_half_beam, beam, 0.10 * beam);

  // Displaced volume from the mesh: V = sum over the triangles below the waterline of (z_c - z_wl) n_z A (divergence
  // theorem with F = (0, 0, z - z_wl), which vanishes on the waterplane; every triangle lies wholly on one side since
  // the draught is a waterline of the table). The hydrostatics integrate the bilinear surface through the cells; two
  // triangles on the diagonal a-c of a cell enclose A (y_a + y_c - y_b - y_d) / 12 more than the bilinear patch (A:
  // the cell's area in x-z), on each side. So the mesh volume must equal V_hydro + that sum exactly (to rounding,
  // 1e-9 relative), and the sum's absolute value bounds the difference.
  double v_mesh = 0.0;
  for (const auto& t : h.triangles) {
    const Eigen::Vector3d a = vertex(h, t[0]), b = vertex(h, t[1]), c = vertex(h, t[2]);
    if (std::min({a.z(), b.z(), c.z()}) < h.waterline_z_m) continue;
    v_mesh += 0.5 * (b - a).cross(c - a).z() * ((a.z() + b.z() + c.z()) / 3.0 - h.waterline_z_m);
  }
  const auto& x = ref.scaled.stations_m;
  const auto& z = ref.scaled.waterlines_m;
  const auto y = [&](std::size_t w, std::size_t st) {
    return ref.scaled.has_hull(w, st) ? ref.scaled.half_breadth_m[w][st] : 0.0;
  };
  double twist = 0.0, bound = 0.0;
  for (std::size_t w = 0; z[w + 1] <= T; ++w) {
    for (std::size_t st = 0; st + 1 < x.size(); ++st) {
      const double area = (x[st + 1] - x[st]) * (z[w + 1] - z[w]);
      const double d = y(w, st + 1) + y(w + 1, st) - y(w, st) - y(w + 1, st + 1);  // diagonal (s+1, w)-(s, w+1)
      twist += 2.0 * area * d / 12.0;
      bound += 2.0 * area * std::abs(d) / 12.0;
    }
  }
  std::printf("Gunnerus scene hull: %zu vertices, %zu triangles; volume below the waterline: mesh %.4f m3, "
              "hydrostatics %.4f m3 (difference %.3g %%, triangulation bound %.3g %%)\n",
              h.vertices.size(), h.triangles.size(), v_mesh, hs.volume_m3,
              100.0 * (v_mesh - hs.volume_m3) / hs.volume_m3, 100.0 * bound / hs.volume_m3);
  EXPECT_NEAR(v_mesh, hs.volume_m3 + twist, 1e-9 * hs.volume_m3);
  EXPECT_LE(std::abs(v_mesh - hs.volume_m3), bound + 1e-9 * hs.volume_m3);
  EXPECT_NEAR(hs.volume_m3, ref.place.targets.volume_m3, 1e-9 * hs.volume_m3);  // the scaling meets the target
}

TEST(SceneHull, ScenarioWithoutSceneHasNone) {
  const Scenario s =
      load_scenario(kSource + "/scenarios/examples/mass_spring_damper.json", models::builtin_registry());
  EXPECT_FALSE(s.hull.has_value());
}

TEST_F(Scene, ErrorsNameTheJsonPath) {
  EXPECT_NE(error_of(gunnerus_with_scene(R"({"hull": {"offsets": "x.csv", "instance": "ship"}})"))
                .find("/scene/hull/instance: no instance 'ship'"),
            std::string::npos);
  EXPECT_NE(error_of(gunnerus_with_scene(R"({"hull": {"offsets": "x.csv", "instance": "dpController"}})"))
                .find("/scene/hull/instance: instance 'dpController' has no parameter 'draught'"),
            std::string::npos);
  const std::string offsets = kSource + "/scenarios/data/gunnerus_hull_offsets.csv";
  EXPECT_NE(error_of(gunnerus_with_scene(R"({"hull": {"offsets": ")" + offsets +
                                         R"(", "instance": "vesselModel", "scaling": "stretch"}})"))
                .find("/scene/hull/scaling: expected \"proportional\", \"beam_preserving\" or \"none\""),
            std::string::npos);
  EXPECT_NE(error_of(gunnerus_with_scene(R"({"hull": {"offsets": "missing.csv", "instance": "vesselModel"}})"))
                .find("/scene/hull/offsets: "),
            std::string::npos);
  EXPECT_NE(error_of(gunnerus_with_scene(R"({"hull": {"instance": "vesselModel", "colour": 1}})")).find("colour"),
            std::string::npos);
}

TEST_F(Scene, ExtendingRebasesTheOffsetsAndUnscaledKeepsTheTable) {
  // gunnerus_dp.json's offsets path is relative to scenarios/: extended from another folder it still resolves.
  const Scenario inherited =
      load_scenario(write("i.json", R"({"extends": ")" + kSource + R"(/scenarios/gunnerus_dp.json", "name": "i"})"),
                    models::builtin_registry());
  ASSERT_TRUE(inherited.hull.has_value());
  EXPECT_EQ(inherited.hull->triangles.size(), 3026u);
  const std::string offsets = kSource + "/scenarios/data/gunnerus_hull_offsets.csv";
  const std::string scene =
      R"({"hull": {"offsets": ")" + offsets + R"(", "instance": "vesselModel", "scaling": "none"}})";
  const Scenario raw = load_scenario(gunnerus_with_scene(scene), models::builtin_registry());
  ASSERT_TRUE(raw.hull.has_value());
  EXPECT_EQ(raw.hull->scaling, "none");
  double half_beam = 0.0;
  for (const auto& v : raw.hull->vertices) half_beam = std::max(half_beam, v[1]);
  EXPECT_NEAR(half_beam, sk::read_hull_offsets_csv(offsets).max_half_breadth_m(), 1e-12);  // the table as it is
}

TEST_F(Scene, CraneNamesTheInstanceDrawnAndMergesWithTheInheritedHull) {
  const Scenario crane = load_scenario(kSource + "/scenarios/gunnerus_crane.json", models::builtin_registry());
  ASSERT_TRUE(crane.crane.has_value());
  EXPECT_EQ(crane.crane->instance, "crane");
  ASSERT_TRUE(crane.hull.has_value()) << "the hull of gunnerus_dp.json stays beside the crane";
  EXPECT_EQ(crane.hull->instance, "vesselModel");
  const Scenario inherited =
      load_scenario(kSource + "/scenarios/case_studies/case2_crane_operations.json", models::builtin_registry());
  ASSERT_TRUE(inherited.crane.has_value());
  EXPECT_EQ(inherited.crane->instance, "crane");
  // Without the entry there is no crane to draw, whatever the instances.
  EXPECT_FALSE(load_scenario(kSource + "/scenarios/gunnerus_dp.json", models::builtin_registry()).crane.has_value());
  EXPECT_FALSE(load_scenario(kSource + "/scenarios/examples/crane_slew.json", models::builtin_registry()).crane.has_value());
}

TEST_F(Scene, CraneErrorsNameTheJsonPathAndTheMissingVariable) {
  EXPECT_NE(error_of(gunnerus_with_scene(R"({"crane": {"instance": "jib"}})")).find("/scene/crane/instance: no instance 'jib'"),
            std::string::npos);
  EXPECT_NE(error_of(gunnerus_with_scene(R"({"crane": {"instance": "dpController"}})"))
                .find("/scene/crane/instance: instance 'dpController' has no variable 'slewAngle'"),
            std::string::npos);
  EXPECT_NE(error_of(gunnerus_with_scene(R"({"crane": {"instance": "vesselModel", "size": 2}})")).find("size"),
            std::string::npos);
  EXPECT_NE(error_of(gunnerus_with_scene(R"({"crane": {}})")).find("/scene/crane"), std::string::npos);
}

}  // namespace

}  // namespace marops

