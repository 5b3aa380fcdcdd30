#pragma once
// The 3-D scene marops serve publishes as foxglove.SceneUpdate on /scene (docs/foxglove.md, "Scene"): the vessel's
// hull as a triangle list (the mesh of the scene's hull, the same source as GET /hull.json) in the vessel frame, and
// each crane's links as lines in the frames of the frame tree (foxglove_transforms.hpp), with the payload as a cube.
// Every entity is frame-locked, so it moves with its frame; the hull is sent once per subscription (its triangles are
// fixed), the crane entities with every message (the telescope and the wire change length).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "foxglove_transforms.hpp"
#include "marops/core/scenario_sections.hpp"

namespace marops::server::foxglove {

class SceneBuilder {
 public:
  SceneBuilder() = default;
  // hull: the scene's hull (body axes x forward, y starboard, z down, at the CG), or none.
  SceneBuilder(const FrameTree& tree, const std::optional<SceneHull>& hull);

  bool empty() const { return !tree_ || tree_->empty(); }
  std::string encode(const std::vector<double>& values, std::uint64_t time_ns, bool with_hull) const;
  static const std::string& schema();

 private:
  const FrameTree* tree_ = nullptr;
  std::string hull_entity_;  // JSON of the hull entity without its timestamp ("@T@" marks it), or empty
};

}  // namespace marops::server::foxglove
