#include "cli_inspect.hpp"

#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "marops/config/scenario.hpp"
#include "marops/models/register.hpp"

namespace marops::app {

namespace {

using nlohmann::ordered_json;

// A variable's current value (the start value before initialization) as JSON.
ordered_json value_of(const Component& c, const VariableDescription& v) {
  switch (v.type) {
    case VariableType::string: {
      std::string text;
      c.get_string(&v.reference, 1, &text);
      return text;
    }
    case VariableType::boolean: {
      bool b = false;
      c.get_boolean(&v.reference, 1, &b);
      return b;
    }
    case VariableType::integer: {
      std::int64_t k = 0;
      c.get_integer(&v.reference, 1, &k);
      return k;
    }
    case VariableType::real: {
      double x = 0;
      c.get_real(&v.reference, 1, &x);
      return x;
    }
  }
  return nullptr;
}

ordered_json variable_json(const Component& c, const VariableDescription& v, const char* value_key) {
  ordered_json j{{"name", v.name},
                 {"causality", to_string(v.causality)},
                 {"variability", to_string(v.variability)},
                 {"type", to_string(v.type)},
                 {"unit", v.unit},
                 {value_key, value_of(c, v)}};
  if (v.min) j["min"] = *v.min;
  if (v.max) j["max"] = *v.max;
  if (v.file_path) j["file"] = true;
  j["description"] = v.description;
  return j;
}

std::string value_text(const ordered_json& value) {
  if (value.is_string()) return value.dump();
  if (value.is_number_float()) {
    std::ostringstream s;
    s << std::setprecision(6) << value.get<double>();
    return s.str();
  }
  return value.dump();
}

std::string range_text(const VariableDescription& v) {
  if (!v.min && !v.max) return "";
  std::ostringstream r;
  r << std::setprecision(6) << " [";
  if (v.min) r << *v.min; else r << "-inf";
  r << ", ";
  if (v.max) r << *v.max; else r << "inf";
  r << "]";
  return r.str();
}

void print_variables(const Component& c, const char* value_heading) {
  std::cout << "  " << std::left << std::setw(52) << "variable" << std::setw(10) << "causality" << std::setw(8) << "type"
            << std::setw(9) << "unit" << std::setw(14) << value_heading << "description [range]\n";
  for (const auto& v : c.description().variables) {
    std::cout << "  " << std::left << std::setw(52) << v.name << std::setw(10) << to_string(v.causality) << std::setw(8)
              << to_string(v.type) << std::setw(9) << (v.unit.empty() ? "-" : v.unit) << std::setw(14)
              << value_text(value_of(c, v)) << v.description << range_text(v) << "\n";
  }
}

int inspect_scenario(const std::string& path, bool as_json) {
  Scenario scenario = load_scenario(path, models::builtin_registry());
  const System& system = scenario.execution->system();
  if (as_json) {
    ordered_json j{{"scenario", scenario.name},
                   {"file", path},
                   {"description", scenario.description},
                   {"base_step_s", to_seconds(scenario.base_step)},
                   {"duration_s", to_seconds(scenario.duration)},
                   {"seed", scenario.seed},
                   {"units", "SI (m, s, rad, N, kg); directions 'coming from', clockwise from north; body axes x forward, "
                             "y starboard, z down"}};
    ordered_json instances = ordered_json::array();
    for (std::size_t i = 0; i < system.size(); ++i) {
      const Component& c = system.component(i);
      ordered_json variables = ordered_json::array();
      for (const auto& v : c.description().variables) variables.push_back(variable_json(c, v, "value"));
      instances.push_back({{"name", system.name(i)},
                           {"type", c.description().type_name},
                           {"step_multiple", system.step_multiple(i)},
                           {"description", c.description().description},
                           {"variables", variables}});
    }
    j["instances"] = instances;
    ordered_json connections = ordered_json::array();
    for (const auto& c : system.connections()) {
      connections.push_back({{"from", c.from}, {"to", c.to}, {"factor", c.factor}, {"offset", c.offset}});
    }
    j["connections"] = connections;
    j["operator_inputs"] = scenario.operator_inputs;
    ordered_json environment = ordered_json::object();
    for (const auto& b : scenario.environment) environment[b.field] = b.variable;
    j["environment"] = environment;
    ordered_json alarms = ordered_json::array();
    for (const auto& a : scenario.alarms) alarms.push_back(a.name);
    j["alarms"] = alarms;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "scenario " << scenario.name << " (" << path << ")\n"
            << "  base step " << to_seconds(scenario.base_step) << " s, duration " << to_seconds(scenario.duration)
            << " s, seed " << scenario.seed << ", " << system.size() << " instances, " << system.connections().size()
            << " connections\n";
  if (!scenario.description.empty()) std::cout << "  " << scenario.description << "\n";
  std::cout << "  conventions: SI units (m, s, rad, N, kg); directions of waves, wind and current are 'coming from',\n"
               "  clockwise from north, in rad; body axes x forward, y starboard, z down.\n";
  for (std::size_t i = 0; i < system.size(); ++i) {
    const auto& d = system.component(i).description();
    std::cout << "\n" << system.name(i) << " : " << d.type_name << " (steps every " << system.step_multiple(i)
              << " base step" << (system.step_multiple(i) > 1 ? "s" : "") << ")";
    if (!d.description.empty()) std::cout << " - " << d.description;
    std::cout << "\n";
    // The values after the scenario's parameters were applied (the start values of a run).
    print_variables(system.component(i), "value");
  }
  if (!scenario.operator_inputs.empty()) {
    std::cout << "\noperator inputs:";
    for (const auto& p : scenario.operator_inputs) std::cout << " " << p;
    std::cout << "\n";
  }
  if (!scenario.environment.empty()) {
    std::cout << "environment:";
    const char* separator = " ";
    for (const auto& b : scenario.environment) {
      std::cout << separator << b.field << " -> " << b.variable;
      separator = ", ";
    }
    std::cout << "\n";
  }
  if (!scenario.alarms.empty()) {
    std::cout << "alarms:";
    for (const auto& a : scenario.alarms) std::cout << " " << a.name;
    std::cout << "\n";
  }
  return 0;
}

int list_types(const std::vector<std::string>& wanted, bool as_json) {
  const ComponentRegistry& registry = models::builtin_registry();
  std::vector<std::string> types = wanted.empty() ? registry.types() : wanted;
  ordered_json j = ordered_json::array();
  for (const auto& type : types) {
    const auto component = registry.create(type);  // an unknown type: Error(config) with the close names
    if (as_json) {
      ordered_json variables = ordered_json::array();
      for (const auto& v : component->description().variables) variables.push_back(variable_json(*component, v, "start"));
      j.push_back({{"type", type}, {"summary", registry.summary(type)}, {"variables", variables}});
      continue;
    }
    std::cout << (&type == &types.front() ? "" : "\n") << type << " - " << registry.summary(type) << "\n";
    print_variables(*component, "start");
  }
  if (as_json) std::cout << j.dump(2) << "\n";
  return 0;
}

}  // namespace

void add_inspect_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string path;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* inspect = app.add_subcommand("inspect", "List every instance of a scenario with its variables");
  inspect->add_option("SCENARIO", o->path, "Scenario file: .json, an SSP 1.0 .ssd or .ssp, or an OSP-IS OspSystemStructure.xml (docs/fmi.md)")->required();
  inspect->add_flag("--json", o->json, "Write the listing as JSON (instances, variables, connections, sections)");
  inspect->callback([o, &exit_code] { exit_code = guarded("inspect", [&] { return inspect_scenario(o->path, o->json); }); });
}

void add_types_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::vector<std::string> types;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* types = app.add_subcommand("types", "List every component type with its variables (for writing scenarios)");
  types->add_option("TYPE", o->types, "Only these types (default: all)");
  types->add_flag("--json", o->json, "Write the listing as JSON");
  types->callback([o, &exit_code] { exit_code = guarded("types", [&] { return list_types(o->types, o->json); }); });
}

}  // namespace marops::app
