#pragma once
// The body of GET /hull.json (docs/protocol.md, "HTTP"): the loaded scenario's scene hull, encoded once when the
// scenario is loaded: {"scenario": NAME, "hull": null} when it declares none, else "hull" is the mesh object.
#include <optional>
#include <string>

#include "marops/core/scenario_sections.hpp"

namespace marops::server {

std::string encode_hull_json(const std::optional<SceneHull>& hull, const std::string& scenario_name);

}  // namespace marops::server
