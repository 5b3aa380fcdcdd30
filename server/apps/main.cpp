// marops: co-simulation of marine operations. `marops --help` lists the commands.
#include <CLI/CLI.hpp>

#include "cli_export_fmu.hpp"
#include "cli_export_ssp.hpp"
#include "cli_hydro.hpp"
#include "cli_inspect.hpp"
#include "cli_operability.hpp"
#include "cli_plot.hpp"
#include "cli_run.hpp"
#include "cli_sweep.hpp"
#include "marops/core/version.hpp"
#include "server_commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"marops: co-simulation of marine operations (R/V Gunnerus, DP, knuckle-boom crane, sea)"};
  app.set_version_flag("--version", std::string("marops ") + marops::version_string);
  app.require_subcommand(1);
  int exit_code = 0;
  marops::app::add_run_command(app, exit_code);
  marops::app::add_inspect_command(app, exit_code);
  marops::app::add_types_command(app, exit_code);
  marops::app::add_plot_command(app, exit_code);
  marops::app::add_sweep_command(app, exit_code);
  marops::app::add_operability_command(app, exit_code);
  marops::app::add_hydro_command(app, exit_code);
  marops::app::add_export_fmu_command(app, exit_code);
  marops::app::add_export_ssp_command(app, exit_code);
  marops::app::add_server_commands(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return exit_code;
}
