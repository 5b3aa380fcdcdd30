#include "marops/config/column_infos.hpp"

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "marops/config/json_reader.hpp"
#include "marops/core/error.hpp"

namespace marops::config {

void write_column_infos(const System& system, const std::vector<std::string>& names, const std::string& path) {
  nlohmann::json columns = nlohmann::json::array();
  for (const auto& name : names) {
    const VariableHandle h = system.resolve(name);
    const auto& v = system.variable(h);
    columns.push_back({{"name", name}, {"causality", to_string(v.causality)}, {"unit", v.unit}});
  }
  std::ofstream out(path);
  out << nlohmann::json{{"description", "the recorded variables of results.csv"}, {"columns", columns}}.dump(1) << "\n";
  if (!out) throw Error(ErrorCategory::io, "cannot write '" + path + "'");
}

ColumnInfos read_column_infos(const std::string& path) {
  ColumnInfos infos;
  if (!std::filesystem::exists(path)) return infos;
  const nlohmann::json document = read_json_file(path);
  const JsonReader root(document, path);
  root.allow_keys({"description", "columns"});
  for (const auto& c : root.at("columns").elements()) {
    c.allow_keys({"name", "causality", "unit"});
    const JsonReader causality = c.at("causality");
    const auto value = value_named(causality_names, causality.string());
    if (!value) causality.fail("expected one of " + all_names(causality_names) + ", got '" + causality.string() + "'");
    infos[c.at("name").string()] = ColumnInfo{*value, c.at("unit").string()};
  }
  return infos;
}

}  // namespace marops::config
