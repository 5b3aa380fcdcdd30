#pragma once
// "extends": a scenario may start from another one and add to or override it (docs/scenarios.md).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace marops::config {

// Returns the document with its "extends" chain merged in (the document itself when it has none). chain holds the
// files already on the way (normalized), for cycle detection. Throws Error(config) naming file and JSON path.
nlohmann::json resolve_extends(const nlohmann::json& document, const std::string& file, std::vector<std::string>& chain);

}  // namespace marops::config
