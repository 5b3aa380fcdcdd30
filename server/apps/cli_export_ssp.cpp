#include "cli_export_ssp.hpp"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli_common.hpp"
#include "fmu_instance_export.hpp"
#include "marops/config/scenario.hpp"
#include "marops/config/ssp.hpp"
#include "marops/config/ssp_writer.hpp"
#include "marops/models/register.hpp"

namespace marops::app {

namespace fs = std::filesystem;

namespace {

struct ExportSspOptions {
  std::string scenario;
  std::string out;
  bool fmus = false;
  std::vector<std::string> drop;
  std::vector<std::string> sets;
};

// A folder of its own under the temporary directory, removed with the object.
struct ScratchFolder {
  ScratchFolder() {
    path = fs::temp_directory_path() / ("marops-export-ssp-" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  fs::path path;
};

// "1 connection", "2 connections".
std::string counted(std::size_t n, const std::string& noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

int run_export(const ExportSspOptions& o) {
  if (is_system_structure_file(o.scenario)) {
    throw_config(o.scenario + ": export-ssp writes a scenario file (.json) as SSP; this is a system structure already");
  }
  ScenarioOverrides overrides;
  for (const auto& s : o.sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) throw_config("--set expects NAME=VALUE, got '" + s + "'");
    overrides.sets.emplace_back(s.substr(0, eq), s.substr(eq + 1), "--set " + s.substr(0, eq));
  }
  const Scenario scenario = load_scenario(o.scenario, models::builtin_registry(), overrides);

  SspWriteOptions options;
  for (const auto& d : o.drop) {
    std::stringstream list(d);
    for (std::string key; std::getline(list, key, ',');) {
      if (!key.empty()) options.drop.push_back(key);
    }
  }
  check_ssp_exportable(scenario, o.out, options);  // before the (slower) export of FMUs

  std::unique_ptr<ScratchFolder> scratch;
  std::size_t exported = 0;
  if (o.fmus) {
    scratch = std::make_unique<ScratchFolder>();
    const System& system = scenario.execution->system();
    const std::string data = fs::absolute(o.scenario).parent_path().string();
    for (std::size_t i = 0; i < system.size(); ++i) {
      if (scenario.resolved.at("components")[i].at("type") == "fmu") continue;
      const std::string file = (scratch->path / (system.name(i) + ".fmu")).string();
      export_instance_fmu(scenario, i, data, file);
      options.fmus[system.name(i)] = file;
      ++exported;
    }
  }
  const SspWriteSummary summary = write_ssp(scenario, o.out, options);
  std::cout << "wrote " << o.out << ": " << counted(summary.components, "component");
  if (o.fmus) std::cout << " (" << counted(exported, "native instance") << " exported as FMUs)";
  std::cout << ", " << counted(summary.connections, "connection") << ", " << counted(summary.values, "parameter value")
            << ", " << counted(summary.units, "unit");
  if (!options.drop.empty()) {
    std::cout << "; left out:";
    for (const auto& d : options.drop) std::cout << " " << d;
  }
  std::cout << "\n";
  return 0;
}

}  // namespace

void add_export_ssp_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ExportSspOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export-ssp", "Write a scenario as an SSP 1.0 system structure: X.ssp, or X.ssd with resources/ beside it (docs/fmi.md)");
  cmd->add_option("SCENARIO", options->scenario, "Scenario file (.json)")->required();
  cmd->add_option("--out", options->out,
                  "X.ssp (a zip with SystemStructure.ssd and resources/), or X.ssd (its files go to resources/ beside it)")
      ->required();
  cmd->add_flag("--fmus", options->fmus,
                "Export every native instance as an FMI 2.0 FMU (as export-fmu --scenario --instance) into resources/");
  cmd->add_option("--drop", options->drop,
                  "SECTION,...: leave out the scene (which SSP cannot carry) rather than refuse it, or events, "
                  "operator_inputs, environment, alarms or the recording (else written in marops's annotation)");
  cmd->add_option("--set", options->sets,
                  "instance.variable=VALUE: a parameter or input's value, written as the instance's value (repeatable)");
  cmd->callback([options, &exit_code] { exit_code = guarded("export-ssp", [&] { return run_export(*options); }); });
}

}  // namespace marops::app
