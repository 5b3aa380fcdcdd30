#include "marops/models/seakeeping/hull_offsets.hpp"

#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "marops/core/error.hpp"
#include "marops/core/number_text.hpp"

namespace marops::models::seakeeping {
namespace {

const double no_hull = std::numeric_limits<double>::quiet_NaN();

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

[[noreturn]] void fail_at(const std::string& source, int line, int column, const std::string& message) {
  throw_config("hull offsets: " + source + ":" + std::to_string(line) + ": column " + std::to_string(column) + ": " +
               message);
}

double parse_number(const std::string& cell, const std::string& source, int line, int column, const char* what) {
  const auto value = parse_finite_number(cell);
  if (!value) fail_at(source, line, column, std::string("expected ") + what + ", found '" + cell + "'");
  return *value;
}

}  // namespace

double HullOffsets::half_breadth_at(std::size_t s, double z_m) const {
  const auto& z = waterlines_m;
  if (z.empty() || z_m < z.front() || z_m > z.back()) return 0.0;
  auto cell = [&](std::size_t w) { return has_hull(w, s) ? half_breadth_m[w][s] : 0.0; };
  std::size_t w = 0;
  while (w + 1 < z.size() && z[w + 1] < z_m) ++w;
  if (w + 1 == z.size()) return cell(w);
  const double t = (z_m - z[w]) / (z[w + 1] - z[w]);
  return cell(w) + t * (cell(w + 1) - cell(w));
}

double HullOffsets::max_half_breadth_m() const {
  double m = 0.0;
  for (const auto& row : half_breadth_m)
    for (double y : row)
      if (!std::isnan(y) && y > m) m = y;
  return m;
}

void HullOffsets::validate(const std::string& what) const {
  if (stations_m.size() < 2) throw_config("hull offsets: " + what + ": needs at least two stations");
  if (waterlines_m.size() < 2) throw_config("hull offsets: " + what + ": needs at least two waterlines");
  for (std::size_t i = 1; i < stations_m.size(); ++i)
    if (!(stations_m[i] > stations_m[i - 1]))
      throw_config("hull offsets: " + what + ": stations must increase (station " + std::to_string(i + 1) + ")");
  for (std::size_t i = 1; i < waterlines_m.size(); ++i)
    if (!(waterlines_m[i] > waterlines_m[i - 1]))
      throw_config("hull offsets: " + what + ": waterlines must increase (waterline " + std::to_string(i + 1) + ")");
  if (half_breadth_m.size() != waterlines_m.size())
    throw_config("hull offsets: " + what + ": one row of half-breadths per waterline expected");
  for (std::size_t w = 0; w < half_breadth_m.size(); ++w) {
    if (half_breadth_m[w].size() != stations_m.size())
      throw_config("hull offsets: " + what + ": waterline " + std::to_string(w + 1) + " has " +
                   std::to_string(half_breadth_m[w].size()) + " cells, expected " + std::to_string(stations_m.size()));
    for (double y : half_breadth_m[w])
      if (!std::isnan(y) && !(y >= 0.0 && std::isfinite(y)))
        throw_config("hull offsets: " + what + ": negative or non-finite half-breadth on waterline " +
                     std::to_string(w + 1));
  }
}

HullOffsets parse_hull_offsets_csv(const std::string& text, const std::string& source) {
  HullOffsets hull;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto cells = split_cells(t);
    if (!header) {
      // First row: a label cell, then the stations.
      if (cells.size() < 3) fail_at(source, line_no, 1, "the header needs a label and at least two stations");
      for (std::size_t c = 1; c < cells.size(); ++c) {
        const double x = parse_number(cells[c], source, line_no, int(c + 1), "a station x in m");
        if (!hull.stations_m.empty() && !(x > hull.stations_m.back()))
          fail_at(source, line_no, int(c + 1), "stations must increase");
        hull.stations_m.push_back(x);
      }
      header = true;
      continue;
    }
    if (cells.size() != hull.stations_m.size() + 1)
      fail_at(source, line_no, int(cells.size()),
              "expected " + std::to_string(hull.stations_m.size() + 1) +
                  " cells (waterline and one per station), found " + std::to_string(cells.size()));
    const double z = parse_number(cells[0], source, line_no, 1, "a waterline z in m");
    if (!hull.waterlines_m.empty() && !(z > hull.waterlines_m.back()))
      fail_at(source, line_no, 1, "waterlines must increase");
    hull.waterlines_m.push_back(z);
    std::vector<double> row;
    row.reserve(hull.stations_m.size());
    for (std::size_t c = 1; c < cells.size(); ++c) {
      if (cells[c].empty()) {
        row.push_back(no_hull);
        continue;
      }
      const double y = parse_number(cells[c], source, line_no, int(c + 1), "a half-breadth in m or an empty cell");
      if (y < 0.0) fail_at(source, line_no, int(c + 1), "half-breadth must be >= 0, found " + cells[c]);
      row.push_back(y);
    }
    hull.half_breadth_m.push_back(std::move(row));
  }
  if (!header) throw_config("hull offsets: " + source + ": no header row with stations");
  hull.validate(source);
  return hull;
}

HullOffsets read_hull_offsets_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCategory::io, "hull offsets: cannot open '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_hull_offsets_csv(text.str(), path);
}

std::string format_hull_offsets_csv(const HullOffsets& hull) {
  std::string out = "z_m \\ x_m";
  char buf[40];
  for (double x : hull.stations_m) {
    std::snprintf(buf, sizeof buf, ",%.17g", x);
    out += buf;
  }
  out += '\n';
  for (std::size_t w = 0; w < hull.waterlines_m.size(); ++w) {
    std::snprintf(buf, sizeof buf, "%.17g", hull.waterlines_m[w]);
    out += buf;
    for (std::size_t s = 0; s < hull.stations_m.size(); ++s) {
      out += ',';
      if (hull.has_hull(w, s)) {
        std::snprintf(buf, sizeof buf, "%.17g", hull.half_breadth_m[w][s]);
        out += buf;
      }
    }
    out += '\n';
  }
  return out;
}

}  // namespace marops::models::seakeeping
