#include "description.hpp"

#include <map>
#include <set>

#include "description_parser.hpp"

namespace marops::fmi {

namespace {

// The most scalar variables (FMI 3 array elements counted) a model may have: each becomes a variable of the
// component, with its name and description, so a Dimension of 10^12 would exhaust memory before anything ran.
constexpr std::size_t max_scalar_variables = 1'000'000;

const std::map<std::string, FmiType>& fmi3_types() {
  static const std::map<std::string, FmiType> types = {
      {"Float64", FmiType::float64}, {"Float32", FmiType::float32}, {"Int8", FmiType::int8},
      {"UInt8", FmiType::uint8},     {"Int16", FmiType::int16},     {"UInt16", FmiType::uint16},
      {"Int32", FmiType::int32},     {"UInt32", FmiType::uint32},   {"Int64", FmiType::int64},
      {"UInt64", FmiType::uint64},   {"Boolean", FmiType::boolean}, {"String", FmiType::string},
      {"Binary", FmiType::binary},   {"Enumeration", FmiType::enumeration}};
  return types;
}

void read_fmi2_variables(const Parser& p, const pugi::xml_node& root) {
  std::map<std::string, pugi::xml_node> simple_types;
  for (const auto& t : root.child("TypeDefinitions").children("SimpleType")) simple_types[t.attribute("name").value()] = t;
  for (const auto& sv : root.child("ModelVariables").children("ScalarVariable")) {
    FmiVariable v;
    v.line = p.line_of(sv);
    v.name = sv.attribute("name").value();
    if (v.name.empty()) p.fail(sv, "a ScalarVariable without a name");
    v.reference = p.reference(sv);
    v.description = sv.attribute("description").value();
    v.causality = sv.attribute("causality") ? sv.attribute("causality").value() : "local";
    v.initial = sv.attribute("initial").value();
    const pugi::xml_node typed = sv.first_child();
    const std::string kind = typed.name();
    if (kind == "Real") v.type = FmiType::float64;
    else if (kind == "Integer") v.type = FmiType::int32;
    else if (kind == "Boolean") v.type = FmiType::boolean;
    else if (kind == "String") v.type = FmiType::string;
    else if (kind == "Enumeration") v.type = FmiType::enumeration;
    else p.fail(sv, "variable '" + v.name + "': expected a Real, Integer, Boolean, String or Enumeration element, got '" + kind + "'");
    v.variability = sv.attribute("variability") ? sv.attribute("variability").value()
                                                : (v.type == FmiType::float64 ? "continuous" : "discrete");
    if (typed.attribute("declaredType")) {
      const auto t = simple_types.find(typed.attribute("declaredType").value());
      if (t == simple_types.end()) p.fail(typed, "variable '" + v.name + "': unknown declaredType '" + typed.attribute("declaredType").value() + "'");
      p.ranges(t->second.first_child(), v);
      p.items(t->second.first_child(), v);
    }
    p.ranges(typed, v);
    if (typed.attribute("start")) {
      if (v.type == FmiType::string) v.start.push_back(typed.attribute("start").value());
      else p.start_words(typed.attribute("start").value(), v);
    }
    p.d.variables.push_back(v);
  }
  // ModelStructure/Outputs: Unknown index (1-based, into ModelVariables) with dependencies (indices).
  for (const auto& u : root.child("ModelStructure").child("Outputs").children("Unknown")) {
    const std::size_t index = static_cast<std::size_t>(p.number(u, "index"));
    if (index < 1 || index > p.d.variables.size()) p.fail(u, "Unknown index " + std::to_string(index) + " is not a variable");
    FmiVariable& out = p.d.variables[index - 1];
    if (!u.attribute("dependencies")) continue;
    out.dependencies_given = true;
    for (const std::uint32_t k : p.reference_list(u, "dependencies")) {
      if (k < 1 || k > p.d.variables.size()) p.fail(u, "dependency " + std::to_string(k) + " is not a variable index");
      out.dependencies.push_back(k - 1);
    }
  }
}

void read_fmi3_variables(const Parser& p, const pugi::xml_node& root) {
  std::map<std::string, pugi::xml_node> type_definitions;
  for (const auto& t : root.child("TypeDefinitions").children()) type_definitions[t.attribute("name").value()] = t;
  // Structural parameters (and constants) that may size arrays: value reference -> element.
  std::map<std::uint32_t, pugi::xml_node> sizes;
  for (const auto& n : root.child("ModelVariables").children()) {
    const std::string c = n.attribute("causality").value(), v = n.attribute("variability").value();
    if ((c == "structuralParameter" || v == "constant") && n.attribute("start") && n.attribute("valueReference")) {
      sizes[p.reference(n)] = n;
    }
  }
  std::set<std::uint32_t> dimension_refs;
  std::size_t scalar_count = 0;
  for (const auto& n : root.child("ModelVariables").children()) {
    const std::string kind = n.name();
    FmiVariable v;
    v.line = p.line_of(n);
    v.name = n.attribute("name").value();
    if (kind == "Clock" || n.attribute("clocks")) {
      p.fail(n, "variable '" + v.name + "': FMI 3 clocks are not supported (marops steps every FMU with a fixed "
                "communication step and has no clock activation); use an FMU without clocked variables");
    }
    const auto type = fmi3_types().find(kind);
    if (type == fmi3_types().end()) p.fail(n, "expected a variable element (Float64, Int32, Boolean, ...), got '" + kind + "'");
    v.type = type->second;
    if (v.name.empty()) p.fail(n, "a " + kind + " variable without a name");
    v.reference = p.reference(n);
    v.description = n.attribute("description").value();
    v.causality = n.attribute("causality") ? n.attribute("causality").value() : "local";
    const bool is_float = v.type == FmiType::float64 || v.type == FmiType::float32;
    v.variability = n.attribute("variability") ? n.attribute("variability").value() : (is_float ? "continuous" : "discrete");
    v.initial = n.attribute("initial").value();
    if (n.attribute("declaredType")) {
      const auto t = type_definitions.find(n.attribute("declaredType").value());
      if (t == type_definitions.end()) p.fail(n, "variable '" + v.name + "': unknown declaredType '" + n.attribute("declaredType").value() + "'");
      p.ranges(t->second, v);
      p.items(t->second, v);
    }
    p.ranges(n, v);
    for (const auto& dim : n.children("Dimension")) {
      pugi::xml_node sized_by = dim;
      if (!dim.attribute("start")) {
        const auto found = dim.attribute("valueReference") ? sizes.find(p.reference(dim)) : sizes.end();
        if (found == sizes.end()) {
          p.fail(dim, "variable '" + v.name + "': expected a Dimension with a start or the valueReference of a "
                      "structural parameter or constant with a start value");
        }
        sized_by = found->second;
        dimension_refs.insert(found->first);
      }
      // The elements become variables of the component (name[1]..name[n]): the model as a whole is bounded, which
      // also keeps the product of the dimensions from overflowing.
      const double size = p.number(sized_by, "start");
      if (!is_exact_integer(size) || size < 1) p.fail(dim, "a Dimension's start must be a positive integer");
      if (size > static_cast<double>(max_scalar_variables - scalar_count) / static_cast<double>(v.count)) {
        p.fail(dim, "variable '" + v.name + "': more than " + std::to_string(max_scalar_variables) +
                        " scalar variables in the model (array elements counted) are not supported");
      }
      v.count *= static_cast<std::size_t>(size);
    }
    if (v.type == FmiType::string || v.type == FmiType::binary) {
      for (const auto& s : n.children("Start")) v.start.push_back(s.attribute("value").value());
    } else if (n.attribute("start")) {
      p.start_words(n.attribute("start").value(), v);
    }
    if (!v.start.empty() && v.start.size() != v.count && v.start.size() != 1) {
      p.fail(n, "variable '" + v.name + "': " + std::to_string(v.start.size()) + " start values for " +
                    std::to_string(v.count) + " elements");
    }
    if (v.start.size() == 1 && v.count > 1) v.start.assign(v.count, v.start[0]);
    scalar_count += v.count;
    p.d.variables.push_back(v);
  }
  std::map<std::uint32_t, std::size_t> by_reference;
  for (std::size_t i = 0; i < p.d.variables.size(); ++i) {
    by_reference.emplace(p.d.variables[i].reference, i);
    if (dimension_refs.count(p.d.variables[i].reference)) p.d.variables[i].sets_dimension = true;
  }
  for (const auto& o : root.child("ModelStructure").children("Output")) {
    const auto found = by_reference.find(p.reference(o));
    if (found == by_reference.end()) p.fail(o, "Output valueReference " + std::string(o.attribute("valueReference").value()) + " is not a variable");
    FmiVariable& out = p.d.variables[found->second];
    if (!o.attribute("dependencies")) continue;
    out.dependencies_given = true;
    for (const std::uint32_t r : p.reference_list(o, "dependencies")) {
      const auto dep = by_reference.find(r);
      if (dep == by_reference.end()) p.fail(o, "dependency " + std::to_string(r) + " is not a value reference");
      out.dependencies.push_back(dep->second);
    }
  }
}

void check_all(const Parser& p) {
  std::map<std::string, const FmiVariable*> names;
  std::map<std::pair<int, std::uint32_t>, const FmiVariable*> references;
  for (const FmiVariable& v : p.d.variables) {
    if (const auto [it, fresh] = names.emplace(v.name, &v); !fresh) {
      p.fail(v.line, "variable name '" + v.name + "' is used twice (first at line " + std::to_string(it->second->line) +
                         "); names must be unique");
    }
    // FMI 3: one value reference per variable. FMI 1 and 2: variables of one base type sharing a reference are aliases.
    const int type_key = p.d.version == 3 ? 0 : static_cast<int>(v.type == FmiType::enumeration ? FmiType::int32 : v.type);
    if (const auto [it, fresh] = references.emplace(std::make_pair(type_key, v.reference), &v); !fresh) {
      const FmiVariable& other = *it->second;
      if (p.d.version == 3) {
        p.fail(v.line, "value reference " + std::to_string(v.reference) + " of '" + v.name + "' is also that of '" +
                           other.name + "' (line " + std::to_string(other.line) + "); FMI 3 value references are unique");
      }
      if (!v.start.empty() && !other.start.empty() && v.variability != "constant") {
        p.fail(v.line, "value reference " + std::to_string(v.reference) + " (" + to_string(v.type) + ") of '" + v.name +
                           "' is also that of '" + other.name + "' (line " + std::to_string(other.line) +
                           ") and both have a start value; aliases may carry at most one");
      }
    }
    const std::string problem = check_variable(v, p.d.version);
    if (!problem.empty()) p.fail(v.line, "variable '" + v.name + "': " + problem);
  }
}

}  // namespace

FmuDescription parse_description(const std::string& xml, const std::string& fmu_file) {
  FmuDescription d;
  d.file = fmu_file;
  const Parser p{xml, d};
  pugi::xml_document doc;
  const pugi::xml_parse_result result = doc.load_buffer(xml.data(), xml.size());
  if (!result) {
    p.fail(p.line_at(static_cast<std::size_t>(result.offset)), std::string("malformed XML: ") + result.description());
  }
  const pugi::xml_node root = doc.child("fmiModelDescription");
  if (!root) p.fail(1, "expected the root element fmiModelDescription");
  const std::string version = root.attribute("fmiVersion").value();
  if (version == "1.0") d.version = 1;
  else if (version == "2.0") d.version = 2;
  else if (version.rfind("3.", 0) == 0) d.version = 3;
  else p.fail(root, "expected fmiVersion 1.0, 2.0 or 3.x, got '" + version + "'");
  d.model_name = root.attribute("modelName").value();
  d.description = root.attribute("description").value();
  if (d.version == 1) {
    read_fmi1_description(p, root);
    check_all(p);
    return d;
  }
  d.token = root.attribute(d.version == 2 ? "guid" : "instantiationToken").value();
  const pugi::xml_node cs = root.child("CoSimulation");
  if (!cs) {
    std::string has;
    for (const auto& c : root.children()) {
      if (std::string(c.name()) == "ModelExchange" || std::string(c.name()) == "ScheduledExecution") has += std::string(has.empty() ? "" : ", ") + c.name();
    }
    p.fail(root, "no CoSimulation element: marops imports Co-Simulation FMUs only (this FMU has: " +
                     (has.empty() ? std::string("no interface") : has) + ")" +
                     (has.find("ScheduledExecution") != std::string::npos
                          ? "; Scheduled Execution activates the model by clocks, which are not supported" : ""));
  }
  d.model_identifier = cs.attribute("modelIdentifier").value();
  if (d.model_identifier.empty()) p.fail(cs, "CoSimulation: expected a modelIdentifier (the binary's name)");
  const char* get_set = d.version == 2 ? "canGetAndSetFMUstate" : "canGetAndSetFMUState";
  const char* serialize = d.version == 2 ? "canSerializeFMUstate" : "canSerializeFMUState";
  d.can_get_set_state = cs.attribute(get_set).as_bool();
  d.can_serialize_state = d.can_get_set_state && cs.attribute(serialize).as_bool();
  if (d.version == 2) read_fmi2_variables(p, root);
  else read_fmi3_variables(p, root);
  check_all(p);
  return d;
}

}  // namespace marops::fmi
