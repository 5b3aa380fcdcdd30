#pragma once
// Which recorded columns a time plot shows, and in what unit. marops run and the server's run records write
// DIR/variables.json next to results.csv (each recorded variable's causality and unit, config/column_infos.hpp);
// marops plot reads it when it is there.
//   - A glob pattern (with * or ?) plots the outputs that match, not parameters (constant over a run) nor inputs; a
//     name without wildcards plots that column whatever it is. Without variables.json nothing is known, so every
//     match is kept.
//   - At most max_panels columns are drawn; when more match, the selection says so (the caller prints it).
//   - With degrees, a column in rad, rad/s or rad/s^2 (any unit that starts with "rad") is shown in degrees.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "marops/config/column_infos.hpp"

namespace marops::app {

// The columns' causality and unit (marops/config/column_infos.hpp).
using config::ColumnInfo;
using config::ColumnInfos;

struct ColumnSelection {
  std::vector<std::size_t> columns;  // indices into the names given, in their order, at most max_panels
  std::size_t matched = 0;           // columns that matched before the panel limit
  std::size_t not_outputs_skipped = 0;  // parameters and inputs a glob matched
};
// names: the CSV's column names without "time". Empty patterns mean "*".
ColumnSelection select_columns(const std::vector<std::string>& names, const std::vector<std::string>& patterns,
                               const ColumnInfos& infos, int max_panels);

// The unit a column is drawn in and the factor applied to its values: (unit, 1) unless degrees and the unit starts
// with "rad", then ("deg..." with the rest of the unit, 180/pi).
std::pair<std::string, double> display_unit(const std::string& unit, bool degrees);

// A panel title: "crane.slew [deg]"; no brackets for a unit "" or "1".
std::string panel_title(const std::string& name, const std::string& unit);

}  // namespace marops::app
