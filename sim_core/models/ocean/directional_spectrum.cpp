#include "marops/models/ocean/directional_spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "marops/core/error.hpp"
#include "marops/core/math/constants.hpp"
#include "marops/core/numeric_table.hpp"

namespace marops::models::ocean {

using math::pi;

namespace {

constexpr const char* what = "directional spectrum";
constexpr double deg = pi / 180.0;
constexpr double max_frequency_hz = 10.0;  // the declared range of the frequencies (Hz)
constexpr double max_density = 1e6;        // and of the density (m^2/(Hz deg)): every sum stays finite

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  return text;
}

[[noreturn]] void fail(const std::string& source, int line, std::size_t column, const std::string& name,
                       const std::string& message) {
  std::string m = std::string(what) + ": " + source;
  if (line > 0) m += ":" + std::to_string(line);
  if (column > 0) m += ": column " + std::to_string(column) + (name.empty() ? "" : " (" + name + ")");
  throw_config(m + ": " + message);
}

// The 1-based line of the header: the first line that is neither blank nor a comment (numeric_table.hpp's rule).
int header_line(const std::string& text) {
  int line = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    ++line;
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string l = text.substr(pos, end - pos);
    const auto first = l.find_first_not_of(" \t\r");
    if (first != std::string::npos && l[first] != '#') return line;
    if (end == text.size()) break;
    pos = end + 1;
  }
  return 0;
}

bool parse_whole(const std::string& text, double& value) {
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end != text.c_str() && *end == '\0' && std::isfinite(value);
}

// Reads "from_north_<deg>" / "from_heading_<deg>"; returns false when the name has neither form.
bool direction_name(const std::string& name, DirectionReference& reference, double& degrees) {
  static const std::string north = "from_north_", heading = "from_heading_";
  if (name.rfind(north, 0) == 0) {
    reference = DirectionReference::north;
    return parse_whole(name.substr(north.size()), degrees);
  }
  if (name.rfind(heading, 0) == 0) {
    reference = DirectionReference::heading;
    return parse_whole(name.substr(heading.size()), degrees);
  }
  return false;
}

bool is_missing(double v) { return std::fabs(v - directional_missing_value) < 1e-9; }

}  // namespace

double DirectionalSpectrumTable::cell_energy(std::size_t w, std::size_t i, std::size_t j) const {
  return density(w, i, j) * (omega_high[i] - omega_low[i]) * (direction_high[j] - direction_low[j]);
}

double DirectionalSpectrumTable::variance(std::size_t w) const {
  double sum = 0.0;
  for (std::size_t i = 0; i < frequencies(); ++i) {
    for (std::size_t j = 0; j < directions(); ++j) sum += cell_energy(w, i, j);
  }
  return sum;
}

double DirectionalSpectrumTable::mean_direction_rad(std::size_t w, double heading_rad) const {
  double c = 0.0, s = 0.0;
  for (std::size_t i = 0; i < frequencies(); ++i) {
    for (std::size_t j = 0; j < directions(); ++j) {
      const double e = cell_energy(w, i, j);
      c += e * std::cos(direction_rad[j]);
      s += e * std::sin(direction_rad[j]);
    }
  }
  double theta = std::atan2(s, c) + (reference == DirectionReference::heading ? heading_rad : 0.0);
  theta = std::fmod(theta, 2.0 * pi);
  return theta < 0.0 ? theta + 2.0 * pi : theta;
}

std::size_t DirectionalSpectrumTable::window_at(double t) const {
  // The reader keeps the starts strictly increasing: a binary search (the Environment asks at every step).
  const auto after = std::upper_bound(windows.begin(), windows.end(), t,
                                      [](double time, const DirectionalSpectrumWindow& w) { return time < w.start_s; });
  return after == windows.begin() ? 0 : static_cast<std::size_t>(after - windows.begin()) - 1;
}

DirectionalSpectrumTable read_directional_spectrum(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCategory::io, std::string(what) + ": cannot open " + path);
  return read_directional_spectrum(in, path);
}

DirectionalSpectrumTable read_directional_spectrum(std::istream& in, const std::string& source) {
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  NumericTableRules rules;
  rules.header = NumericTableRules::Header::required;
  rules.min_columns = 4;  // start, frequency and at least two directions
  rules.min_rows = 2;
  rules.what = what;
  std::istringstream table_in(text);
  const NumericTable t = read_numeric_table(table_in, source, rules);
  const int head = header_line(text);

  DirectionalSpectrumTable out;
  out.source = source;
  // header: start_s, frequency_hz, then the directions
  if (t.names[0] != "start_s") fail(source, head, 1, t.names[0], "expected the name start_s");
  if (t.names[1] != "frequency_hz") fail(source, head, 2, t.names[1], "expected the name frequency_hz");
  const std::size_t nd = t.width - 2;
  std::vector<double> dir_deg(nd);
  for (std::size_t j = 0; j < nd; ++j) {
    DirectionReference ref{};
    const std::string& name = t.names[j + 2];
    if (!direction_name(name, ref, dir_deg[j])) {
      fail(source, head, j + 3, name, "expected from_north_<degrees> or from_heading_<degrees>");
    }
    if (j == 0) out.reference = ref;
    if (ref != out.reference) {
      fail(source, head, j + 3, name, "every direction must have the reference of the first (" + t.names[2] + ")");
    }
    if (!(dir_deg[j] >= 0.0 && dir_deg[j] < 360.0)) {
      fail(source, head, j + 3, name, "direction " + number(dir_deg[j]) + " deg: expected 0 <= direction < 360");
    }
    if (j > 0 && !(dir_deg[j] > dir_deg[j - 1])) {
      fail(source, head, j + 3, name, "direction " + number(dir_deg[j]) + " deg: expected directions to increase");
    }
  }
  for (std::size_t j = 0; j < nd; ++j) {
    const double prev = j == 0 ? dir_deg[nd - 1] - 360.0 : dir_deg[j - 1];
    const double next = j + 1 == nd ? dir_deg[0] + 360.0 : dir_deg[j + 1];
    out.direction_rad.push_back(dir_deg[j] * deg);
    out.direction_low.push_back(0.5 * (prev + dir_deg[j]) * deg);
    out.direction_high.push_back(0.5 * (dir_deg[j] + next) * deg);
  }

  // rows: windows of consecutive rows with the same start time, each with the frequencies of the first window
  std::vector<double> freq_hz;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const int line = t.lines[r];
    const double start = t.at(r, 0), f = t.at(r, 1);
    const bool new_window = out.windows.empty() || start != out.windows.back().start_s;
    if (new_window) {
      if (!out.windows.empty()) {
        if (!(start > out.windows.back().start_s)) {
          fail(source, line, 1, t.names[0],
               "value " + number(start) + ": expected window start times to increase (previous window " +
                   number(out.windows.back().start_s) + ")");
        }
        const std::size_t rows = out.windows.back().density.size() / nd;
        if (rows != freq_hz.size()) {
          fail(source, line, 1, t.names[0],
               "the window starting at " + number(out.windows.back().start_s) + " has " + std::to_string(rows) +
                   " frequencies, expected " + std::to_string(freq_hz.size()) + " (as the first window)");
        }
      }
      out.windows.push_back({});
      out.windows.back().start_s = start;
      out.windows.back().first_line = line;
    }
    DirectionalSpectrumWindow& w = out.windows.back();
    const std::size_t i = w.density.size() / nd;  // frequency index inside the window
    if (out.windows.size() == 1) {
      if (!(f > 0.0 && f <= max_frequency_hz)) {
        fail(source, line, 2, t.names[1],
             "value " + number(f) + ": expected a frequency in (0, " + number(max_frequency_hz) + "] Hz");
      }
      if (i > 0 && !(f > freq_hz.back())) {
        fail(source, line, 2, t.names[1],
             "value " + number(f) + ": expected frequencies to increase (previous " + number(freq_hz.back()) + ")");
      }
      freq_hz.push_back(f);
    } else if (i >= freq_hz.size() || f != freq_hz[i]) {
      fail(source, line, 2, t.names[1],
           "value " + number(f) + ": expected " +
               (i < freq_hz.size() ? number(freq_hz[i]) + " Hz (the first window's frequency " + std::to_string(i + 1) + ")"
                                   : "a new window: the first window has " + std::to_string(freq_hz.size()) +
                                         " frequencies"));
    }
    std::size_t missing = 0;
    for (std::size_t j = 0; j < nd; ++j) {
      const double v = t.at(r, j + 2);
      if (is_missing(v)) {
        ++missing;
        w.density.push_back(0.0);
        continue;
      }
      if (!(v >= 0.0 && v <= max_density)) {
        fail(source, line, j + 3, t.names[j + 2],
             "value " + number(v) + ": expected a density in [0, " + number(max_density) + "] m^2/(Hz deg) or " +
                 number(directional_missing_value) + " (missing)");
      }
      // m^2 / (Hz deg) -> m^2 s / rad^2: d_omega = 2 pi df, d_theta = (pi / 180) d_deg
      w.density.push_back(v / (2.0 * pi * deg));
    }
    if (missing == nd) {
      fail(source, line, 3, t.names[2],
           "every direction of frequency " + number(f) + " Hz is missing (" + number(directional_missing_value) +
               "): a whole missing row is refused, expected at least one measured value");
    }
    w.missing_cells += missing;
  }
  if (freq_hz.size() < 2) {
    fail(source, out.windows.front().first_line, 2, t.names[1], "expected at least two frequencies in a window");
  }
  if (out.windows.back().density.size() / nd != freq_hz.size()) {
    fail(source, t.lines.back(), 1, t.names[0],
         "the window starting at " + number(out.windows.back().start_s) + " has " +
             std::to_string(out.windows.back().density.size() / nd) + " frequencies, expected " +
             std::to_string(freq_hz.size()) + " (as the first window)");
  }
  const std::size_t nf = freq_hz.size();
  for (std::size_t i = 0; i < nf; ++i) {
    const double lo = i == 0 ? std::max(0.0, freq_hz[0] - 0.5 * (freq_hz[1] - freq_hz[0]))
                             : 0.5 * (freq_hz[i - 1] + freq_hz[i]);
    const double hi = i + 1 == nf ? freq_hz[i] + 0.5 * (freq_hz[i] - freq_hz[i - 1]) : 0.5 * (freq_hz[i] + freq_hz[i + 1]);
    out.omega_rad_s.push_back(2.0 * pi * freq_hz[i]);
    out.omega_low.push_back(2.0 * pi * lo);
    out.omega_high.push_back(2.0 * pi * hi);
  }
  return out;
}

}  // namespace marops::models::ocean
