#include "cli_export_fmu.hpp"

#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "fmu_instance_export.hpp"
#include "marops/config/scenario.hpp"
#include "marops/models/register.hpp"

namespace marops::app {

namespace fs = std::filesystem;

namespace {

struct ExportOptions {
  std::string type;
  std::string scenario;
  std::string instance;
  std::vector<std::string> sets;
  std::string step_s;
  std::string out;
};

// The scenario holding the component: the given file, or a scenario of the type alone (instance "component").
Scenario load(const ExportOptions& o, std::string& instance) {
  ScenarioOverrides overrides;
  for (const auto& s : o.sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) throw_config("--set expects NAME=VALUE, got '" + s + "'");
    overrides.sets.emplace_back(instance + "." + s.substr(0, eq), s.substr(eq + 1), "--set " + s.substr(0, eq));
  }
  if (!o.scenario.empty()) return load_scenario(o.scenario, models::builtin_registry(), overrides);
  const nlohmann::json document{
      {"name", "export-fmu " + o.type},
      {"base_step_s", o.step_s.empty() ? 0.01 : seconds_option("--step", o.step_s)},
      {"components", nlohmann::json::array({{{"name", instance}, {"type", o.type}}})}};
  return load_scenario_text(document.dump(), (fs::current_path() / "export-fmu.json").string(),
                            models::builtin_registry(), overrides);
}

int run_export(const ExportOptions& o) {
  if (o.scenario.empty() != o.instance.empty()) throw_config("--scenario and --instance go together");
  if (o.scenario.empty() && o.type.empty()) throw_config("give TYPE, or --scenario FILE --instance NAME");
  if (!o.scenario.empty() && !o.step_s.empty()) throw_config("--step is the scenario's step with --scenario");
  std::string instance = o.scenario.empty() ? "component" : o.instance;
  const Scenario scenario = load(o, instance);
  const System& system = scenario.execution->system();
  const std::size_t index = system.instance_index(instance);
  const Component& component = system.component(index);
  const std::string& type = component.description().type_name;
  if (!o.type.empty() && o.type != type) {
    throw_config("instance '" + instance + "' of " + o.scenario + " is a " + type + ", not a " + o.type);
  }

  const fs::path data = o.scenario.empty() ? fs::current_path() : fs::absolute(o.scenario).parent_path();
  const fmi_export::ExportPlan plan = export_instance_fmu(scenario, index, data.string(), o.out);
  std::cout << "wrote " << o.out << ": " << type << " (" << plan.description.variables.size() << " variables, guid "
            << plan.model.guid << ")\n";
  return 0;
}

}  // namespace

void add_export_fmu_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export-fmu", "Package a native component type as an FMI 2.0 Co-Simulation FMU for linux64 (docs/fmi.md)");
  cmd->add_option("TYPE", options->type, "Component type (marops types lists them); with --scenario, optional");
  cmd->add_option("--scenario", options->scenario,
                  "Scenario whose instance (--instance) gives the parameter values, step, times and seed");
  cmd->add_option("--instance", options->instance, "The instance of --scenario to export");
  cmd->add_option("--set", options->sets,
                  "NAME=VALUE: a parameter or input of the component, its start value in the FMU (repeatable)");
  cmd->add_option("--step", options->step_s,
                  "Without --scenario: the FMU's default communication step in s (default 0.01)");
  cmd->add_option("--out", options->out, "The FMU file to write (X.fmu)")->required();
  cmd->callback([options, &exit_code] { exit_code = guarded("export-fmu", [&] { return run_export(*options); }); });
}

}  // namespace marops::app
