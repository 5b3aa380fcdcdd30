#include "archive.hpp"
#include "description.hpp"
#include "fmi_components.hpp"

namespace marops::fmi {

std::unique_ptr<Component> import_fmu(const std::string& fmu_path, const ImportOptions& options) {
  FmuDescription fmu = parse_description(read_model_description(fmu_path), fmu_path);
  const std::string folder =
      extract_fmu(fmu_path, options.cache_directory.empty() ? default_cache_directory() : options.cache_directory);
  if (fmu.version == 2) return make_fmi2_component(std::move(fmu), folder, options.log);
  return make_fmi3_component(std::move(fmu), folder, options.log);
}

}  // namespace marops::fmi
