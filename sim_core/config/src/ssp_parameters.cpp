#include "ssp_parameters.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>

#include "marops/core/error.hpp"
#include "ssp_enumerations.hpp"

namespace marops::config::ssp {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* parameter_set_type = "application/x-ssp-parameter-set";
constexpr const char* parameter_mapping_type = "application/x-ssp-parameter-mapping";

struct MappingEntry {
  std::string target;
  LinearMap transform;
  bool transformed = false;
  bool suppress_unit_conversion = false;
  std::string origin;
};
using Mapping = std::map<std::string, MappingEntry>;

// A parameter as written in the set.
struct SetValue {
  std::string name;
  std::string kind;  // Real, Integer, Boolean, String, Enumeration
  std::string text;
  std::string unit;
  std::string origin;
  pugi::xml_node node;
};

std::string display_name(const XmlFile& ssd, const std::string& source) {
  return (fs::path(ssd.name()).parent_path() / source).lexically_normal().string();
}

std::string file_path(const BindingContext& context, const std::string& source) {
  return (fs::path(context.folder) / source).string();
}

void check_version(const XmlFile& file, const pugi::xml_node& root) {
  const std::string version = file.required(root, "version", "the SSP version, \"1.0\"");
  if (version != "1.0") file.fail(root, "version '" + version + "': marops reads SSP 1.0 (version=\"1.0\")");
}

void read_entries(const XmlFile& file, const pugi::xml_node& root, Mapping& mapping) {
  for (const pugi::xml_node e : file.children(root, ns_ssm, {"MappingEntry"})) {
    MappingEntry entry;
    const std::string source = file.required(e, "source", "the parameter's name in the parameter set");
    entry.target = file.required(e, "target", "the connector the value goes to");
    entry.origin = file.where(e);
    if (const auto s = file.optional(e, "suppressUnitConversion")) entry.suppress_unit_conversion = *s == "true" || *s == "1";
    for (const pugi::xml_node t : file.elements(e)) {
      if (file.is(t, ns_ssc, "LinearTransformation")) {
        entry.transformed = true;
        entry.transform.factor = file.optional_number(t, "factor").value_or(1.0);
        entry.transform.offset = file.optional_number(t, "offset").value_or(0.0);
      } else if (file.local_name(t) != "Annotations") {
        file.fail(t, "<" + std::string(t.name()) + ">: marops supports <ssc:LinearTransformation> in a mapping entry, "
                     "not other transformations");
      }
    }
    if (mapping.count(source)) file.fail(e, "parameter '" + source + "' is mapped twice (first at " + mapping[source].origin + ")");
    mapping[source] = entry;
  }
}

Mapping read_mapping(const XmlFile& ssd, const pugi::xml_node& m, const BindingContext& context) {
  Mapping mapping;
  if (const auto type = ssd.optional(m, "type"); type && *type != parameter_mapping_type) {
    ssd.fail(m, "parameter mapping type '" + *type + "': marops reads \"" + parameter_mapping_type + "\" (SSP 1.0 .ssm)");
  }
  const pugi::xml_node inline_mapping = ssd.child(m, ns_ssm, "ParameterMapping");
  if (const auto source = ssd.optional(m, "source")) {
    if (inline_mapping) ssd.fail(m, "a parameter mapping has either a source file or an inline <ssm:ParameterMapping>, not both");
    const XmlFile file(file_path(context, *source), display_name(ssd, *source), ssd.where(m));
    const pugi::xml_node root = file.document().document_element();
    if (!file.is(root, ns_ssm, "ParameterMapping")) {
      file.fail(root, "expected the root <ssm:ParameterMapping> of namespace " + std::string(ns_ssm) + ", got <" +
                          root.name() + "> (namespace '" + file.namespace_of(root) + "')");
    }
    check_version(file, root);
    read_entries(file, root, mapping);
  } else if (inline_mapping) {
    check_version(ssd, inline_mapping);
    read_entries(ssd, inline_mapping, mapping);
  } else {
    ssd.fail(m, "a parameter mapping needs a source file (.ssm) or an inline <ssm:ParameterMapping>");
  }
  return mapping;
}

void read_set(const XmlFile& file, const pugi::xml_node& set, const BindingContext& context, std::vector<SetValue>& out,
              Units& units, Enumerations& enumerations) {
  check_version(file, set);
  file.required(set, "name", "the parameter set's name");
  // The set's own units, then those of the system structure it does not define.
  units.clear();
  if (const pugi::xml_node u = file.child(set, ns_ssv, "Units")) read_units(file, u, units);
  units.insert(context.units->begin(), context.units->end());
  // The system structure's enumerations, and the set's own (which win over one of the same name).
  enumerations = *context.enumerations;
  if (const pugi::xml_node e = file.child(set, ns_ssv, "Enumerations")) read_enumerations(file, e, enumerations);
  for (const pugi::xml_node list : file.children(set, ns_ssv, {"Parameters", "Enumerations", "Units"})) {
    if (file.local_name(list) != "Parameters") continue;
    for (const pugi::xml_node p : file.children(list, ns_ssv, {"Parameter"})) {
      SetValue v;
      v.name = file.required(p, "name", "the parameter's name");
      v.origin = file.where(p);
      const auto typed = file.children(p, ns_ssv, {"Real", "Integer", "Boolean", "String", "Enumeration", "Binary"});
      if (typed.size() != 1) file.fail(p, "parameter '" + v.name + "' needs exactly one value element (ssv:Real, "
                                           "ssv:Integer, ssv:Boolean, ssv:String or ssv:Enumeration)");
      v.node = typed.front();
      v.kind = file.local_name(v.node);
      if (v.kind == "Binary") file.fail(v.node, "parameter '" + v.name + "': ssv:Binary values are not supported");
      v.text = file.required(v.node, "value", "the parameter's value");
      if (const auto unit = file.optional(v.node, "unit")) v.unit = *unit;
      out.push_back(v);
    }
  }
}

json typed_value(const XmlFile& file, const SetValue& v) {
  const pugi::xml_node n = v.node;
  if (v.kind == "Real") return file.number(n, "value", "a real number");
  if (v.kind == "Integer") {
    char* end = nullptr;
    errno = 0;
    const long long x = std::strtoll(v.text.c_str(), &end, 10);
    if (v.text.empty() || *end != '\0' || errno == ERANGE) {
      file.fail(n, "parameter '" + v.name + "': expected an integer, got '" + v.text + "'");
    }
    return x;
  }
  if (v.kind == "Boolean") {
    if (v.text == "true" || v.text == "1") return true;
    if (v.text == "false" || v.text == "0") return false;
    file.fail(n, "parameter '" + v.name + "': expected true, false, 1 or 0, got '" + v.text + "'");
  }
  return v.text;
}

// An ssv:Enumeration's value is an item's name (SSP 1.0): its integer value comes from the enumeration the value
// names (attribute name), else the one its connector names; with neither, the item is left for the variable's own
// named choices (ParameterValue::enumeration_item, resolved as the scenario is loaded).
void resolve_item(const XmlFile& file, const SetValue& v, const Enumerations& enumerations, const BindingContext& context,
                  ParameterValue& p) {
  std::string name = file.optional(v.node, "name").value_or("");
  const std::string what = "parameter '" + v.name + "' (ssv:Enumeration)";
  if (!name.empty() && !enumerations.count(name)) {
    file.fail(v.node, what + ": enumeration '" + name + "' is declared neither in the parameter set's "
                      "<ssv:Enumerations> nor in the .ssd's <ssd:Enumerations> (declared: " +
                      enumeration_names(enumerations) + ")");
  }
  if (name.empty()) name = context.connector_enumeration(p.component, p.variable);
  if (name.empty()) {
    p.enumeration_item = v.text;
    return;
  }
  p.value = item_value(enumerations.at(name), v.text, file.where(v.node), what);
}

}  // namespace

void read_parameter_binding(const XmlFile& ssd, const pugi::xml_node& binding, const BindingContext& context,
                            std::vector<ParameterValue>& out) {
  if (const auto type = ssd.optional(binding, "type"); type && *type != parameter_set_type) {
    ssd.fail(binding, "parameter binding type '" + *type + "': marops reads \"" + parameter_set_type + "\" (SSP 1.0 .ssv)");
  }
  if (const auto base = ssd.optional(binding, "sourceBase"); base && *base != "SSD") {
    ssd.fail(binding, "sourceBase '" + *base + "': marops resolves parameter sources relative to the .ssd (sourceBase=\"SSD\")");
  }
  const std::string prefix = ssd.optional(binding, "prefix").value_or("");
  const auto children = ssd.children(binding, ns_ssd, {"ParameterValues", "ParameterMapping"});
  pugi::xml_node values_node, mapping_node;
  for (const pugi::xml_node c : children) {
    pugi::xml_node& slot = ssd.local_name(c) == "ParameterValues" ? values_node : mapping_node;
    if (slot) ssd.fail(c, "a second <" + std::string(c.name()) + "> in a parameter binding");
    slot = c;
  }

  // The set: from its file, or inline.
  std::vector<SetValue> values;
  Units units;
  Enumerations enumerations;
  std::optional<XmlFile> set_file;
  const XmlFile* set_xml = &ssd;
  if (const auto source = ssd.optional(binding, "source")) {
    if (values_node) ssd.fail(binding, "a parameter binding has either a source file or inline <ssd:ParameterValues>, not both");
    set_file.emplace(file_path(context, *source), display_name(ssd, *source), ssd.where(binding));
    set_xml = &*set_file;
    const pugi::xml_node root = set_file->document().document_element();
    if (!set_file->is(root, ns_ssv, "ParameterSet")) {
      set_file->fail(root, "expected the root <ssv:ParameterSet> of namespace " + std::string(ns_ssv) + ", got <" +
                               root.name() + "> (namespace '" + set_file->namespace_of(root) + "')");
    }
    read_set(*set_file, root, context, values, units, enumerations);
  } else if (values_node) {
    const pugi::xml_node set = ssd.child(values_node, ns_ssv, "ParameterSet");
    if (!set) ssd.fail(values_node, "<ssd:ParameterValues> holds no <ssv:ParameterSet>");
    read_set(ssd, set, context, values, units, enumerations);
  } else {
    ssd.fail(binding, "a parameter binding needs a source file (.ssv) or inline <ssd:ParameterValues>");
  }
  const Mapping mapping = mapping_node ? read_mapping(ssd, mapping_node, context) : Mapping{};

  std::size_t applied = 0;
  for (const SetValue& v : values) {
    // The prefix names the parameters of this binding in a set shared with others: the others are skipped.
    if (v.name.compare(0, prefix.size(), prefix) != 0) continue;
    std::string name = v.name.substr(prefix.size());
    const MappingEntry* entry = nullptr;
    if (const auto m = mapping.find(name); m != mapping.end()) {
      entry = &m->second;
      name = entry->target;
    }
    std::string origin = v.origin + (entry ? " (mapped at " + entry->origin + ")" : "");
    ParameterValue p;
    p.origin = origin;
    if (context.component.empty()) {
      const auto dot = name.find('.');
      if (dot == std::string::npos) {
        set_xml->fail(v.node, "parameter '" + name + "' of a binding of the system: marops applies these to "
                              "'component.connector' names (the system's own connectors are not supported)");
      }
      p.component = name.substr(0, dot);
      p.variable = name.substr(dot + 1);
      if (!context.has_component(p.component)) {
        set_xml->fail(v.node, "parameter '" + name + "': the system has no component '" + p.component + "'");
      }
    } else {
      p.component = context.component;
      p.variable = name;
    }
    p.value = typed_value(*set_xml, v);
    if (v.kind == "Enumeration") resolve_item(*set_xml, v, enumerations, context, p);
    if (entry && entry->transformed) {
      if (v.kind != "Real") set_xml->fail(v.node, "parameter '" + v.name + "': a linear transformation maps Real values, this one is " + v.kind);
    }
    if (v.kind == "Real") {
      double x = p.value.get<double>();
      // The mapping's transformation acts on the value in the set's unit; the unit conversion follows it.
      if (entry && entry->transformed) x = entry->transform.factor * x + entry->transform.offset;
      if (!v.unit.empty() && !(entry && entry->suppress_unit_conversion)) {
        const std::string target_unit = context.connector_unit(p.component, p.variable);
        if (target_unit.empty()) {
          // No declared unit: marops's own variables are SI, so the value goes to SI base units.
          const Unit& u = find_unit(v.unit, units, v.origin);
          x = u.factor * x + u.offset;
        } else {
          const LinearMap c = unit_conversion(v.unit, target_unit, units, v.origin);
          x = c.factor * x + c.offset;
        }
      }
      p.value = x;
    }
    out.push_back(p);
    ++applied;
  }
  if (!values.empty() && applied == 0) {
    ssd.fail(binding, "no parameter of the set starts with the prefix '" + prefix + "'");
  }
}

}  // namespace marops::config::ssp
