// FMI 1.0's modelDescription.xml: the root element carries modelIdentifier and guid; <Implementation> holds
// <CoSimulation_StandAlone> or <CoSimulation_Tool> (none: a Model Exchange FMU); <TypeDefinitions> holds <Type>
// elements with one RealType, IntegerType, BooleanType, StringType or EnumerationType (whose Items are numbered from
// 1 in order); each <ScalarVariable> has causality input/output/internal/none (default internal), variability
// constant/parameter/discrete/continuous (default continuous; marops takes discrete for a non-Real without the
// attribute), alias noAlias/alias/negatedAlias (a negated alias, of a Real or an Integer only, is minus its base
// variable: FmiVariable::negated), and outputs may list <DirectDependency><Name>. The variables are
// checked in FMI 1.0's terms, then written in FMI 2.0's (docs/fmi.md, "What an FMU's variables become").
#include <map>

#include "description_parser.hpp"
#include "fmi1_api.hpp"

namespace marops::fmi {

namespace {

// FMI 1.0's causality and variability in FMI 2.0's terms: parameters are variability parameter with causality
// internal or input; with a start value that is not marked fixed="false" they are parameters the scenario may set,
// otherwise (and with causality none) calculated parameters. An output parameter stays an output (fixed after
// initialization); internal and none become local. Every parameter is fixed: FMI 1.0 sets parameters only before
// fmiInitializeSlave.
void to_fmi2_terms(FmiVariable& v, bool fixed) {
  if (v.variability == "parameter") {
    v.variability = "fixed";
    if (v.causality == "output") return;
    const bool settable = v.causality != "none" && !v.start.empty() && fixed;
    v.causality = settable ? "parameter" : "calculatedParameter";
    return;
  }
  if (v.causality == "internal" || v.causality == "none") v.causality = "local";
}

FmiType type_of(const Parser& p, const pugi::xml_node& sv, const std::string& name, const std::string& kind) {
  if (kind == "Real") return FmiType::float64;
  if (kind == "Integer") return FmiType::int32;
  if (kind == "Boolean") return FmiType::boolean;
  if (kind == "String") return FmiType::string;
  if (kind == "Enumeration") return FmiType::enumeration;
  p.fail(sv, "variable '" + name + "': expected a Real, Integer, Boolean, String or Enumeration element, got '" + kind +
                 "'");
}

void read_variables(const Parser& p, const pugi::xml_node& root) {
  std::map<std::string, pugi::xml_node> types;  // name -> its RealType, IntegerType, ... element
  for (const auto& t : root.child("TypeDefinitions").children("Type")) types[t.attribute("name").value()] = t.first_child();
  std::vector<std::vector<std::string>> depends_on;  // per variable: the names in its DirectDependency
  std::vector<bool> lists_dependencies;
  for (const auto& sv : root.child("ModelVariables").children("ScalarVariable")) {
    FmiVariable v;
    v.line = p.line_of(sv);
    v.name = sv.attribute("name").value();
    if (v.name.empty()) p.fail(sv, "a ScalarVariable without a name");
    const std::string alias = sv.attribute("alias") ? sv.attribute("alias").value() : "noAlias";
    if (alias != "noAlias" && alias != "alias" && alias != "negatedAlias") {
      p.fail(sv, "variable '" + v.name + "': alias '" + alias + "' is not one of noAlias, alias, negatedAlias");
    }
    v.reference = p.reference(sv);
    v.description = sv.attribute("description").value();
    const pugi::xml_node typed = sv.first_child();
    v.type = type_of(p, sv, v.name, typed.name());
    // A negated alias is minus its base variable (the variable of its type with its value reference): a get reads
    // minus the base's value, a set writes minus the value given. Only numbers have a minus.
    v.negated = alias == "negatedAlias";
    if (v.negated && v.type != FmiType::float64 && v.type != FmiType::int32) {
      p.fail(sv, "variable '" + v.name + "': alias negatedAlias, but the variable is " +
                     std::string(typed.name()) + ": a negated alias is minus its base variable's value, which only a Real or an Integer "
                     "has (a Boolean, String or Enumeration has no minus); expected alias=\"alias\" or "
                     "\"noAlias\", or a Real or Integer variable");
    }
    v.causality = sv.attribute("causality") ? sv.attribute("causality").value() : "internal";
    v.variability = sv.attribute("variability") ? sv.attribute("variability").value()
                                                : (v.type == FmiType::float64 ? "continuous" : "discrete");
    if (typed.attribute("declaredType")) {
      const auto t = types.find(typed.attribute("declaredType").value());
      if (t == types.end()) {
        p.fail(typed, "variable '" + v.name + "': unknown declaredType '" + typed.attribute("declaredType").value() + "'");
      }
      p.ranges(t->second, v);
      std::int64_t value = 1;
      for (const auto& item : t->second.children("Item")) v.choices.push_back({value++, item.attribute("name").value()});
    }
    p.ranges(typed, v);
    // An alias's own start value is not used: its base variable's is (FMI 2 allows one start per alias group).
    if (typed.attribute("start") && alias == "noAlias") {
      if (v.type == FmiType::string) v.start.push_back(typed.attribute("start").value());
      else p.start_words(typed.attribute("start").value(), v);
    }
    const std::string problem = fmi1_combination_problem(v.causality, v.variability, v.type,
                                                         !typed.attribute("start").empty());
    if (!problem.empty()) p.fail(v.line, "variable '" + v.name + "': " + problem);
    to_fmi2_terms(v, !typed.attribute("fixed") || typed.attribute("fixed").as_bool());
    std::vector<std::string> names;
    const pugi::xml_node dependency = sv.child("DirectDependency");
    for (const auto& n : dependency.children("Name")) names.push_back(n.text().get());
    depends_on.push_back(names);
    lists_dependencies.push_back(static_cast<bool>(dependency));
    p.d.variables.push_back(v);
  }
  // DirectDependency: the inputs an output depends on without delay (absent: every input).
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < p.d.variables.size(); ++i) index.emplace(p.d.variables[i].name, i);
  for (std::size_t i = 0; i < p.d.variables.size(); ++i) {
    FmiVariable& out = p.d.variables[i];
    if (out.causality != "output" || !lists_dependencies[i]) continue;
    out.dependencies_given = true;
    for (const std::string& name : depends_on[i]) {
      const auto found = index.find(name);
      if (found == index.end()) {
        p.fail(out.line, "variable '" + out.name + "': DirectDependency names '" + name + "', which is not a variable");
      }
      out.dependencies.push_back(found->second);
    }
  }
}

}  // namespace

void read_fmi1_description(const Parser& p, const pugi::xml_node& root) {
  FmuDescription& d = p.d;
  d.token = root.attribute("guid").value();
  d.model_identifier = root.attribute("modelIdentifier").value();
  const pugi::xml_node implementation = root.child("Implementation");
  pugi::xml_node cs = implementation.child("CoSimulation_StandAlone");
  d.mime_type = v1::standalone_mime_type;
  if (!cs && (cs = implementation.child("CoSimulation_Tool"))) {
    if (cs.child("Model").attribute("type")) d.mime_type = cs.child("Model").attribute("type").value();
  }
  if (!cs) {
    p.fail(root, "no CoSimulation element: marops imports Co-Simulation FMUs only (this FMU has: ModelExchange; an "
                 "FMI 1.0 Co-Simulation FMU has <Implementation> with <CoSimulation_StandAlone> or <CoSimulation_Tool>)");
  }
  if (d.model_identifier.empty()) {
    p.fail(root, "fmiModelDescription: expected a modelIdentifier (the binary's name and its functions' prefix)");
  }
  // FMI 1.0 has no functions to get or set an FMU's state: can_get_set_state stays false.
  read_variables(p, root);
}

}  // namespace marops::fmi
