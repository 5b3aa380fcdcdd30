#pragma once
// A table of named columns with attributes, independent of the file format: what `marops sweep --format hdf5` hands
// to the HDF5 writer (sweep_table.hpp builds it, docs/results.md describes the file). Each column is one dataset; its
// path is the names of the groups it is in and its own, as they are (the writer maps each to a dataset name).
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace marops::app {

struct TableAttribute {
  std::string name;
  std::variant<std::string, double, std::int64_t, std::uint64_t, std::vector<std::string>> value;
};

struct TableColumn {
  std::vector<std::string> path;
  std::vector<TableAttribute> attributes;
  std::variant<std::vector<double>, std::vector<std::int64_t>, std::vector<std::uint64_t>, std::vector<std::string>> values;
};

struct ResultTable {
  std::vector<TableAttribute> attributes;  // of the file
  std::vector<TableColumn> columns;
};

}  // namespace marops::app
