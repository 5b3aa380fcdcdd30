#pragma once
// Setting parameter and input values of components before initialization: from a scenario's JSON (a component's
// "parameters", a parameter set file) and from value texts given from outside the file (ValueOverride).
#include <nlohmann/json.hpp>

#include "marops/config/json_reader.hpp"
#include "marops/config/scenario.hpp"
#include "marops/core/component.hpp"
#include "marops/core/system.hpp"

namespace marops::config {

// A parameters object: name -> value, or name -> [v1, v2, ...] for name[1]..name[n], applied to instance c.
void apply_parameters(Component& c, const std::string& instance, const JsonReader& parameters);

// Applies one override to its variable in the system; returns the value as stored (for the resolved scenario).
nlohmann::json apply_override(System& system, const ValueOverride& value);

}  // namespace marops::config
