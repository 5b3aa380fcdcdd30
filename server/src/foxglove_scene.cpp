#include "foxglove_scene.hpp"

#include <nlohmann/json.hpp>

#include "foxglove_wire.hpp"

namespace marops::server::foxglove {

using nlohmann::json;

namespace {

json xyz(const Eigen::Vector3d& v) { return json{{"x", v.x()}, {"y", v.y()}, {"z", v.z()}}; }
json rgba(double r, double g, double b, double a) { return json{{"r", r}, {"g", g}, {"b", b}, {"a", a}}; }
json identity_pose() {
  return json{{"position", {{"x", 0.0}, {"y", 0.0}, {"z", 0.0}}}, {"orientation", {{"x", 0.0}, {"y", 0.0}, {"z", 0.0}, {"w", 1.0}}}};
}

// An entity with no primitives yet: every list the schema requires, empty.
json entity(const std::string& id, const std::string& frame, const json& stamp) {
  json e{{"timestamp", stamp},
         {"frame_id", frame},
         {"id", id},
         {"lifetime", {{"sec", 0}, {"nsec", 0}}},
         {"frame_locked", true},
         {"metadata", json::array()}};
  for (const char* list : {"arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models"}) {
    e[list] = json::array();
  }
  return e;
}

// A line strip through points (LineType 0), metres thick.
json line(const std::vector<Eigen::Vector3d>& points, double thickness, const json& color) {
  json p = json::array();
  for (const auto& v : points) p.push_back(xyz(v));
  return json{{"type", 0},          {"pose", identity_pose()}, {"thickness", thickness}, {"scale_invariant", false},
              {"points", std::move(p)}, {"color", color},     {"colors", json::array()}, {"indices", json::array()}};
}

const Transform* find(const std::vector<Transform>& transforms, const std::string& child) {
  for (const auto& t : transforms) {
    if (t.child == child) return &t;
  }
  return nullptr;
}

}  // namespace

SceneBuilder::SceneBuilder(const FrameTree& tree, const std::optional<SceneHull>& hull) : tree_(&tree) {
  if (!hull || tree.empty() || hull->instance != tree.vessel_frame()) return;
  json e = entity("hull", tree.vessel_frame(), "@T@");
  json points = json::array(), indices = json::array();
  for (const auto& v : hull->vertices) points.push_back(xyz(flu_from_frd({v[0], v[1], v[2]})));
  for (const auto& t : hull->triangles) {
    for (int i : t) indices.push_back(i);
  }
  e["triangles"].push_back({{"pose", identity_pose()},
                            {"points", std::move(points)},
                            {"color", rgba(0.55, 0.6, 0.65, 1.0)},
                            {"colors", json::array()},
                            {"indices", std::move(indices)}});
  e["metadata"].push_back({{"key", "source"}, {"value", "scene.hull " + hull->offsets_file + " (" + hull->scaling + ")"}});
  hull_entity_ = e.dump();
}

std::string SceneBuilder::encode(const std::vector<double>& values, std::uint64_t time_ns, bool with_hull) const {
  json entities = json::array();
  const json stamp = time_json(time_ns);
  if (tree_ && !tree_->empty()) {
    const auto transforms = tree_->transforms(values);
    const json steel = rgba(0.95, 0.55, 0.1, 1.0), wire = rgba(0.1, 0.1, 0.1, 1.0);
    for (const auto& crane : tree_->cranes()) {
      const Transform* pivot = find(transforms, crane + "/main_boom");
      const Transform* knuckle = find(transforms, crane + "/outer_boom");
      const Transform* tip = find(transforms, crane + "/tip");
      const Transform* payload = find(transforms, crane + "/payload");
      if (!pivot || !knuckle || !tip || !payload) continue;
      const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
      json column = entity(crane + "/column", crane + "/slew", stamp);
      column["lines"].push_back(line({zero, Eigen::Vector3d(0, 0, pivot->translation.z()), pivot->translation}, 0.4, steel));
      json main_boom = entity(crane + "/main_boom", crane + "/main_boom", stamp);
      main_boom["lines"].push_back(line({zero, knuckle->translation}, 0.35, steel));
      json outer_boom = entity(crane + "/outer_boom", crane + "/outer_boom", stamp);
      const Eigen::Vector3d offset(tip->translation.x(), 0, 0);
      outer_boom["lines"].push_back(line({zero, offset, tip->translation}, 0.3, steel));
      json load = entity(crane + "/wire_and_payload", crane + "/payload", stamp);
      load["lines"].push_back(line({zero, -payload->translation}, 0.03, wire));
      load["cubes"].push_back({{"pose", identity_pose()},
                               {"size", {{"x", 1.0}, {"y", 1.0}, {"z", 1.0}}},
                               {"color", rgba(0.2, 0.45, 0.85, 1.0)}});
      for (auto* e : {&column, &main_boom, &outer_boom, &load}) entities.push_back(std::move(*e));
    }
  }
  std::string text = json{{"deletions", json::array()}, {"entities", std::move(entities)}}.dump();
  if (with_hull && !hull_entity_.empty()) {
    std::string hull = hull_entity_;
    const auto at = hull.find("\"@T@\"");
    if (at != std::string::npos) hull.replace(at, 5, stamp.dump());
    const auto open = text.find("\"entities\":[");
    const bool none = text.compare(open + 12, 1, "]") == 0;
    text.insert(open + 12, none ? hull : hull + ",");
  }
  return text;
}

const std::string& SceneBuilder::schema() {
  static const std::string text = [] {
    const json time{{"type", "object"},
                    {"properties", {{"sec", {{"type", "integer"}}}, {"nsec", {{"type", "integer"}, {"minimum", 0}, {"maximum", 999999999}}}}},
                    {"required", {"sec", "nsec"}}};
    const json primitives{{"type", "array"}, {"items", {{"type", "object"}}}};
    json entity{{"type", "object"},
                {"properties", {{"timestamp", time},
                                {"frame_id", {{"type", "string"}}},
                                {"id", {{"type", "string"}}},
                                {"lifetime", time},
                                {"frame_locked", {{"type", "boolean"}}},
                                {"metadata", {{"type", "array"}, {"items", {{"type", "object"},
                                                                             {"properties", {{"key", {{"type", "string"}}}, {"value", {{"type", "string"}}}}},
                                                                             {"required", {"key", "value"}}}}}}}},
                {"required", {"timestamp", "frame_id", "id", "lifetime", "frame_locked", "metadata", "arrows", "cubes",
                              "spheres", "cylinders", "lines", "triangles", "texts", "models"}}};
    for (const char* list : {"arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models"}) {
      entity["properties"][list] = primitives;
    }
    return json{{"title", "foxglove.SceneUpdate"},
                {"description", "the hull (triangle list, vessel frame) and the crane links (lines in the link frames)"},
                {"type", "object"},
                {"properties", {{"deletions", {{"type", "array"}, {"items", {{"type", "object"}}}}},
                                {"entities", {{"type", "array"}, {"items", entity}}}}},
                {"required", {"deletions", "entities"}}}
        .dump();
  }();
  return text;
}

}  // namespace marops::server::foxglove
