#pragma once
// "extends": a scenario may start from another one and add to or override it (docs/scenarios.md).
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "marops/core/registry.hpp"

namespace marops::config {

// Whether parameter `name` of a component type names a file (VariableDescription::file_path): such values in an
// extended scenario are paths relative to it.
using FileParameterTest = std::function<bool(const std::string& type, const std::string& name)>;
// The test from a registry's declarations (unknown types and names: false; the loader reports them later).
FileParameterTest file_parameter_test(const ComponentRegistry& registry);

// Returns the document with its "extends" chain merged in (the document itself when it has none). chain holds the
// files already on the way (normalized), for cycle detection. Throws Error(config) naming file and JSON path.
nlohmann::json resolve_extends(const nlohmann::json& document, const std::string& file, std::vector<std::string>& chain,
                               const FileParameterTest& is_file_parameter);

}  // namespace marops::config
