#include "marops/config/ssp_writer.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "marops/core/error.hpp"
#include "marops/core/time.hpp"
#include "ssd_reader.hpp"
#include "ssp_package.hpp"
#include "ssp_unit_text.hpp"
#include "ssp_xml.hpp"

namespace marops {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The XML declaration and the root element of an SSP 1.0 file: its namespace, version and name.
pugi::xml_node start_document(pugi::xml_document& d, const char* element, const char* namespace_attribute, const char* ns,
                              const std::string& name) {
  pugi::xml_node decl = d.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  pugi::xml_node root = d.append_child(element);
  root.append_attribute(namespace_attribute) = ns;
  root.append_attribute("version") = "1.0";
  root.append_attribute("name") = name.c_str();
  return root;
}

// The top-level sections of a scenario that SSP and marops's annotations do not carry.
const std::vector<std::string> unsupported_sections = {"scene"};
// The sections that may be left out: that, the recording and config::ssp::carried_sections (which marops's
// annotation carries).
const std::vector<std::string> droppable_sections = {"events", "recording", "operator_inputs", "environment", "alarms", "scene"};

constexpr const char* ns_marops_experiment = "https://marops.org/ssp/experiment";
constexpr const char* ns_marops_component = "https://marops.org/ssp/component";

// A double as 17 significant digits: it reads back as the same double.
std::string exact(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

const char* kind_of(Causality c) {
  switch (c) {
    case Causality::parameter: return "parameter";
    case Causality::input: return "input";
    case Causality::output: return "output";
    case Causality::local: break;
  }
  return "calculatedParameter";
}

const char* type_of(VariableType t) {
  switch (t) {
    case VariableType::real: return "Real";
    case VariableType::integer: return "Integer";
    case VariableType::boolean: return "Boolean";
    case VariableType::string: break;
  }
  return "String";
}

// One value of a parameter set, as the scenario's resolved document holds it.
struct Value {
  const VariableDescription* variable;
  json value;
};

// The text of a value in an .ssv: reals exact, integers as integers, booleans true/false, strings as they are.
std::string value_text(const Value& v, const std::string& where) {
  const json& x = v.value;
  switch (v.variable->type) {
    case VariableType::real:
      if (!x.is_number()) break;
      return exact(x.get<double>());
    case VariableType::integer:
      if (x.is_number_unsigned()) return std::to_string(x.get<std::uint64_t>());
      if (x.is_number_integer()) return std::to_string(x.get<std::int64_t>());
      if (x.is_number_float()) return std::to_string(static_cast<long long>(x.get<double>()));
      break;
    case VariableType::boolean:
      if (x.is_boolean()) return x.get<bool>() ? "true" : "false";
      if (x.is_number()) return x.get<double>() != 0.0 ? "true" : "false";
      break;
    case VariableType::string:
      if (x.is_string()) return x.get<std::string>();
      break;
  }
  throw_config(where + ": the value " + x.dump() + " of '" + v.variable->name + "' is not a " + type_of(v.variable->type));
}

// The files of the package: each source file once, under a name in resources/ that no other file has.
class Resources {
 public:
  // The path inside the package of `source`, copied there (once) as resources/<name> (or resources/<prefix>_<name>
  // when another file took that name).
  std::string add(const fs::path& source, const std::string& name, const std::string& prefix) {
    std::error_code ec;
    if (!fs::is_regular_file(source, ec)) throw Error(ErrorCategory::io, source.string() + ": cannot read the file to copy into the package");
    const std::string key = fs::weakly_canonical(source, ec).string();
    if (const auto it = by_source_.find(key); it != by_source_.end()) return it->second;
    std::string path = "resources/" + name;
    if (taken(path)) path = "resources/" + prefix + "_" + name;
    for (int k = 2; taken(path); ++k) path = "resources/" + prefix + "_" + std::to_string(k) + "_" + name;
    by_source_[key] = path;
    entries.push_back({path, {}, source.string()});
    return path;
  }
  std::string add_text(const std::string& name, std::string text) {
    std::string path = "resources/" + name;
    for (int k = 2; taken(path); ++k) path = "resources/" + std::to_string(k) + "_" + name;
    entries.push_back({path, std::move(text), {}});
    return path;
  }
  std::vector<fmi_export::ArchiveEntry> entries;

 private:
  bool taken(const std::string& path) const {
    return std::any_of(entries.begin(), entries.end(), [&](const fmi_export::ArchiveEntry& e) { return e.name == path; });
  }
  std::map<std::string, std::string> by_source_;
};

std::string xml_text(const pugi::xml_document& d) {
  std::ostringstream out;
  d.save(out, "  ", pugi::format_default, pugi::encoding_utf8);
  return out.str();
}

// The component's values by variable, arrays element by element ("name[1]".."name[n]"), in the order given.
std::vector<Value> values_of(const json& component, const Component& c, const std::string& where) {
  std::vector<Value> out;
  const auto it = component.find("parameters");
  if (it == component.end()) return out;
  const auto add = [&](const std::string& name, const json& value) {
    const VariableDescription* v = c.description().find(name);
    if (!v) throw_config(where + "/parameters: '" + name + "' is not a variable of " + c.description().type_name);
    out.push_back({v, value});
  };
  for (const auto& [name, value] : it->items()) {
    if (value.is_array()) {
      for (std::size_t k = 0; k < value.size(); ++k) add(name + "[" + std::to_string(k + 1) + "]", value[k]);
    } else {
      add(name, value);
    }
  }
  return out;
}

pugi::xml_node annotation(pugi::xml_node owner, const char* list, const char* type, const char* element,
                          const char* uri) {
  pugi::xml_node a = owner.append_child(list).append_child("ssc:Annotation");
  a.append_attribute("type") = type;
  pugi::xml_node holder = a.append_child(element);
  holder.append_attribute("xmlns:marops") = uri;
  return holder;
}

bool options_drop(const SspWriteOptions& options, const std::string& section) {
  return std::find(options.drop.begin(), options.drop.end(), section) != options.drop.end();
}

}  // namespace

std::vector<std::string> ssp_unsupported_sections(const Scenario& scenario) {
  std::vector<std::string> out;
  for (const auto& key : unsupported_sections) {
    const auto it = scenario.resolved.find(key);
    if (it != scenario.resolved.end() && !it->is_null() && !it->empty()) out.push_back(key);
  }
  return out;
}

void check_ssp_exportable(const Scenario& scenario, const std::string& out, const SspWriteOptions& options) {
  const System& system = scenario.execution->system();
  config::ssp::check_package_name(out);
  for (const auto& key : options.drop) {
    if (std::find(droppable_sections.begin(), droppable_sections.end(), key) != droppable_sections.end()) continue;
    std::string valid;
    for (const auto& k : droppable_sections) valid += (valid.empty() ? "" : ", ") + k;
    throw_config("--drop " + key + ": not a section that can be left out (" + valid + ")");
  }
  std::vector<std::string> refused;
  for (const auto& key : ssp_unsupported_sections(scenario)) {
    if (std::find(options.drop.begin(), options.drop.end(), key) == options.drop.end()) refused.push_back(key);
  }
  if (!refused.empty()) {
    std::string list, drop;
    for (const auto& k : refused) {
      list += (list.empty() ? "" : ", ") + k;
      drop += (drop.empty() ? "" : ",") + k;
    }
    throw_config(scenario.file + ": SSP 1.0 and marops's annotations cannot carry the scenario's " + list +
                 "; leave them out with --drop " + drop + " (the exported system then runs without them)");
  }
  for (const auto& [instance, file] : options.fmus) {
    if (!system.has_instance(instance)) throw_config("no instance '" + instance + "' to write as the FMU " + file);
  }
  const json& components = scenario.resolved.at("components");
  for (std::size_t i = 0; i < components.size(); ++i) {
    if (components[i].contains("integrator") && options.fmus.count(components[i].at("name").get<std::string>())) {
      throw_config(scenario.file + ": /components/" + std::to_string(i) +
                   "/integrator: an exported FMU does not carry its instance's integrator block (the FMU integrates "
                   "with its model's default method); remove the block to export the instance as an FMU");
    }
  }
}

SspWriteSummary write_ssp(const Scenario& scenario, const std::string& out, const SspWriteOptions& options) {
  const json& doc = scenario.resolved;
  const System& system = scenario.execution->system();
  const fs::path folder = fs::absolute(scenario.file).parent_path();
  SspWriteSummary summary;

  check_ssp_exportable(scenario, out, options);

  pugi::xml_document d;
  pugi::xml_node root = start_document(d, "ssd:SystemStructureDescription", "xmlns:ssd", config::ssp::ns_ssd, scenario.name);
  root.insert_attribute_after("xmlns:ssc", root.attribute("xmlns:ssd")) = config::ssp::ns_ssc;
  if (!scenario.description.empty()) root.append_attribute("description") = scenario.description.c_str();
  root.append_attribute("generationTool") = "marops export-ssp";
  pugi::xml_node sys = root.append_child("ssd:System");
  sys.append_attribute("name") = scenario.name.c_str();
  pugi::xml_node elements = sys.append_child("ssd:Elements");

  Resources resources;
  std::set<std::string> units;
  // The connected variables of each instance.
  std::map<std::string, std::set<std::string>> connected;
  for (const Connection& c : system.connections()) {
    for (const std::string* end : {&c.from, &c.to}) {
      const VariableHandle h = system.resolve(*end);
      connected[system.name(h.instance)].insert(system.variable(h).name);
    }
  }

  const json& components = doc.at("components");
  for (std::size_t i = 0; i < components.size(); ++i) {
    const json& rc = components[i];
    const std::string where = scenario.file + ": /components/" + std::to_string(i);
    const std::string name = rc.at("name").get<std::string>();
    const std::size_t index = system.instance_index(name);
    const Component& component = system.component(index);
    const auto fmu = options.fmus.find(name);
    const bool is_fmu = fmu != options.fmus.end() || rc.at("type") == "fmu";
    pugi::xml_node e = elements.append_child("ssd:Component");
    e.append_attribute("name") = name.c_str();
    if (fmu != options.fmus.end()) {
      e.append_attribute("type") = config::ssp::fmu_component_type;
      e.append_attribute("source") = resources.add(fmu->second, name + ".fmu", name).c_str();
    } else if (is_fmu) {
      const fs::path file = folder / rc.at("fmu").get<std::string>();
      e.append_attribute("type") = config::ssp::fmu_component_type;
      e.append_attribute("source") = resources.add(file, file.filename().string(), name).c_str();
    } else {
      e.append_attribute("type") = config::ssp::marops_component_type;
      e.append_attribute("source") = (std::string(config::ssp::marops_source_scheme) + rc.at("type").get<std::string>()).c_str();
    }

    // An exported instance holds its values; any other has them in its parameter set.
    const std::vector<Value> values = fmu != options.fmus.end() ? std::vector<Value>{} : values_of(rc, component, where);
    std::set<std::string> declared = connected[name];
    for (const auto& v : values) declared.insert(v.variable->name);
    pugi::xml_node connectors = e.append_child("ssd:Connectors");
    for (const auto& v : component.description().variables) {
      if (!declared.count(v.name)) continue;
      pugi::xml_node k = connectors.append_child("ssd:Connector");
      k.append_attribute("name") = v.name.c_str();
      k.append_attribute("kind") = kind_of(v.causality);
      pugi::xml_node t = k.append_child((std::string("ssc:") + type_of(v.type)).c_str());
      if (v.type == VariableType::real && !v.unit.empty()) {
        t.append_attribute("unit") = v.unit.c_str();
        units.insert(v.unit);
      }
    }
    if (connectors.first_child().empty()) e.remove_child(connectors);

    if (!values.empty()) {
      pugi::xml_document set;
      pugi::xml_node ps = start_document(set, "ssv:ParameterSet", "xmlns:ssv", config::ssp::ns_ssv, name);
      pugi::xml_node list = ps.append_child("ssv:Parameters");
      for (const Value& v : values) {
        std::string text = value_text(v, where + "/parameters");
        if (v.variable->file_path && !is_fmu && !text.empty()) {
          const fs::path data = fs::path(text).is_absolute() ? fs::path(text) : folder / text;
          text = resources.add(data, data.filename().string(), name);
        }
        pugi::xml_node p = list.append_child("ssv:Parameter");
        p.append_attribute("name") = v.variable->name.c_str();
        p.append_child((std::string("ssv:") + type_of(v.variable->type)).c_str()).append_attribute("value") = text.c_str();
        ++summary.values;
      }
      const std::string file = resources.add_text(name + ".ssv", xml_text(set));
      pugi::xml_node b = e.append_child("ssd:ParameterBindings").append_child("ssd:ParameterBinding");
      b.append_attribute("source") = file.c_str();
    }
    // marops's component annotation: the step, an FMU's isolation and timeout, the integrator block.
    if (system.step_multiple(index) != 1 || rc.contains("isolation") || rc.contains("timeout_s") || rc.contains("integrator")) {
      pugi::xml_node m =
          annotation(e, "ssd:Annotations", config::ssp::component_annotation, "marops:Component", ns_marops_component);
      if (system.step_multiple(index) != 1) {
        m.append_attribute("stepSize") = exact(to_seconds(scenario.base_step * system.step_multiple(index))).c_str();
      }
      if (rc.contains("isolation")) m.append_attribute("isolation") = rc["isolation"].get<std::string>().c_str();
      if (rc.contains("timeout_s")) m.append_attribute("timeout_s") = exact(rc["timeout_s"].get<double>()).c_str();
      if (rc.contains("integrator")) {
        pugi::xml_node in = m.append_child("marops:Integrator");
        for (const auto& [key, value] : rc["integrator"].items()) {
          in.append_attribute(key.c_str()) = value.is_string() ? value.get<std::string>().c_str() : exact(value.get<double>()).c_str();
        }
      }
    }
    ++summary.components;
  }

  if (!system.connections().empty()) {
    pugi::xml_node list = sys.append_child("ssd:Connections");
    for (const Connection& c : system.connections()) {
      const VariableHandle from = system.resolve(c.from);
      const VariableHandle to = system.resolve(c.to);
      const VariableDescription& a = system.variable(from);
      const VariableDescription& b = system.variable(to);
      pugi::xml_node n = list.append_child("ssd:Connection");
      n.append_attribute("startElement") = system.name(from.instance).c_str();
      n.append_attribute("startConnector") = a.name.c_str();
      n.append_attribute("endElement") = system.name(to.instance).c_str();
      n.append_attribute("endConnector") = b.name.c_str();
      // The scenario's factor is the whole conversion: the reader must not convert the units again.
      if (a.type == VariableType::real && b.type == VariableType::real && !a.unit.empty() && !b.unit.empty() && a.unit != b.unit) {
        n.append_attribute("suppressUnitConversion") = "true";
      }
      if (c.factor != 1.0 || c.offset != 0.0) {
        pugi::xml_node t = n.append_child("ssc:LinearTransformation");
        t.append_attribute("factor") = exact(c.factor).c_str();
        t.append_attribute("offset") = exact(c.offset).c_str();
      }
      ++summary.connections;
    }
  }

  pugi::xml_node unit_list = root.append_child("ssd:Units");
  for (const auto& text : units) {
    const auto u = config::ssp::unit_from_text(text);
    if (!u) continue;  // a unit the writer cannot spell in SI terms: the connector names it, undefined
    pugi::xml_node n = unit_list.append_child("ssc:Unit");
    n.append_attribute("name") = text.c_str();
    pugi::xml_node base = n.append_child("ssc:BaseUnit");
    static const char* names[8] = {"kg", "m", "s", "A", "K", "mol", "cd", "rad"};
    for (std::size_t k = 0; k < 8; ++k) {
      if (u->exponents[k] != 0) base.append_attribute(names[k]) = u->exponents[k];
    }
    if (u->factor != 1.0) base.append_attribute("factor") = exact(u->factor).c_str();
    ++summary.units;
  }
  if (unit_list.first_child().empty()) root.remove_child(unit_list);

  pugi::xml_node experiment = root.append_child("ssd:DefaultExperiment");
  experiment.append_attribute("startTime") = exact(to_seconds(scenario.start_time)).c_str();
  if (scenario.duration > 0) experiment.append_attribute("stopTime") = exact(to_seconds(scenario.start_time + scenario.duration)).c_str();
  pugi::xml_node marops = annotation(experiment, "ssd:Annotations", config::ssp::experiment_annotation,
                                     "marops:Experiment", ns_marops_experiment);
  marops.append_attribute("baseStep") = exact(to_seconds(scenario.base_step)).c_str();
  marops.append_attribute("seed") = std::to_string(scenario.seed).c_str();
  marops.append_attribute("tolerance") = exact(scenario.tolerance).c_str();
  if (const auto r = doc.find("recording"); r != doc.end() && !options_drop(options, "recording")) {
    pugi::xml_node recording = marops.append_child("marops:Recording");
    if (const auto d = r->find("decimation"); d != r->end()) recording.append_attribute("decimation") = std::to_string(d->get<long long>()).c_str();
    if (const auto v = r->find("variables"); v != r->end()) {
      for (const auto& name : *v) recording.append_child("marops:Variable").append_attribute("name") = name.get<std::string>().c_str();
    }
  }
  for (const char* name : config::ssp::carried_sections) {
    const auto section = doc.find(name);
    if (section == doc.end() || section->is_null() || options_drop(options, name)) continue;
    pugi::xml_node n = marops.append_child("marops:Section");
    n.append_attribute("name") = name;
    n.text() = section->dump().c_str();  // nlohmann writes doubles that read back exactly
  }

  for (const auto& e : resources.entries) summary.files.push_back(e.name);
  config::ssp::write_package(out, xml_text(d), resources.entries);
  return summary;
}

}  // namespace marops
