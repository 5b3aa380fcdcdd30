#include "hdf5_table_writer.hpp"

#include "hdf5_file.hpp"

namespace marops::app::hdf5 {

namespace {

void attributes(hid_t object, const std::vector<TableAttribute>& list, const std::string& path) {
  for (const auto& a : list) std::visit([&](const auto& v) { attribute(object, a.name, v, path); }, a.value);
}

// The groups on the way to a column's dataset, each made once; returns the last one (the file for a top-level column).
hid_t parent_of(hid_t file, const std::vector<std::string>& column, std::vector<std::pair<std::string, Handle>>& groups,
                const std::string& path) {
  hid_t parent = file;
  std::string prefix;
  for (std::size_t k = 0; k + 1 < column.size(); ++k) {
    const std::string name = dataset_name(column[k]);
    prefix += "/" + name;
    hid_t found = H5I_INVALID_HID;
    for (const auto& [made, handle] : groups) {
      if (made == prefix) found = handle.get();
    }
    if (found < 0) {
      groups.emplace_back(prefix, create_group(parent, name, path));
      found = groups.back().second.get();
    }
    parent = found;
  }
  return parent;
}

}  // namespace

void write_table(const std::string& path, const ResultTable& table) {
  Handle file = create_file(path);
  attributes(file.get(), table.attributes, path);
  std::vector<std::pair<std::string, Handle>> groups;
  for (const auto& column : table.columns) {
    if (column.path.empty()) continue;
    const hid_t parent = parent_of(file.get(), column.path, groups, path);
    const std::string leaf = dataset_name(column.path.back());
    const Handle d = std::visit([&](const auto& v) { return write_dataset(parent, leaf, v, path); }, column.values);
    attributes(d.get(), column.attributes, path);
  }
  check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), "flushing", path);
}

}  // namespace marops::app::hdf5
