#include "osp_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "marops/core/error.hpp"
#include "marops/core/suggest.hpp"
#include "ssd_reader.hpp"
#include "ssp_xml.hpp"

namespace marops::config::ssp {

namespace {

// A number written as an element's text (<BaseStepSize>0.01</BaseStepSize>).
double text_number(const XmlFile& f, const pugi::xml_node& n, const std::string& what) {
  const std::string text = n.child_value();
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  while (end && std::isspace(static_cast<unsigned char>(*end))) ++end;
  if (text.empty() || *end != '\0' || !std::isfinite(x)) f.fail(n, "<" + std::string(n.name()) + ">: expected " + what + ", got '" + text + "'");
  return x;
}

nlohmann::json initial_value(const XmlFile& f, const pugi::xml_node& value, const std::string& variable) {
  const std::string kind = f.local_name(value);
  const std::string text = f.required(value, "value", "the initial value");
  if (kind == "Real") return f.number(value, "value", "a real number");
  if (kind == "Integer") {
    char* end = nullptr;
    errno = 0;
    const long long x = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno == ERANGE) f.fail(value, "initial value of '" + variable + "': expected an integer, got '" + text + "'");
    return x;
  }
  if (kind == "Boolean") {
    if (text == "true" || text == "1") return true;
    if (text == "false" || text == "0") return false;
    f.fail(value, "initial value of '" + variable + "': expected true, false, 1 or 0, got '" + text + "'");
  }
  return text;  // String
}

Element read_simulator(const XmlFile& f, const pugi::xml_node& n, SystemStructure& s) {
  Element e;
  e.name = f.required(n, "name", "the simulator's instance name");
  e.origin = f.where(n);
  const std::string source = f.required(n, "source", "the FMU file, relative to OspSystemStructure.xml, or marops:<type>");
  const std::string scheme = marops_source_scheme;
  if (source.compare(0, scheme.size(), scheme) == 0) {
    e.native_type = source.substr(scheme.size());
    if (e.native_type.empty()) f.fail(n, "source 'marops:' names no component type (e.g. marops:MassSpringDamper)");
  } else if (source.find("://") != std::string::npos) {
    f.fail(n, "source '" + source + "': marops reads FMU files by a path relative to OspSystemStructure.xml (no URIs)");
  } else {
    e.fmu = source;
  }
  if (n.attribute("stepSize")) {
    e.step_s = f.number(n, "stepSize", "a positive number of seconds");
    if (*e.step_s <= 0) f.fail(n, "stepSize must be > 0");
  }
  for (const pugi::xml_node list : f.children(n, ns_osp, {"InitialValues"})) {
    for (const pugi::xml_node v : f.children(list, ns_osp, {"InitialValue"})) {
      ParameterValue p;
      p.component = e.name;
      p.variable = f.required(v, "variable", "the variable's name");
      p.origin = f.where(v);
      const auto typed = f.children(v, ns_osp, {"Real", "Integer", "Boolean", "String"});
      if (typed.size() != 1) f.fail(v, "initial value of '" + p.variable + "' needs exactly one of Real, Integer, Boolean or String");
      p.value = initial_value(f, typed.front(), p.variable);
      s.parameters.push_back(p);
    }
  }
  return e;
}

Connection read_variable_connection(const XmlFile& f, const pugi::xml_node& n, const SystemStructure& s) {
  const auto ends = f.children(n, ns_osp, {"Variable"});
  if (ends.size() != 2) f.fail(n, "a VariableConnection has two <Variable> elements (the output, then the input)");
  std::string names[2][2];
  for (int i = 0; i < 2; ++i) {
    const pugi::xml_node v = ends[static_cast<std::size_t>(i)];
    names[i][0] = f.required(v, "simulator", "the simulator's name");
    names[i][1] = f.required(v, "name", "the variable's name");
    std::vector<std::string> known;
    for (const auto& e : s.elements) known.push_back(e.name);
    if (std::find(known.begin(), known.end(), names[i][0]) == known.end()) {
      const auto close = closest_names(names[i][0], known);
      f.fail(v, "simulator '" + names[i][0] + "': the system has no simulator of that name" +
                    (close.empty() ? std::string() : " (did you mean: " + close.front() + "?)"));
    }
  }
  Connection c;
  c.start_element = names[0][0];
  c.start_connector = names[0][1];
  c.end_element = names[1][0];
  c.end_connector = names[1][1];
  c.origin = f.where(n);
  return c;
}

}  // namespace

bool is_osp_file(const std::string& path) {
  const std::string suffix = "ospsystemstructure.xml";
  if (path.size() < suffix.size()) return false;
  std::string tail = path.substr(path.size() - suffix.size());
  std::transform(tail.begin(), tail.end(), tail.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return tail == suffix;
}

SystemStructure read_osp(const std::string& path) {
  const XmlFile f(path, path);
  const pugi::xml_node root = f.document().document_element();
  if (!f.is(root, ns_osp, "OspSystemStructure")) {
    f.fail(root, "expected the root element <OspSystemStructure> of namespace " + std::string(ns_osp) + ", got <" +
                     root.name() + "> (namespace '" + f.namespace_of(root) + "')");
  }
  SystemStructure s;
  s.name = "OspSystemStructure";
  s.origin = f.where(root);
  const auto parts = f.children(root, ns_osp, {"StartTime", "BaseStepSize", "Algorithm", "Simulators", "Functions", "Connections"});
  for (const pugi::xml_node part : parts) {
    const std::string local = f.local_name(part);
    if (local == "StartTime") {
      s.start_time_s = text_number(f, part, "a number of seconds >= 0");
      if (*s.start_time_s < 0) f.fail(part, "StartTime must be >= 0");
      s.experiment_origin = f.where(part);
    } else if (local == "BaseStepSize") {
      s.base_step_s = text_number(f, part, "a positive number of seconds");
      if (*s.base_step_s <= 0) f.fail(part, "BaseStepSize must be > 0");
      s.experiment_origin = f.where(part);
    } else if (local == "Algorithm") {
      if (std::string(part.child_value()) != "fixedStep") f.fail(part, "Algorithm '" + std::string(part.child_value()) + "': marops steps fixedStep");
    } else if (local == "Functions") {
      if (!f.elements(part).empty()) f.fail(part, "OSP-IS functions (LinearTransformation, Sum, VectorSum) are not supported by marops");
    } else if (local == "Simulators") {
      for (const pugi::xml_node n : f.children(part, ns_osp, {"Simulator"})) {
        Element e = read_simulator(f, n, s);
        for (const auto& other : s.elements) {
          if (other.name == e.name) f.fail(n, "simulator '" + e.name + "' is defined twice (first at " + other.origin + ")");
        }
        s.elements.push_back(e);
      }
    }
  }
  if (s.elements.empty()) f.fail(root, "no <Simulator> in <Simulators>");
  for (const pugi::xml_node part : parts) {
    if (f.local_name(part) != "Connections") continue;
    for (const pugi::xml_node c : f.elements(part)) {
      if (!f.is(c, ns_osp, "VariableConnection")) {
        f.fail(c, "<" + std::string(c.name()) + ">: marops reads VariableConnection (signal and group connections are not supported)");
      }
      s.connections.push_back(read_variable_connection(f, c, s));
    }
  }
  return s;
}

}  // namespace marops::config::ssp
