#include "hull_json.hpp"

#include <nlohmann/json.hpp>

namespace marops::server {

std::string encode_hull_json(const std::optional<SceneHull>& hull, const std::string& scenario_name) {
  nlohmann::json body{{"scenario", scenario_name}, {"hull", nullptr}};
  if (!hull) return body.dump();
  nlohmann::json vertices = nlohmann::json::array(), triangles = nlohmann::json::array();
  for (const auto& v : hull->vertices)
    for (double c : v) vertices.push_back(c);
  for (const auto& t : hull->triangles)
    for (int i : t) triangles.push_back(i);
  body["hull"] = {
      {"instance", hull->instance},
      {"frame", "body axes of the instance: x forward, y starboard, z down, origin at its centre of gravity; metres"},
      {"offsets", hull->offsets_file},
      {"scaling", hull->scaling},
      {"draught_m", hull->draught_m},
      {"waterline_z_m", hull->waterline_z_m},
      {"vertex_count", hull->vertices.size()},
      {"triangle_count", hull->triangles.size()},
      {"vertices", std::move(vertices)},
      {"triangles", std::move(triangles)}};
  return body.dump();
}

}  // namespace marops::server
