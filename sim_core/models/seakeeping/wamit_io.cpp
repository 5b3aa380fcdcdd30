#include "marops/models/seakeeping/wamit_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "marops/core/error.hpp"
#include "marops/core/math/constants.hpp"
#include "marops/core/number_text.hpp"
#include "marops/models/seakeeping/hydro_database_io.hpp"

namespace marops::models::seakeeping {
namespace {

using math::two_pi;
constexpr double deg = 3.14159265358979323846 / 180.0;
const double axis_sign[6] = {1.0, -1.0, -1.0, 1.0, -1.0, -1.0};

double sign(const WamitOptions& o, int i) { return o.to_body_axes ? axis_sign[i] : 1.0; }
int rotational(int i) { return i >= 3 ? 1 : 0; }
// Dimensional scale of the added mass (times w for damping), excitation and restoring.
double scale_a(const WamitOptions& o, int i, int j) {
  return o.water_density_kg_m3 * std::pow(o.length_scale_m, 3 + rotational(i) + rotational(j));
}
double scale_x(const WamitOptions& o, int i) {
  return o.water_density_kg_m3 * o.gravity_m_s2 * std::pow(o.length_scale_m, 2 + rotational(i));
}
double scale_c(const WamitOptions& o, int i, int j) {
  return o.water_density_kg_m3 * o.gravity_m_s2 * std::pow(o.length_scale_m, 2 + rotational(i) + rotational(j));
}
double wrap_heading(double b) {
  b = std::fmod(b, two_pi);
  if (b < 0.0) b += two_pi;
  if (b >= two_pi) b -= two_pi;
  return b;
}
// WAMIT BETA (deg) to the database heading (rad) and back.
double to_heading(const WamitOptions& o, double beta_deg) {
  return wrap_heading((o.to_body_axes ? -1.0 : 1.0) * beta_deg * deg);
}
double to_beta_deg(const WamitOptions& o, double heading) {
  double b = (o.to_body_axes ? -1.0 : 1.0) * heading / deg;
  if (b < -180.0) b += 360.0;
  if (b > 180.0) b -= 360.0;
  return b;
}

struct Row {
  int line = 0;
  std::vector<double> v;
};

std::vector<Row> numeric_rows(const std::string& text, const std::string& source, std::size_t min_cols,
                              std::size_t max_cols, const char* what) {
  std::vector<Row> rows;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    std::istringstream ws(line);
    Row r;
    r.line = n;
    std::string tok;
    int col = 0;
    while (ws >> tok) {
      ++col;
      const auto v = parse_finite_number(tok);
      if (!v) {
        if (col == 1 && rows.empty()) break;  // a header line before the data
        throw_config(std::string("WAMIT ") + what + ": " + source + ":" + std::to_string(n) + ": column " +
                     std::to_string(col) + ": expected a number, found '" + tok + "'");
      }
      r.v.push_back(*v);
    }
    if (r.v.empty()) continue;
    if (r.v.size() < min_cols || r.v.size() > max_cols)
      throw_config(std::string("WAMIT ") + what + ": " + source + ":" + std::to_string(n) + ": expected " +
                   std::to_string(min_cols) + (min_cols == max_cols ? "" : " to " + std::to_string(max_cols)) +
                   " columns, found " + std::to_string(r.v.size()));
    rows.push_back(std::move(r));
  }
  return rows;
}

int dof_index(double v, const std::string& source, const Row& r, int col, const char* what) {
  if (v != std::floor(v) || v < 1 || v > 6)
    throw_config(std::string("WAMIT ") + what + ": " + source + ":" + std::to_string(r.line) + ": column " +
                 std::to_string(col) + ": DOF index must be 1..6 (a single body), found " + std::to_string(v));
  return int(v) - 1;
}

// Index of frequency w in db (setting the frequencies when db has none yet from `all`).
std::size_t frequency_index(const HydroDatabase& db, double w) {
  for (std::size_t i = 0; i < db.frequencies_rad_s.size(); ++i)
    if (std::fabs(db.frequencies_rad_s[i] - w) <= 1e-6 * w) return i;
  return db.frequencies_rad_s.size();
}

void set_or_check_frequencies(HydroDatabase& db, std::vector<double> w, const std::string& source, const char* what) {
  std::sort(w.begin(), w.end());
  w.erase(std::unique(w.begin(), w.end(), [](double a, double b) { return std::fabs(a - b) <= 1e-6 * b; }), w.end());
  if (db.frequencies_rad_s.empty()) {
    db.frequencies_rad_s = w;
    return;
  }
  bool same = w.size() == db.frequencies_rad_s.size();
  for (std::size_t i = 0; same && i < w.size(); ++i) same = frequency_index(db, w[i]) == i;
  if (!same)
    throw_config(std::string("WAMIT ") + what + ": " + source + ": its periods differ from those read before (" +
                 std::to_string(w.size()) + " vs " + std::to_string(db.frequencies_rad_s.size()) + " frequencies)");
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(ErrorCategory::io, "WAMIT: cannot write '" + path + "'");
  out << text;
  if (!out) throw Error(ErrorCategory::io, "WAMIT: write failed for '" + path + "'");
}

void put(std::string& out, const char* fmt, double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, fmt, v);
  out += buf;
}

}  // namespace

void parse_wamit_1(const std::string& text, const std::string& source, const WamitOptions& o, HydroDatabase& db) {
  const auto rows = numeric_rows(text, source, 4, 5, ".1");
  std::vector<double> w;
  for (const auto& r : rows) {
    if (r.v[0] > 0.0)
      w.push_back(two_pi / r.v[0]);
    else if (r.v[0] != 0.0 && r.v[0] != -1.0)
      throw_config("WAMIT .1: " + source + ":" + std::to_string(r.line) +
                   ": column 1: period must be > 0, 0 (infinite frequency) or -1 (zero frequency)");
  }
  set_or_check_frequencies(db, w, source, ".1");
  const std::size_t nf = db.frequency_count();
  db.added_mass.assign(nf, Matrix6d::Zero());
  db.damping.assign(nf, Matrix6d::Zero());
  std::map<std::tuple<std::size_t, int, int>, int> seen;
  for (const auto& r : rows) {
    const int i = dof_index(r.v[1], source, r, 2, ".1"), j = dof_index(r.v[2], source, r, 3, ".1");
    const double s = sign(o, i) * sign(o, j), a = r.v[3] * scale_a(o, i, j) * s;
    const bool limit = r.v[0] <= 0.0;
    if (!limit && r.v.size() != 5)
      throw_config("WAMIT .1: " + source + ":" + std::to_string(r.line) + ": expected 5 columns (PER I J A B)");
    const std::size_t f = r.v[0] == -1.0 ? nf : r.v[0] == 0.0 ? nf + 1 : frequency_index(db, two_pi / r.v[0]);
    if (!seen.emplace(std::make_tuple(f, i, j), r.line).second)
      throw_config("WAMIT .1: " + source + ":" + std::to_string(r.line) + ": entry (" + std::to_string(i + 1) + ", " +
                   std::to_string(j + 1) + ") repeated for this period");
    if (r.v[0] == -1.0) {
      if (!db.added_mass_zero) db.added_mass_zero = Matrix6d::Zero();
      (*db.added_mass_zero)(i, j) = a;
    } else if (r.v[0] == 0.0) {
      if (!db.added_mass_infinite) db.added_mass_infinite = Matrix6d::Zero();
      (*db.added_mass_infinite)(i, j) = a;
    } else {
      db.added_mass[f](i, j) = a;
      db.damping[f](i, j) = r.v[4] * scale_a(o, i, j) * db.frequencies_rad_s[f] * s;
    }
  }
}

void parse_wamit_3(const std::string& text, const std::string& source, const WamitOptions& o, HydroDatabase& db) {
  const auto rows = numeric_rows(text, source, 7, 7, ".3");
  std::vector<double> w;
  std::vector<double> headings;
  for (const auto& r : rows) {
    if (!(r.v[0] > 0.0))
      throw_config("WAMIT .3: " + source + ":" + std::to_string(r.line) + ": column 1: period must be > 0");
    w.push_back(two_pi / r.v[0]);
    headings.push_back(to_heading(o, r.v[1]));
  }
  set_or_check_frequencies(db, w, source, ".3");
  std::sort(headings.begin(), headings.end());
  headings.erase(
      std::unique(headings.begin(), headings.end(), [](double a, double b) { return std::fabs(a - b) < 1e-9; }),
      headings.end());
  db.headings_rad = headings;
  db.excitation.assign(db.heading_count() * db.frequency_count(), Vector6cd::Zero());
  for (const auto& r : rows) {
    const std::size_t f = frequency_index(db, two_pi / r.v[0]);
    const double h = to_heading(o, r.v[1]);
    std::size_t k = 0;
    while (k < headings.size() && std::fabs(headings[k] - h) >= 1e-9) ++k;
    const int i = dof_index(r.v[2], source, r, 3, ".3");
    db.excitation[db.at(k, f)][i] = std::complex<double>(r.v[5], r.v[6]) * (scale_x(o, i) * sign(o, i));
  }
}

void parse_wamit_hst(const std::string& text, const std::string& source, const WamitOptions& o, HydroDatabase& db) {
  const auto rows = numeric_rows(text, source, 3, 3, ".hst");
  db.restoring.setZero();
  for (const auto& r : rows) {
    const int i = dof_index(r.v[0], source, r, 1, ".hst"), j = dof_index(r.v[1], source, r, 2, ".hst");
    db.restoring(i, j) = r.v[2] * scale_c(o, i, j) * sign(o, i) * sign(o, j);
  }
}

HydroDatabase read_wamit(const std::string& stem, const WamitOptions& o) {
  HydroDatabase db;
  db.water_density_kg_m3 = o.water_density_kg_m3;
  db.gravity_m_s2 = o.gravity_m_s2;
  db.length_reference_m = o.length_scale_m;
  parse_wamit_1(read_file_bytes(stem + ".1", "WAMIT .1"), stem + ".1", o, db);
  parse_wamit_3(read_file_bytes(stem + ".3", "WAMIT .3"), stem + ".3", o, db);
  parse_wamit_hst(read_file_bytes(stem + ".hst", "WAMIT .hst"), stem + ".hst", o, db);
  db.validate(stem + ".1/.3/.hst");
  return db;
}

std::string format_wamit_1(const HydroDatabase& db, const WamitOptions& o) {
  std::string out;
  auto limit = [&](double per, const Matrix6d& a) {
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        if (a(i, j) == 0.0) continue;
        put(out, "%14.6E", per);
        put(out, " %5.0f", i + 1.0);
        put(out, " %5.0f", j + 1.0);
        put(out, " %23.15E\n", a(i, j) / scale_a(o, i, j) * sign(o, i) * sign(o, j));
      }
  };
  if (db.added_mass_zero) limit(-1.0, *db.added_mass_zero);
  if (db.added_mass_infinite) limit(0.0, *db.added_mass_infinite);
  // Increasing period, as WAMIT lists them by default.
  for (std::size_t n = db.frequency_count(); n-- > 0;) {
    const double w = db.frequencies_rad_s[n];
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        const double a = db.added_mass[n](i, j), b = db.damping[n](i, j);
        if (a == 0.0 && b == 0.0) continue;
        const double s = sign(o, i) * sign(o, j);
        put(out, "%23.15E", two_pi / w);
        put(out, " %5.0f", i + 1.0);
        put(out, " %5.0f", j + 1.0);
        put(out, " %23.15E", a / scale_a(o, i, j) * s);
        put(out, " %23.15E\n", b / (scale_a(o, i, j) * w) * s);
      }
  }
  return out;
}

std::string format_wamit_3(const HydroDatabase& db, const WamitOptions& o) {
  std::string out;
  for (std::size_t n = db.frequency_count(); n-- > 0;) {
    for (std::size_t h = 0; h < db.heading_count(); ++h) {
      for (int i = 0; i < 6; ++i) {
        const std::complex<double> x = db.excitation[db.at(h, n)][i] / (scale_x(o, i) * sign(o, i));
        put(out, "%23.15E", two_pi / db.frequencies_rad_s[n]);
        put(out, " %23.15E", to_beta_deg(o, db.headings_rad[h]));
        put(out, " %5.0f", i + 1.0);
        put(out, " %23.15E", std::abs(x));
        put(out, " %12.4f", std::arg(x) / deg);
        put(out, " %23.15E", x.real());
        put(out, " %23.15E\n", x.imag());
      }
    }
  }
  return out;
}

std::string format_wamit_hst(const HydroDatabase& db, const WamitOptions& o) {
  std::string out;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      put(out, "%5.0f", i + 1.0);
      put(out, " %5.0f", j + 1.0);
      put(out, " %23.15E\n", db.restoring(i, j) / scale_c(o, i, j) * sign(o, i) * sign(o, j));
    }
  return out;
}

void write_wamit(const HydroDatabase& db, const std::string& stem, const WamitOptions& o) {
  db.validate("to write as WAMIT");
  // WAMIT's .1/.3 files have no forward speed: a database at speed would be read back as a zero-speed one.
  if (db.forward_speed_m_s != 0.0)
    throw_usage("WAMIT export: the database is for a forward speed of " + std::to_string(db.forward_speed_m_s) +
                " m/s; the WAMIT files hold zero-speed results only (write the project's format instead)");
  write_text(stem + ".1", format_wamit_1(db, o));
  write_text(stem + ".3", format_wamit_3(db, o));
  write_text(stem + ".hst", format_wamit_hst(db, o));
}

}  // namespace marops::models::seakeeping
