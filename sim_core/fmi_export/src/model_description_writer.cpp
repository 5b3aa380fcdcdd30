#include "marops/fmi_export/model_description_writer.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "marops/core/exact_integer.hpp"
#include "marops/core/version.hpp"

namespace marops::fmi_export {

namespace {

// A SimpleType's name: the first variable with its choices, and this.
constexpr const char* enumeration_type_suffix = ".choices";

std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\n': out += "&#10;"; break;
      default: out += c;
    }
  }
  return out;
}

// 17 significant digits: reads back as the same double.
std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::string attribute(const char* name, const std::string& value) {
  return std::string(" ") + name + "=\"" + escaped(value) + "\"";
}

const char* fmi_causality(Causality c) {
  switch (c) {
    case Causality::parameter: return "parameter";
    case Causality::input: return "input";
    case Causality::output: return "output";
    case Causality::local: return "local";
  }
  return "local";
}

// Within the standard's table of causality x variability (see the header).
Variability fmi_variability(const VariableDescription& v) {
  Variability r = v.variability;
  if (v.causality == Causality::parameter && r != Variability::tunable) r = Variability::fixed;
  if (v.causality == Causality::input && r != Variability::continuous) r = Variability::discrete;
  if (v.causality == Causality::output && (r == Variability::fixed || r == Variability::tunable)) {
    r = Variability::discrete;
  }
  if (v.type != VariableType::real && r == Variability::continuous) r = Variability::discrete;
  return r;
}

bool writes_start(const VariableDescription& v) {
  return v.causality == Causality::parameter || v.causality == Causality::input;
}

const char* initial_of(const VariableDescription& v) {
  if (v.causality == Causality::parameter) return "exact";
  if (v.causality == Causality::input) return nullptr;  // FMI 2.0: inputs carry no initial attribute
  return "calculated";
}

std::string start_text(const VariableDescription& v) {
  switch (v.type) {
    case VariableType::real: return number(v.start_real);
    case VariableType::integer: return std::to_string(saturating_int64(v.start_real));
    case VariableType::boolean: return v.start_real != 0.0 ? "true" : "false";
    case VariableType::string: return v.start_string;
  }
  return {};
}

std::string integer_bound(double b) { return std::to_string(saturating_int64(b)); }

// The enumerations: one SimpleType per distinct list of choices, named after the first variable that declares it.
using Enumerations = std::map<std::vector<std::pair<std::int64_t, std::string>>, std::string>;

std::vector<std::pair<std::int64_t, std::string>> items_of(const VariableDescription& v) {
  std::vector<std::pair<std::int64_t, std::string>> items;
  for (const auto& c : v.choices) items.emplace_back(c.value, c.name);
  return items;
}

Enumerations enumerations_of(const ModelDescription& d) {
  Enumerations out;
  for (const VariableDescription& v : d.variables) {
    if (v.type == VariableType::integer && !v.choices.empty()) out.emplace(items_of(v), v.name + enumeration_type_suffix);
  }
  return out;
}

void write_type_definitions(std::ostringstream& x, const ModelDescription& d, const Enumerations& enumerations) {
  if (enumerations.empty()) return;
  x << "  <TypeDefinitions>\n";
  for (const VariableDescription& v : d.variables) {  // in declaration order, each list once
    if (v.type != VariableType::integer || v.choices.empty()) continue;
    const std::string& name = enumerations.at(items_of(v));
    if (name != v.name + enumeration_type_suffix) continue;
    x << "    <SimpleType" << attribute("name", name) << ">\n      <Enumeration>\n";
    for (const auto& c : v.choices) {
      x << "        <Item" << attribute("name", c.name) << attribute("value", std::to_string(c.value)) << "/>\n";
    }
    x << "      </Enumeration>\n    </SimpleType>\n";
  }
  x << "  </TypeDefinitions>\n";
}

std::string typed_element(const VariableDescription& v, const Enumerations& enumerations) {
  static const char* const names[] = {"Real", "Integer", "Boolean", "String"};
  const bool enumeration = v.type == VariableType::integer && !v.choices.empty();
  std::string out = std::string("<") + (enumeration ? "Enumeration" : names[static_cast<int>(v.type)]);
  if (enumeration) out += attribute("declaredType", enumerations.at(items_of(v)));
  if (v.type == VariableType::real) {
    if (!v.unit.empty()) out += attribute("unit", v.unit);
    if (v.min && std::isfinite(*v.min)) out += attribute("min", number(*v.min));
    if (v.max && std::isfinite(*v.max)) out += attribute("max", number(*v.max));
  } else if (v.type == VariableType::integer) {
    if (v.min && std::isfinite(*v.min)) out += attribute("min", integer_bound(*v.min));
    if (v.max && std::isfinite(*v.max)) out += attribute("max", integer_bound(*v.max));
  }
  if (writes_start(v)) out += attribute("start", start_text(v));
  return out + "/>";
}

void write_variables(std::ostringstream& x, const ModelDescription& d, const Enumerations& enumerations) {
  x << "  <ModelVariables>\n";
  for (std::size_t i = 0; i < d.variables.size(); ++i) {
    const VariableDescription& v = d.variables[i];
    x << "    <!-- " << i + 1 << " -->\n    <ScalarVariable" << attribute("name", v.name)
      << attribute("valueReference", std::to_string(v.reference)) << attribute("causality", fmi_causality(v.causality))
      << attribute("variability", to_string(fmi_variability(v)));
    if (const char* initial = initial_of(v)) x << attribute("initial", initial);
    if (!v.description.empty()) x << attribute("description", v.description);
    x << ">\n      " << typed_element(v, enumerations) << "\n    </ScalarVariable>\n";
  }
  x << "  </ModelVariables>\n";
}

void write_structure(std::ostringstream& x, const ModelDescription& d) {
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < d.variables.size(); ++i) index[d.variables[i].name] = i + 1;
  std::string outputs, initial_unknowns;
  for (std::size_t i = 0; i < d.variables.size(); ++i) {
    const VariableDescription& v = d.variables[i];
    if (v.causality != Causality::output) continue;
    std::string dependencies;
    for (const std::string& input : v.direct_dependencies) {
      const auto k = index.find(input);
      if (k != index.end()) dependencies += (dependencies.empty() ? "" : " ") + std::to_string(k->second);
    }
    outputs += "      <Unknown" + attribute("index", std::to_string(i + 1)) + attribute("dependencies", dependencies) +
               "/>\n";
    initial_unknowns += "      <Unknown" + attribute("index", std::to_string(i + 1)) + "/>\n";
  }
  x << "  <ModelStructure>\n";
  if (!outputs.empty()) x << "    <Outputs>\n" << outputs << "    </Outputs>\n";
  if (!initial_unknowns.empty()) x << "    <InitialUnknowns>\n" << initial_unknowns << "    </InitialUnknowns>\n";
  x << "  </ModelStructure>\n";
}

}  // namespace

std::string model_identifier_of(const std::string& type_name) {
  std::string id;
  for (const char c : type_name) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    id += ok ? c : '_';
  }
  if (id.empty() || (id[0] >= '0' && id[0] <= '9')) id = "_" + id;
  return id;
}

std::string model_description_xml(const ModelDescription& d, const ExportedModel& m) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription" << attribute("fmiVersion", "2.0")
    << attribute("modelName", d.type_name) << attribute("guid", m.guid);
  if (!d.description.empty()) x << attribute("description", d.description);
  x << attribute("generationTool", std::string("marops ") + version_string) << attribute("variableNamingConvention", "flat")
    << attribute("numberOfEventIndicators", "0") << ">\n";
  const char* state = m.can_save_state ? "true" : "false";
  x << "  <CoSimulation" << attribute("modelIdentifier", m.model_identifier)
    << attribute("canHandleVariableCommunicationStepSize", "true") << attribute("canGetAndSetFMUstate", state)
    << attribute("canSerializeFMUstate", state) << attribute("canNotUseMemoryManagementFunctions", "true") << "/>\n";
  std::set<std::string> units;
  for (const VariableDescription& v : d.variables) {
    if (v.type == VariableType::real && !v.unit.empty()) units.insert(v.unit);
  }
  if (!units.empty()) {
    x << "  <UnitDefinitions>\n";
    for (const std::string& u : units) x << "    <Unit" << attribute("name", u) << "/>\n";
    x << "  </UnitDefinitions>\n";
  }
  const Enumerations enumerations = enumerations_of(d);
  write_type_definitions(x, d, enumerations);
  if (m.start_time_s || m.stop_time_s || m.step_size_s || m.tolerance) {
    x << "  <DefaultExperiment";
    if (m.start_time_s) x << attribute("startTime", number(*m.start_time_s));
    if (m.stop_time_s) x << attribute("stopTime", number(*m.stop_time_s));
    if (m.tolerance) x << attribute("tolerance", number(*m.tolerance));
    if (m.step_size_s) x << attribute("stepSize", number(*m.step_size_s));
    x << "/>\n";
  }
  write_variables(x, d, enumerations);
  write_structure(x, d);
  x << "</fmiModelDescription>\n";
  return x.str();
}

}  // namespace marops::fmi_export
