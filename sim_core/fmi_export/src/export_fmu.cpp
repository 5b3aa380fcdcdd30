#include "marops/fmi_export/export_fmu.hpp"

#include <filesystem>

#include "marops/core/error.hpp"
#include "marops/fmi_export/fmu_archive.hpp"

namespace marops::fmi_export {

namespace fs = std::filesystem;

ExportPlan export_fmu(const Component& component, const Experiment& experiment, const std::string& data_directory,
                      const std::string& binary, const std::string& out) {
  std::vector<std::pair<std::string, std::string>> file_values;
  std::vector<ArchiveEntry> entries;
  for (const VariableDescription& v : component.description().variables) {
    if (!v.file_path || v.type != VariableType::string) continue;
    std::string value;
    component.get_string(&v.reference, 1, &value);
    if (value.empty()) continue;
    const fs::path file = fs::path(value).is_absolute() ? fs::path(value) : fs::path(data_directory) / value;
    if (!fs::is_regular_file(file)) throw Error(ErrorCategory::io, v.name + ": no file " + file.string());
    const std::string name = file.filename().string();
    for (const auto& [other, taken] : file_values) {
      if (taken == name) {
        throw Error(ErrorCategory::io, v.name + " and " + other + " name two files called " + name +
                                           " (resources/ holds one of each name)");
      }
    }
    file_values.emplace_back(v.name, name);
    entries.push_back({"resources/" + name, {}, file.string()});
  }
  ExportPlan plan = plan_export(component, experiment, file_values);
  entries.push_back({"modelDescription.xml", plan.model_description, {}});
  entries.push_back({"binaries/linux64/" + plan.model.model_identifier + ".so", {}, binary});
  entries.push_back({"resources/marops_component.json", spec_json(plan.spec), {}});
  write_fmu_archive(out, entries);
  return plan;
}

}  // namespace marops::fmi_export
