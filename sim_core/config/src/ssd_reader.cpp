#include "ssd_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "marops/core/error.hpp"
#include "marops/core/exact_integer.hpp"
#include "marops/core/suggest.hpp"
#include "ssp_enumerations.hpp"
#include "ssp_parameters.hpp"
#include "ssp_units.hpp"
#include "ssp_xml.hpp"

namespace marops::config::ssp {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> connector_kinds = {"input", "output", "parameter", "calculatedParameter", "inout"};
const std::vector<std::string> connector_types = {"Real", "Integer", "Boolean", "String", "Enumeration", "Binary"};

std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates) {
  const auto close = closest_names(name, candidates);
  if (close.empty()) return {};
  std::string out;
  for (const auto& c : close) out += (out.empty() ? "" : ", ") + c;
  return " (did you mean: " + out + "?)";
}

Connector read_connector(const XmlFile& f, const pugi::xml_node& n, const Enumerations& enumerations) {
  Connector c;
  c.name = f.required(n, "name", "the connector's name: the variable of the component");
  c.kind = f.required(n, "kind", "input, output, parameter, calculatedParameter or inout");
  c.origin = f.where(n);
  if (std::find(connector_kinds.begin(), connector_kinds.end(), c.kind) == connector_kinds.end()) {
    f.fail(n, "connector '" + c.name + "': kind '" + c.kind + "'; expected input, output, parameter, calculatedParameter or inout");
  }
  for (const pugi::xml_node t : f.elements(n)) {
    const std::string local = f.local_name(t);
    if (f.namespace_of(t) == ns_ssc && std::find(connector_types.begin(), connector_types.end(), local) != connector_types.end()) {
      if (const auto unit = f.optional(t, "unit")) c.unit = *unit;
      if (const auto e = f.optional(t, "name"); e && local == "Enumeration") {
        if (!enumerations.count(*e)) {
          f.fail(t, "connector '" + c.name + "': enumeration '" + *e + "' is not declared in the .ssd's "
                    "<ssd:Enumerations> (declared: " + enumeration_names(enumerations) + ")");
        }
        c.enumeration = *e;
      }
    } else if (!f.is(t, ns_ssd, "ConnectorGeometry") && local != "Annotations") {
      f.fail(t, "unexpected element <" + std::string(t.name()) + "> in connector '" + c.name +
                    "'; expected ssc:Real, ssc:Integer, ssc:Boolean, ssc:String, ssc:Enumeration or ssd:ConnectorGeometry");
    }
  }
  return c;
}

// marops's annotation of a component (other annotations are skipped): its step (stepSize, seconds), its FMU's
// isolation and timeout_s, and a child Integrator whose attributes are the keys of a scenario's "integrator" block.
// The attributes sit on the annotation's element (or on the ssc:Annotation itself).
void read_component_annotations(const XmlFile& f, const pugi::xml_node& list, Element& e) {
  for (const pugi::xml_node a : f.elements(list)) {
    if (!f.is(a, ns_ssc, "Annotation") || f.optional(a, "type").value_or("") != component_annotation) continue;
    pugi::xml_node holder = a;
    for (const pugi::xml_node c : f.elements(a)) {
      if (f.local_name(c) == "Component") holder = c;
    }
    if (holder.attribute("stepSize")) {
      e.step_s = f.number(holder, "stepSize", "a positive number of seconds");
      if (*e.step_s <= 0) f.fail(holder, "stepSize must be > 0");
    }
    if (holder.attribute("isolation")) e.settings["isolation"] = holder.attribute("isolation").value();
    if (holder.attribute("timeout_s")) e.settings["timeout_s"] = f.number(holder, "timeout_s", "a number of seconds");
    for (const pugi::xml_node c : f.elements(holder)) {
      if (f.local_name(c) != "Integrator") continue;
      nlohmann::json integrator = nlohmann::json::object();
      for (const pugi::xml_attribute at : c.attributes()) {
        const std::string key = at.name();
        if (key == "method") integrator[key] = at.value();
        else if (key == "max_steps") {
          const double n = f.number(c, at.name(), "an integer");
          if (is_exact_integer(n) && n >= 0) integrator[key] = static_cast<std::uint64_t>(n);
          else integrator[key] = n;  // refused by the scenario loader, at this line
        }
        else if (key.rfind("xmlns", 0) != 0) integrator[key] = f.number(c, at.name(), "a number");
      }
      e.settings["integrator"] = integrator;
    }
    if (!e.step_s && e.settings.empty()) {
      f.fail(a, std::string("annotation ") + component_annotation +
                    " without stepSize (the component's step in seconds), isolation, timeout_s or an Integrator");
    }
  }
}

Element read_component(const XmlFile& f, const pugi::xml_node& n, const Enumerations& enumerations) {
  Element e;
  e.name = f.required(n, "name", "the component's instance name");
  e.origin = f.where(n);
  const std::string type = f.optional(n, "type").value_or(fmu_component_type);
  const std::string source = f.required(n, "source", "the FMU file, relative to the .ssd, or marops:<type>");
  if (type == fmu_component_type) {
    e.fmu = source;
  } else if (type == marops_component_type) {
    const std::string scheme = marops_source_scheme;
    if (source.compare(0, scheme.size(), scheme) != 0 || source.size() == scheme.size()) {
      f.fail(n, "component '" + e.name + "' of type " + type + ": source '" + source +
                    "'; expected marops:<component type>, e.g. marops:MassSpringDamper");
    }
    e.native_type = source.substr(scheme.size());
  } else {
    f.fail(n, "component '" + e.name + "': type '" + type + "'; marops imports \"" + fmu_component_type +
                  "\" (an FMU) and \"" + marops_component_type + "\" (a marops component, source=\"marops:<type>\")");
  }
  for (const pugi::xml_node c : f.elements(n)) {
    if (f.is(c, ns_ssd, "Connectors")) {
      for (const pugi::xml_node k : f.children(c, ns_ssd, {"Connector"})) {
        Connector connector = read_connector(f, k, enumerations);
        for (const auto& other : e.connectors) {
          if (other.name == connector.name) f.fail(k, "connector '" + connector.name + "' of '" + e.name + "' is declared twice (first at " + other.origin + ")");
        }
        e.connectors.push_back(connector);
      }
    } else if (f.local_name(c) == "Annotations") {
      read_component_annotations(f, c, e);
    } else if (!f.is(c, ns_ssd, "ParameterBindings") && !f.is(c, ns_ssd, "ElementGeometry")) {
      f.fail(c, "unexpected element <" + std::string(c.name()) + "> in component '" + e.name +
                    "'; expected ssd:Connectors, ssd:ParameterBindings, ssd:ElementGeometry or ssd:Annotations");
    }
  }
  return e;
}

const Element& element_named(const XmlFile& f, const pugi::xml_node& n, const SystemStructure& s, const char* attribute,
                             const char* connector_attribute) {
  const auto name = f.optional(n, attribute);
  if (!name) {
    f.fail(n, std::string("a connection without ") + attribute + " joins a connector of the system itself ('" +
                  f.required(n, connector_attribute, "the connector") +
                  "'): marops connects components only (a system's own connectors are not supported)");
  }
  std::vector<std::string> names;
  for (const auto& e : s.elements) {
    if (e.name == *name) return e;
    names.push_back(e.name);
  }
  f.fail(n, std::string(attribute) + " '" + *name + "': the system has no component of that name" + did_you_mean(*name, names));
}

const Connector& connector_named(const XmlFile& f, const pugi::xml_node& n, const Element& e, const char* attribute) {
  const std::string name = f.required(n, attribute, "the connector's name");
  std::vector<std::string> names;
  for (const auto& c : e.connectors) {
    if (c.name == name) return c;
    names.push_back(c.name);
  }
  f.fail(n, std::string(attribute) + " '" + name + "': component '" + e.name + "' declares no connector of that name in its "
                "<ssd:Connectors>" + did_you_mean(name, names));
}

Connection read_connection(const XmlFile& f, const pugi::xml_node& n, const SystemStructure& s, const Units& units) {
  Connection c;
  c.origin = f.where(n);
  const Element& start = element_named(f, n, s, "startElement", "startConnector");
  const Element& end = element_named(f, n, s, "endElement", "endConnector");
  const Connector& from = connector_named(f, n, start, "startConnector");
  const Connector& to = connector_named(f, n, end, "endConnector");
  c.start_element = start.name;
  c.start_connector = from.name;
  c.end_element = end.name;
  c.end_connector = to.name;
  if (from.kind == "input") f.fail(n, "a connection starts at the input '" + start.name + "." + from.name + "' (declared at " + from.origin + "); it starts at an output");
  if (to.kind == "output" || to.kind == "calculatedParameter") {
    f.fail(n, "a connection ends at the " + to.kind + " '" + end.name + "." + to.name + "' (declared at " + to.origin + "); it ends at an input or parameter");
  }
  // The linear transformation acts on the start connector's value in its unit; the unit conversion then takes the
  // result to the end connector's unit: end = conversion(factor * start + offset).
  LinearMap t;
  for (const pugi::xml_node x : f.elements(n)) {
    if (f.is(x, ns_ssc, "LinearTransformation")) {
      t.factor = f.optional_number(x, "factor").value_or(1.0);
      t.offset = f.optional_number(x, "offset").value_or(0.0);
    } else if (!f.is(x, ns_ssd, "ConnectionGeometry") && f.local_name(x) != "Annotations") {
      f.fail(x, "<" + std::string(x.name()) + ">: marops supports <ssc:LinearTransformation> on a connection, not other transformations");
    }
  }
  LinearMap u;
  const bool suppress = f.optional(n, "suppressUnitConversion").value_or("false") == "true";
  if (!suppress && !from.unit.empty() && !to.unit.empty()) {
    u = unit_conversion(from.unit, to.unit, units, c.origin + ": connection " + start.name + "." + from.name + " -> " + end.name + "." + to.name);
  }
  c.factor = u.factor * t.factor;
  c.offset = u.factor * t.offset + u.offset;
  return c;
}

// <marops:Recording decimation="N"> with <marops:Variable name="pattern"/> children: the scenario's recording.
void read_recording(const XmlFile& f, const pugi::xml_node& r, SystemStructure& s) {
  if (s.recording) f.fail(r, "a second <" + std::string(r.name()) + "> (first at " + s.recording_origin + ")");
  nlohmann::json recording = nlohmann::json::object();
  if (const auto d = f.optional_number(r, "decimation")) {
    if (*d < 1 || *d > 1e9 || std::floor(*d) != *d) f.fail(r, "decimation must be an integer >= 1 (every how many base steps a row is recorded)");
    recording["decimation"] = static_cast<long long>(*d);
  }
  nlohmann::json variables = nlohmann::json::array();
  for (const pugi::xml_node v : f.elements(r)) {
    if (f.local_name(v) != "Variable") f.fail(v, "unexpected element <" + std::string(v.name()) + "> in <" + r.name() + ">; expected Variable");
    variables.push_back(f.required(v, "name", "a variable name or pattern to record"));
  }
  if (!variables.empty()) recording["variables"] = variables;
  s.recording = recording;
  s.recording_origin = f.where(r);
}

// <marops:Section name="events">[...]</marops:Section>: a scenario section as JSON text (the loader checks it).
void read_section(const XmlFile& f, const pugi::xml_node& r, SystemStructure& s) {
  const std::string name = f.required(r, "name", "the scenario section it holds");
  std::string known;
  bool carried = false;
  for (const char* c : carried_sections) {
    known += (known.empty() ? "" : ", ") + std::string(c);
    carried = carried || name == c;
  }
  if (!carried) f.fail(r, "section '" + name + "' is not one marops's annotation carries (" + known + ")");
  if (s.sections.count(name)) f.fail(r, "section '" + name + "' is given twice (first at " + s.section_origins[name] + ")");
  const nlohmann::json value = nlohmann::json::parse(r.text().get(), nullptr, false);
  if (value.is_discarded()) f.fail(r, "section '" + name + "': expected its value as JSON text, as in a scenario");
  s.sections[name] = value;
  s.section_origins[name] = f.where(r);
}

void read_experiment(const XmlFile& f, const pugi::xml_node& n, SystemStructure& s) {
  s.experiment_origin = f.where(n);
  s.start_time_s = f.optional_number(n, "startTime");
  s.stop_time_s = f.optional_number(n, "stopTime");
  if (s.start_time_s && *s.start_time_s < 0) f.fail(n, "startTime must be >= 0");
  if (s.start_time_s && s.stop_time_s && *s.stop_time_s < *s.start_time_s) f.fail(n, "stopTime must not be before startTime");
  for (const pugi::xml_node list : f.elements(n)) {
    if (f.local_name(list) != "Annotations") continue;
    for (const pugi::xml_node a : f.elements(list)) {
      if (!f.is(a, ns_ssc, "Annotation") || f.optional(a, "type").value_or("") != experiment_annotation) continue;
      pugi::xml_node holder = a;
      if (!a.attribute("baseStep")) {
        for (const pugi::xml_node c : f.elements(a)) {
          if (c.attribute("baseStep")) holder = c;
        }
      }
      if (!holder.attribute("baseStep")) f.fail(a, std::string("annotation ") + experiment_annotation + " without a baseStep attribute (the base step in seconds)");
      s.base_step_s = f.number(holder, "baseStep", "a positive number of seconds");
      if (*s.base_step_s <= 0) f.fail(holder, "baseStep must be > 0");
      if (const auto t = f.optional_number(holder, "tolerance")) {
        if (*t <= 0) f.fail(holder, "tolerance must be > 0 (the relative tolerance of the integrators)");
        s.tolerance = t;
      }
      if (const auto seed = f.optional(holder, "seed")) {
        const std::string& text = *seed;
        char* end = nullptr;
        errno = 0;
        const unsigned long long x = std::strtoull(text.c_str(), &end, 10);
        if (text.empty() || text[0] == '-' || *end != '\0' || errno == ERANGE) {
          f.fail(holder, "seed '" + text + "': expected an integer from 0 to 2^64 - 1");
        }
        s.seed = static_cast<std::uint64_t>(x);
      }
      for (const pugi::xml_node r : f.elements(holder)) {
        if (f.local_name(r) == "Recording") read_recording(f, r, s);
        if (f.local_name(r) == "Section") read_section(f, r, s);
      }
    }
  }
}

void read_bindings(const XmlFile& f, const pugi::xml_node& owner, const std::string& component, const Units& units,
                   const Enumerations& enumerations, SystemStructure& s) {
  const pugi::xml_node list = f.child(owner, ns_ssd, "ParameterBindings");
  if (!list) return;
  BindingContext context;
  context.folder = fs::path(f.path()).parent_path().string();
  context.units = &units;
  context.enumerations = &enumerations;
  context.component = component;
  context.connector_unit = [&s](const std::string& e, const std::string& c) {
    for (const auto& element : s.elements) {
      if (element.name != e) continue;
      for (const auto& k : element.connectors) {
        if (k.name == c) return k.unit;
      }
    }
    return std::string();
  };
  context.connector_enumeration = [&s](const std::string& e, const std::string& c) {
    for (const auto& element : s.elements) {
      if (element.name != e) continue;
      for (const auto& k : element.connectors) {
        if (k.name == c) return k.enumeration;
      }
    }
    return std::string();
  };
  context.has_component = [&s](const std::string& e) {
    return std::any_of(s.elements.begin(), s.elements.end(), [&](const Element& x) { return x.name == e; });
  };
  for (const pugi::xml_node b : f.children(list, ns_ssd, {"ParameterBinding"})) read_parameter_binding(f, b, context, s.parameters);
}

}  // namespace

SystemStructure read_ssd(const std::string& path, const std::string& name) {
  const XmlFile f(path, name);
  const pugi::xml_node root = f.document().document_element();
  if (!f.is(root, ns_ssd, "SystemStructureDescription")) {
    f.fail(root, "expected the root element <ssd:SystemStructureDescription> of namespace " + std::string(ns_ssd) +
                     ", got <" + root.name() + "> (namespace '" + f.namespace_of(root) + "')");
  }
  const std::string version = f.required(root, "version", "the SSP version, \"1.0\"");
  if (version != "1.0") f.fail(root, "version '" + version + "': marops reads SSP 1.0 (version=\"1.0\")");
  SystemStructure s;
  s.name = f.required(root, "name", "the system structure's name");
  s.description = f.optional(root, "description").value_or("");
  s.origin = f.where(root);

  Units units;
  Enumerations enumerations;
  pugi::xml_node system;
  for (const pugi::xml_node c : f.children(root, ns_ssd, {"System", "Enumerations", "Units", "DefaultExperiment", "MetaData", "Signature"})) {
    const std::string local = f.local_name(c);
    if (local == "System") system = c;
    else if (local == "Units") read_units(f, c, units);
    else if (local == "Enumerations") read_enumerations(f, c, enumerations);
    else if (local == "DefaultExperiment") read_experiment(f, c, s);
  }
  if (!system) f.fail(root, "no <ssd:System>: the system structure holds one system");

  f.required(system, "name", "the system's name");
  const auto parts = f.children(system, ns_ssd, {"Connectors", "ElementGeometry", "ParameterBindings", "Elements",
                                                 "Connections", "SignalDictionaries", "SystemGeometry", "GraphicalElements"});
  for (const pugi::xml_node part : parts) {
    if (f.local_name(part) == "SignalDictionaries") f.fail(part, "signal dictionaries are not supported by marops");
    if (f.local_name(part) != "Elements") continue;
    for (const pugi::xml_node e : f.elements(part)) {
      if (f.is(e, ns_ssd, "System")) f.fail(e, "a nested <ssd:System>: marops reads one flat system (nested systems are not supported)");
      if (f.is(e, ns_ssd, "SignalDictionaryReference")) f.fail(e, "signal dictionary references are not supported by marops");
      if (!f.is(e, ns_ssd, "Component")) f.fail(e, "unexpected element <" + std::string(e.name()) + "> in <ssd:Elements>; expected ssd:Component");
      Element element = read_component(f, e, enumerations);
      for (const auto& other : s.elements) {
        if (other.name == element.name) f.fail(e, "component '" + element.name + "' is defined twice (first at " + other.origin + ")");
      }
      s.elements.push_back(element);
    }
  }
  if (s.elements.empty()) f.fail(system, "the system has no <ssd:Component> in <ssd:Elements>");
  for (const pugi::xml_node part : parts) {
    if (f.local_name(part) != "Connections") continue;
    for (const pugi::xml_node c : f.children(part, ns_ssd, {"Connection"})) s.connections.push_back(read_connection(f, c, s, units));
  }
  // Component bindings first, then the system's: a binding of the enclosing system overrides one of its components.
  std::size_t i = 0;
  for (const pugi::xml_node part : parts) {
    if (f.local_name(part) != "Elements") continue;
    for (const pugi::xml_node e : f.elements(part)) read_bindings(f, e, s.elements[i++].name, units, enumerations, s);
  }
  read_bindings(f, system, "", units, enumerations, s);
  return s;
}

}  // namespace marops::config::ssp
