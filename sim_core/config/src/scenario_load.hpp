#pragma once
// The scenario loader with a check of the assembled components before anything names their variables (connections,
// overrides, recording): the SSP import checks its declared connectors there, at their own lines.
#include <functional>

#include "marops/config/scenario.hpp"
#include "marops/core/system.hpp"

namespace marops::config {

using ComponentsCheck = std::function<void(const System&)>;

Scenario load_scenario_checked(const nlohmann::json& document, const std::string& file, const ComponentRegistry& registry,
                               const ScenarioOverrides& overrides, const ComponentsCheck& after_components);

}  // namespace marops::config
