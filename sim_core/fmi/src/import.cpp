#include "archive.hpp"
#include "description.hpp"
#include "fmi_components.hpp"
#include "isolated_component.hpp"

namespace marops::fmi {

const char* to_string(Isolation isolation) { return isolation == Isolation::process ? "process" : "in_process"; }

std::unique_ptr<Component> import_fmu(const std::string& fmu_path, const ImportOptions& options) {
  FmuDescription fmu = parse_description(read_model_description(fmu_path), fmu_path);
  const std::string cache = options.cache_directory.empty() ? default_cache_directory() : options.cache_directory;
  const std::string folder = extract_fmu(fmu_path, cache);
  if (options.isolation == Isolation::process) {
    return std::make_unique<IsolatedComponent>(std::move(fmu), fmu_path, cache, options);
  }
  if (fmu.version == 1) return make_fmi1_component(std::move(fmu), folder, options.log);
  if (fmu.version == 2) return make_fmi2_component(std::move(fmu), folder, options.log);
  return make_fmi3_component(std::move(fmu), folder, options.log);
}

}  // namespace marops::fmi
