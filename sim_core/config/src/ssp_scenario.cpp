#include <algorithm>
#include <cctype>
#include <filesystem>

#include "marops/config/json_reader.hpp"
#include "marops/config/ssp.hpp"
#include "marops/core/error.hpp"
#include "marops/core/suggest.hpp"
#include "scenario_load.hpp"
#include "osp_reader.hpp"
#include "ssd_reader.hpp"
#include "ssp_archive.hpp"

namespace marops {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string extension_of(const std::string& path) {
  std::string e = fs::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

// The scenario document of a system structure, with the origin of each entry.
void translate(const config::ssp::SystemStructure& s, SspDocument& d) {
  json& out = d.scenario;
  out = json::object();
  out["name"] = s.name;
  if (!s.description.empty()) out["description"] = s.description;
  d.origins[""] = s.origin;
  d.origins["/name"] = s.origin;
  const std::string experiment = s.experiment_origin.empty() ? s.origin : s.experiment_origin;
  out["base_step_s"] = s.base_step_s.value_or(config::ssp::default_base_step_s);
  d.origins["/base_step_s"] = experiment;
  const double start = s.start_time_s.value_or(0.0);
  if (s.start_time_s) {
    out["start_time_s"] = start;
    d.origins["/start_time_s"] = experiment;
  }
  if (s.seed) {
    out["seed"] = *s.seed;
    d.origins["/seed"] = experiment;
  }
  if (s.tolerance) {
    out["tolerance"] = *s.tolerance;
    d.origins["/tolerance"] = experiment;
  }
  if (s.recording) {
    out["recording"] = *s.recording;
    d.origins["/recording"] = s.recording_origin;
  }
  for (const auto& [name, value] : s.sections) {
    out[name] = value;
    d.origins["/" + name] = s.section_origins.at(name);
  }
  if (s.stop_time_s) {
    out["duration_s"] = *s.stop_time_s - start;
    d.origins["/duration_s"] = experiment;
  }
  json components = json::array();
  for (std::size_t i = 0; i < s.elements.size(); ++i) {
    const auto& e = s.elements[i];
    const std::string pointer = "/components/" + std::to_string(i);
    json c = {{"name", e.name}};
    if (e.fmu.empty()) {
      c["type"] = e.native_type;
    } else {
      c["type"] = "fmu";
      c["fmu"] = e.fmu;
    }
    if (e.step_s) c["step_s"] = *e.step_s;
    for (const auto& [key, value] : e.settings.items()) {
      c[key] = value;
      d.origins[pointer + "/" + key] = e.origin;
    }
    json parameters = json::object();
    for (const auto& p : s.parameters) {
      if (p.component != e.name) continue;
      parameters[p.variable] = p.value;
      if (!p.enumeration_item.empty()) d.enumeration_items.push_back({i, p.variable, p.enumeration_item, p.origin});
      d.origins[pointer + "/parameters/" + config::json_pointer_append("", p.variable).substr(1)] = p.origin;
    }
    if (!parameters.empty()) c["parameters"] = parameters;
    components.push_back(c);
    d.origins[pointer] = e.origin;
    for (const auto& k : e.connectors) d.connectors.push_back({e.name, k.name, k.origin});
  }
  out["components"] = components;
  json connections = json::array();
  for (std::size_t i = 0; i < s.connections.size(); ++i) {
    const auto& c = s.connections[i];
    json j = {{"from", c.start_element + "." + c.start_connector}, {"to", c.end_element + "." + c.end_connector}};
    if (c.factor != 1.0) j["factor"] = c.factor;
    if (c.offset != 0.0) j["offset"] = c.offset;
    connections.push_back(j);
    d.origins["/connections/" + std::to_string(i)] = c.origin;
  }
  if (!connections.empty()) out["connections"] = connections;
}

// "<file>: /components/1/parameters/k: msg" -> "<origin of /components/1/parameters/k>: msg"; "<file>: msg" ->
// "<name>: msg". Other texts are returned as they are.
std::string remap(const std::string& text, const SspDocument& d) {
  const std::string lead = d.file + ": ";
  if (text.compare(0, lead.size(), lead) != 0) return text;
  std::string rest = text.substr(lead.size());
  if (rest.empty() || rest[0] != '/') return d.name + ": " + rest;
  const auto end = rest.find(": ");
  const std::string pointer = rest.substr(0, end);
  const std::string tail = end == std::string::npos ? std::string() : rest.substr(end);
  // The longest pointer with an origin that leads the one named (on a token boundary): the .ssd element the entry
  // came from.
  std::string best;
  bool found = false;
  for (const auto& [p, origin] : d.origins) {
    const bool leads = pointer.compare(0, p.size(), p) == 0 && (pointer.size() == p.size() || pointer[p.size()] == '/');
    if (leads && (!found || p.size() > best.size())) {
      best = p;
      found = true;
    }
  }
  if (!found) return d.name + ": " + rest;
  return d.origins.at(best) + tail;
}

// The ssv:Enumeration values left to their variables: each item's value from the named choices of the native
// component's variable. An unknown variable or type is left to the loader's own message.
void resolve_enumeration_items(SspDocument& d, const ComponentRegistry& registry) {
  for (const auto& e : d.enumeration_items) {
    json& c = d.scenario["components"][e.component];
    const std::string type = c["type"].get<std::string>(), instance = c["name"].get<std::string>();
    const std::string lead = e.origin + ": parameter '" + e.variable + "' (ssv:Enumeration value '" + e.item + "'): ";
    const std::string hint = "; declare the enumeration in <ssd:Enumerations> and name it on the connector "
                             "(<ssc:Enumeration name=\"...\"/>) or on the value (<ssv:Enumeration name=\"...\" "
                             "value=\"" + e.item + "\"/>)";
    if (type == "fmu") {
      throw_config(lead + "neither the value nor a connector of the FMU component '" + instance +
                   "' names an enumeration, so the item has no value" + hint);
    }
    if (!registry.contains(type)) continue;
    const auto component = registry.create(type);
    const VariableDescription* v = component->description().find(e.variable);
    if (!v) continue;
    if (v->choices.empty()) {
      throw_config(lead + "no enumeration names the item, and '" + instance + "." + e.variable + "' (" + type +
                   ") has no named choices" + hint);
    }
    std::string names;
    bool found = false;
    for (const auto& choice : v->choices) {
      if (choice.name == e.item) {
        c["parameters"][e.variable] = choice.value;
        found = true;
      }
      names += (names.empty() ? "" : ", ") + choice.name;
    }
    if (!found) {
      throw_config(lead + "'" + e.item + "' is not one of the choices of '" + instance + "." + e.variable + "' (" +
                   type + "): " + names);
    }
  }
}

void check_connectors(const SspDocument& d, const System& system) {
  for (const auto& k : d.connectors) {
    const Component& c = system.component(system.instance_index(k.component));
    if (c.description().find(k.connector)) continue;
    std::vector<std::string> names;
    for (const auto& v : c.description().variables) names.push_back(v.name);
    const auto close = closest_names(k.connector, names);
    std::string hint;
    for (const auto& n : close) hint += (hint.empty() ? "" : ", ") + n;
    throw_config(k.origin + ": connector '" + k.connector + "': component '" + k.component + "' (" +
                 c.description().type_name + ") has no variable of that name" +
                 (hint.empty() ? std::string() : " (did you mean: " + hint + "?)"));
  }
}

}  // namespace

bool is_system_structure_file(const std::string& path) {
  const std::string e = extension_of(path);
  return e == ".ssd" || e == ".ssp" || config::ssp::is_osp_file(path);
}

SspDocument read_ssp_document(const std::string& path, const std::string& cache_directory) {
  SspDocument d;
  if (extension_of(path) == ".ssp") {
    d.file = config::ssp::extract_ssp(path, cache_directory);
    d.name = (fs::path(path) / "SystemStructure.ssd").string();
  } else {
    d.file = path;
    d.name = path;
  }
  translate(config::ssp::is_osp_file(path) ? config::ssp::read_osp(path) : config::ssp::read_ssd(d.file, d.name), d);
  return d;
}

Scenario load_ssp_scenario(const std::string& path, const ComponentRegistry& registry, const ScenarioOverrides& overrides) {
  SspDocument d = read_ssp_document(path);
  resolve_enumeration_items(d, registry);
  try {
    Scenario s = config::load_scenario_checked(d.scenario, d.file, registry, overrides,
                                               [&d](const System& system) { check_connectors(d, system); });
    s.file = path;
    for (auto* origins : {&s.value_origins, &s.instance_origins}) {
      for (auto& [key, origin] : *origins) origin = remap(origin, d);
    }
    for (auto& e : s.event_times) e.origin = remap(e.origin, d);
    return s;
  } catch (const Error& e) {
    throw Error(e.category(), remap(e.what(), d));
  }
}

}  // namespace marops
