#include "fmu_instance_export.hpp"

#include <cstdlib>

#include "marops/core/error.hpp"
#include "marops/fmi_export/export_fmu.hpp"

namespace marops::app {

namespace fs = std::filesystem;

fs::path fmu_binary() {
  if (const char* env = std::getenv("MAROPS_FMU_BINARY"); env && *env) return env;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path binary = self.parent_path() / "marops_fmu.so";
  if (ec || !fs::exists(binary)) {
    throw Error(ErrorCategory::io, "the FMU binary marops_fmu.so is not next to the program (" + binary.string() +
                                       "); MAROPS_FMU_BINARY can name it");
  }
  return binary;
}

fmi_export::ExportPlan export_instance_fmu(const Scenario& scenario, std::size_t index, const std::string& data_directory,
                                           const std::string& out) {
  const System& system = scenario.execution->system();
  fmi_export::Experiment experiment;
  experiment.start_time_s = to_seconds(scenario.start_time);
  if (scenario.duration > 0) experiment.stop_time_s = to_seconds(scenario.start_time + scenario.duration);
  experiment.step_size_s = to_seconds(scenario.base_step * system.step_multiple(index));
  experiment.tolerance = scenario.tolerance;
  experiment.seed = scenario.seed;
  return fmi_export::export_fmu(system.component(index), experiment, data_directory, fmu_binary().string(), out);
}

}  // namespace marops::app
