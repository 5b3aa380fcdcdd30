#include "extends.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include "marops/config/json_reader.hpp"
#include "marops/config/scenario.hpp"
#include "paths.hpp"

namespace marops::config {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A component with a base instance's name merges into it ("parameters" key by key, other keys replace); other
// components are appended.
void merge_components(json& merged, const JsonReader& components) {
  for (const auto& c : components.elements()) {
    const std::string name = c.at("name").string();
    bool found = false;
    for (auto& bc : merged["components"]) {
      if (!bc.is_object() || bc.value("name", "") != name) continue;
      found = true;
      for (const auto& [ck, cv] : c.json().items()) {
        if (ck == "parameters" && bc.contains("parameters") && bc["parameters"].is_object() && cv.is_object()) {
          for (const auto& [pk, pv] : cv.items()) bc["parameters"][pk] = pv;
        } else {
          bc[ck] = cv;
        }
      }
    }
    if (!found) merged["components"].push_back(c.json());
  }
}

// The environment map merges field by field: the child's fields replace the base's, others are added.
void merge_environment(json& merged, const JsonReader& environment) {
  environment.require_object();
  if (!merged.contains("environment") || !merged["environment"].is_object()) merged["environment"] = json::object();
  for (const auto& [field, value] : environment.json().items()) merged["environment"][field] = value;
}

// Alarms merge by name: the child's alarm with a base alarm's name replaces it, others are appended.
void merge_alarms(json& merged, const JsonReader& alarms) {
  if (!merged.contains("alarms") || !merged["alarms"].is_array()) merged["alarms"] = json::array();
  for (const auto& a : alarms.elements()) {
    const std::string name = a.at("name").string();
    bool found = false;
    for (auto& base : merged["alarms"]) {
      if (base.is_object() && base.value("name", "") == name) {
        base = a.json();
        found = true;
      }
    }
    if (!found) merged["alarms"].push_back(a.json());
  }
}

}  // namespace

FileParameterTest file_parameter_test(const ComponentRegistry& registry) {
  // One component per type is created to read its declarations (cheap: construction only declares variables).
  auto files = std::make_shared<std::map<std::string, std::set<std::string>>>();
  return [&registry, files](const std::string& type, const std::string& name) {
    if (!registry.contains(type)) return false;
    auto found = files->find(type);
    if (found == files->end()) {
      std::set<std::string> names;
      // The component must outlive the loop: a temporary in the range expression would die before the first element.
      const auto component = registry.create(type);
      for (const auto& v : component->description().variables) {
        if (v.file_path) names.insert(v.name);
      }
      found = files->emplace(type, std::move(names)).first;
    }
    return found->second.count(name) > 0;
  };
}

// Top-level scalars (name, description, steps, duration, seed, tolerance), recording and operator_inputs replace the
// base's; connections and events are appended; components, environment and alarms merge as above; scene merges key by
// key (an extending file's scene.hull or scene.crane replaces the base's, the others stay). The base's parameter_set paths, FMU files, file-valued parameters and its scene hull's offsets file are rewritten
// relative to the extending file. Chains are allowed, cycles are errors.
json resolve_extends(const json& document, const std::string& file, std::vector<std::string>& chain,
                     const FileParameterTest& is_file_parameter) {
  if (!document.is_object() || !document.contains("extends")) return document;
  const JsonReader root(document, file);
  const JsonReader ext = root.at("extends");
  const std::string written = ext.string("the file name of the extended scenario");
  if (written.empty()) ext.expected("the file name of the extended scenario", JsonProblem::out_of_range);
  const fs::path base_path = fs::path(file).parent_path() / written;
  const std::string base_file = base_path.lexically_normal().string();
  for (const auto& c : chain) {
    if (c == base_file) ext.fail("'extends' forms a cycle through '" + base_file + "'");
  }
  chain.push_back(base_file);
  json base = resolve_extends(read_json_file(base_file, ext.where()), base_file, chain, is_file_parameter);
  if (!base.is_object()) JsonReader(base, base_file).expected("a scenario (an object)");
  const fs::path base_dir = fs::path(base_file).parent_path();
  const fs::path own_dir = fs::path(file).parent_path();
  // Paths in the base are relative to the base's file: rewrite them relative to this file's folder.
  const auto rebase = [&](json& name) {
    if (!name.is_string() || name.get<std::string>().empty()) return;
    name = path_relative_to(base_dir / name.get<std::string>(), own_dir);
  };
  if (base.contains("scene") && base["scene"].is_object() && base["scene"].contains("hull") &&
      base["scene"]["hull"].is_object() && base["scene"]["hull"].contains("offsets")) {
    rebase(base["scene"]["hull"]["offsets"]);
  }
  if (base.contains("components") && base["components"].is_array()) {
    for (auto& c : base["components"]) {
      if (!c.is_object()) continue;
      if (c.contains("parameter_set")) {
        json& sets = c["parameter_set"];
        if (sets.is_array()) {
          for (json& name : sets) rebase(name);
        } else {
          rebase(sets);
        }
      }
      if (c.contains("fmu")) rebase(c["fmu"]);  // an imported FMU's file
      if (!c.contains("parameters") || !c["parameters"].is_object() || !c.contains("type") || !c["type"].is_string()) continue;
      for (auto& [key, value] : c["parameters"].items()) {
        if (is_file_parameter(c["type"].get<std::string>(), key)) rebase(value);
      }
    }
  }
  json merged = base;
  merged.erase("extends");
  for (const auto& [key, value] : document.items()) {
    if (key == "extends") continue;
    if (key == "components") {
      merge_components(merged, root.at(key));
    } else if (key == "environment") {
      merge_environment(merged, root.at(key));
    } else if (key == "alarms") {
      merge_alarms(merged, root.at(key));
    } else if (key == "scene" && value.is_object() && merged.contains("scene") && merged["scene"].is_object()) {
      for (const auto& [entry, section] : value.items()) merged["scene"][entry] = section;
    } else if (key == "connections" || key == "events") {
      root.at(key).require_array();
      if (!merged.contains(key)) merged[key] = json::array();
      for (const auto& v : value) merged[key].push_back(v);
    } else {
      merged[key] = value;
    }
  }
  return merged;
}

}  // namespace marops::config

namespace marops {

nlohmann::json read_scenario_document(const std::string& path, const ComponentRegistry& registry) {
  std::vector<std::string> chain{std::filesystem::path(path).lexically_normal().string()};
  return config::resolve_extends(config::read_json_file(path), path, chain, config::file_parameter_test(registry));
}

}  // namespace marops
