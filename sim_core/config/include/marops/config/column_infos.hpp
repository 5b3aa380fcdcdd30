#pragma once
// DIR/variables.json next to a results.csv: the causality and unit of each recorded column. `marops run` and the
// server's run records write it; `marops plot` reads it to plot outputs only and to put units on the axes.
#include <map>
#include <string>
#include <vector>

#include "marops/core/system.hpp"

namespace marops::config {

struct ColumnInfo {
  Causality causality = Causality::output;  // written by its name (causality_names)
  std::string unit;       // as declared ("" or "1" for none)
};
using ColumnInfos = std::map<std::string, ColumnInfo>;

// The file's name in a results folder.
inline constexpr const char* column_infos_file = "variables.json";

// Writes the causality and unit of each named variable of the system as JSON; throws Error(io) when it cannot.
void write_column_infos(const System& system, const std::vector<std::string>& names, const std::string& path);
// Reads a file written by write_column_infos; an absent file gives an empty map. Throws Error(config) naming the file
// and JSON path for a malformed one (also for a causality that is none of causality_names).
ColumnInfos read_column_infos(const std::string& path);

}  // namespace marops::config
