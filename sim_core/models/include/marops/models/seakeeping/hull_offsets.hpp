#pragma once
// A hull as a table of offsets (docs/models/hull.md): half-breadths y(x, z) at stations x (m forward of the aft end of
// the table) and waterlines z (m above the baseline). The surface between waterlines is linear in z; between stations
// the integrals are trapezoidal. A missing cell means "no hull there" (stored as NaN).
#include <cmath>
#include <string>
#include <vector>

namespace marops::models::seakeeping {

struct HullOffsets {
  std::vector<double> stations_m;    // x, strictly increasing
  std::vector<double> waterlines_m;  // z, strictly increasing
  // half_breadth_m[w][s]: waterline w, station s; NaN = no hull there. Values >= 0.
  std::vector<std::vector<double>> half_breadth_m;

  bool has_hull(std::size_t w, std::size_t s) const { return !std::isnan(half_breadth_m[w][s]); }
  // Half-breadth at level z (m above the baseline) of station s, linear between waterlines. A missing cell counts as
  // zero width; below the lowest and above the highest waterline the result is 0.
  double half_breadth_at(std::size_t s, double z_m) const;
  // Largest half-breadth in the table.
  double max_half_breadth_m() const;
  // Checks sizes, ordering and values; throws Error(config) naming `what` (e.g. the file).
  void validate(const std::string& what) const;
};

// Reads the CSV offsets format: the first row holds a label cell, then the stations x (m); every further row holds a
// waterline z (m) and one half-breadth per station (an empty cell = no hull). Lines starting with '#' are skipped.
// Throws Error(io) when the file cannot be read and Error(config) naming file, line and column for a malformed cell.
HullOffsets read_hull_offsets_csv(const std::string& path);
// The same from text already in memory; `source` names it in error messages.
HullOffsets parse_hull_offsets_csv(const std::string& text, const std::string& source);

// Writes the same CSV format (17 significant digits: a written table reads back bit-identical).
std::string format_hull_offsets_csv(const HullOffsets& hull);

}  // namespace marops::models::seakeeping
