#include "marops/fmi_export/component_spec.hpp"

#include <nlohmann/json.hpp>

#include "marops/core/error.hpp"

namespace marops::fmi_export {

using nlohmann::json;

std::string spec_json(const ComponentSpec& spec) {
  json parameters = json::array();
  for (const ParameterValue& p : spec.parameters) {
    json entry{{"name", p.name}};
    switch (p.type) {
      case VariableType::real: entry["real"] = p.real; break;
      case VariableType::integer: entry["integer"] = p.integer; break;
      case VariableType::boolean: entry["boolean"] = p.integer != 0; break;
      case VariableType::string: entry["string"] = p.text; break;
    }
    parameters.push_back(entry);
  }
  const json root{{"type", spec.type}, {"guid", spec.guid}, {"seed", spec.seed}, {"parameters", parameters}};
  return root.dump(2) + "\n";
}

ComponentSpec parse_spec(const std::string& text, const std::string& file) {
  try {
    const json root = json::parse(text);
    ComponentSpec spec;
    spec.type = root.at("type").get<std::string>();
    spec.guid = root.at("guid").get<std::string>();
    spec.seed = root.at("seed").get<std::uint64_t>();
    for (const json& entry : root.at("parameters")) {
      ParameterValue p;
      p.name = entry.at("name").get<std::string>();
      if (entry.contains("real")) {
        p.type = VariableType::real;
        p.real = entry["real"].get<double>();
      } else if (entry.contains("integer")) {
        p.type = VariableType::integer;
        p.integer = entry["integer"].get<std::int64_t>();
      } else if (entry.contains("boolean")) {
        p.type = VariableType::boolean;
        p.integer = entry["boolean"].get<bool>() ? 1 : 0;
      } else {
        p.type = VariableType::string;
        p.text = entry.at("string").get<std::string>();
      }
      spec.parameters.push_back(p);
    }
    return spec;
  } catch (const json::exception& e) {
    throw Error(ErrorCategory::config, file + ": " + e.what());
  }
}

}  // namespace marops::fmi_export
