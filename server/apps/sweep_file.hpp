#pragma once
// Sweep files (`marops sweep SWEEP.json`, docs/scenarios.md): the scenario to run, the factors and their levels, the
// fixed values, the statistics and their time window. Errors name the file, the JSON path and what was expected.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "marops/config/scenario.hpp"

namespace marops::app {

struct Factor {
  std::string name;
  std::vector<std::string> variables;
  std::vector<std::string> origins;  // where each variable is named in the sweep file, for error messages
  double scale = 1.0;  // applied to every level value (e.g. degrees -> rad)
  std::vector<std::pair<std::string, std::vector<double>>> levels;
};

// A sweep file as read: every level scaled, every field checked for shape (the variables are checked when the scenario
// is loaded).
struct Sweep {
  std::string file;
  std::string scenario;
  std::optional<double> duration_s;
  double statistics_from_s = 0.0;
  std::string statistics_from_where;  // file and JSON path of statistics_from_s, for its errors
  std::vector<std::string> statistics;
  std::vector<Factor> factors;
  std::vector<ValueOverride> fixed_sets;
};

// Reads and checks a sweep file; the scenario path is made relative to the file's folder. Throws config::JsonError
// (Error config) for a refused field, Error(io) when the file cannot be read.
Sweep read_sweep(const std::string& path);
// The same from the text of a sweep file, path naming it in messages and anchoring the scenario path.
Sweep parse_sweep(std::string_view text, const std::string& path);

}  // namespace marops::app
