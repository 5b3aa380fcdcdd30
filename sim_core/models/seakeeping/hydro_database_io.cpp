#include "marops/models/seakeeping/hydro_database_io.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "marops/core/error.hpp"
#include "marops/core/number_text.hpp"

namespace marops::models::seakeeping {
namespace {

const char* magic = "marops-hydro-database";
const int version = 1;

void put(std::string& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  out += buf;
}

void put_matrix(std::string& out, const Matrix6d& m) {
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      if (j) out += ' ';
      put(out, m(i, j));
    }
    out += '\n';
  }
}

// A keyword, then one 6x6 matrix per frequency, each after a comment naming its frequency.
void put_matrix_per_frequency(std::string& out, const char* keyword, const HydroDatabase& db,
                              const std::vector<Matrix6d>& per_frequency) {
  out += keyword;
  out += '\n';
  for (std::size_t f = 0; f < db.frequency_count(); ++f) {
    out += "# w = ";
    put(out, db.frequencies_rad_s[f]);
    out += '\n';
    put_matrix(out, per_frequency[f]);
  }
}

void put_complex_rows(std::string& out, const HydroDatabase& db, const std::vector<Vector6cd>& v) {
  for (std::size_t h = 0; h < db.heading_count(); ++h) {
    for (std::size_t f = 0; f < db.frequency_count(); ++f) {
      const auto& x = v[db.at(h, f)];
      for (int k = 0; k < 6; ++k) {
        if (k) out += ' ';
        put(out, x[k].real());
        out += ' ';
        put(out, x[k].imag());
      }
      out += '\n';
    }
  }
}

// Whitespace-separated tokens, '#' comments to the end of the line, with line numbers for messages.
class Tokens {
 public:
  Tokens(const std::string& text, std::string source) : in_(text), source_(std::move(source)) {}
  bool next(std::string& token) {
    while (true) {
      if (pos_ < words_.size()) {
        token = words_[pos_++];
        return true;
      }
      std::string line;
      if (!std::getline(in_, line)) return false;
      ++line_;
      const auto hash = line.find('#');
      if (hash != std::string::npos) line.resize(hash);
      std::istringstream ws(line);
      words_.clear();
      pos_ = 0;
      for (std::string w; ws >> w;) words_.push_back(w);
    }
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw_config("hydrodynamic database: " + source_ + ":" + std::to_string(line_) + ": " + message);
  }
  double number(const char* what) {
    std::string t;
    if (!next(t)) fail(std::string("unexpected end of file, expected ") + what);
    const auto v = parse_finite_number(t);
    if (!v) fail(std::string("expected ") + what + ", found '" + t + "'");
    return *v;
  }
  std::size_t count(const char* what) {
    const double v = number(what);
    if (v < 0.0 || v != std::floor(v) || v > 1e7) fail(std::string("expected ") + what + " (a count)");
    return std::size_t(v);
  }

 private:
  std::istringstream in_;
  std::string source_;
  std::vector<std::string> words_;
  std::size_t pos_ = 0;
  int line_ = 0;
};

Matrix6d read_matrix(Tokens& t, const char* what) {
  Matrix6d m;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) m(i, j) = t.number(what);
  return m;
}

}  // namespace

std::string format_hydro_database(const HydroDatabase& db) {
  db.validate("to write");
  std::string out;
  out += std::string(magic) + " " + std::to_string(version) + "\n";
  out +=
      "# SI units; body axes x forward, y starboard, z down, about the reference point; e^{i w t} amplitudes per\n"
      "# metre of wave amplitude; headings: propagation relative to the bow, clockwise (0 following, pi head sea).\n";
  out += "water_density_kg_m3 ";
  put(out, db.water_density_kg_m3);
  out += "\ngravity_m_s2 ";
  put(out, db.gravity_m_s2);
  out += "\nlength_reference_m ";
  put(out, db.length_reference_m);
  out += "\nreference_point_m ";
  for (int k = 0; k < 3; ++k) {
    if (k) out += ' ';
    put(out, db.reference_point_m[k]);
  }
  out += "\n";
  if (db.forward_speed_m_s != 0.0) {  // zero speed writes nothing: the files of zero-speed databases stay as they were
    out += "forward_speed_m_s ";
    put(out, db.forward_speed_m_s);
    out += "\n";
  }
  if (!db.content_hash.empty()) out += "content_hash " + db.content_hash + "\n";
  out += "frequencies_rad_s " + std::to_string(db.frequency_count()) + "\n";
  for (std::size_t i = 0; i < db.frequency_count(); ++i) {
    put(out, db.frequencies_rad_s[i]);
    out += '\n';
  }
  out += "headings_rad " + std::to_string(db.heading_count()) + "\n";
  for (double h : db.headings_rad) {
    put(out, h);
    out += '\n';
  }
  out += "restoring\n";
  put_matrix(out, db.restoring);
  if (db.added_mass_zero) {
    out += "added_mass_zero\n";
    put_matrix(out, *db.added_mass_zero);
  }
  if (db.added_mass_infinite) {
    out += "added_mass_infinite\n";
    put_matrix(out, *db.added_mass_infinite);
  }
  put_matrix_per_frequency(out, "added_mass", db, db.added_mass);
  put_matrix_per_frequency(out, "damping", db, db.damping);
  out += "excitation\n# one line per heading (outer) and frequency (inner): Re, Im for surge ... yaw\n";
  put_complex_rows(out, db, db.excitation);
  if (!db.mean_drift.empty()) {
    out += "mean_drift\n";
    for (std::size_t h = 0; h < db.heading_count(); ++h) {
      for (std::size_t f = 0; f < db.frequency_count(); ++f) {
        for (int k = 0; k < 6; ++k) {
          if (k) out += ' ';
          put(out, db.mean_drift[db.at(h, f)][k]);
        }
        out += '\n';
      }
    }
  }
  if (!db.motion_rao.empty()) {
    out += "motion_rao\n";
    put_complex_rows(out, db, db.motion_rao);
  }
  if (db.viscous_roll_damping) {
    out += "# roll moment -(linear p + quadratic |p| p): N m s, kg m^2\nviscous_roll_damping ";
    put(out, db.viscous_roll_damping->linear_n_m_s);
    out += ' ';
    put(out, db.viscous_roll_damping->quadratic_kg_m2);
    out += '\n';
  }
  out += "end\n";
  return out;
}

HydroDatabase parse_hydro_database(const std::string& text, const std::string& source) {
  Tokens t(text, source);
  std::string word;
  if (!t.next(word) || word != magic)
    t.fail(std::string("expected the header '") + magic + " " + std::to_string(version) + "'");
  if (t.count("the format version") != std::size_t(version))
    t.fail("unsupported format version (this build reads version " + std::to_string(version) + ")");
  HydroDatabase db;
  std::set<std::string> seen;
  bool have_f = false, have_h = false, ended = false;
  auto need_dims = [&](const std::string& key) {
    if (!have_f || !have_h) t.fail("'" + key + "' must follow frequencies_rad_s and headings_rad");
  };
  auto complex_rows = [&](std::vector<Vector6cd>& v, const char* what) {
    v.assign(db.heading_count() * db.frequency_count(), Vector6cd::Zero());
    for (auto& x : v)
      for (int k = 0; k < 6; ++k) {
        const double re = t.number(what);
        x[k] = {re, t.number(what)};
      }
  };
  while (t.next(word)) {
    if (!seen.insert(word).second) t.fail("'" + word + "' appears twice");
    if (word == "end") {
      ended = true;
      break;
    } else if (word == "water_density_kg_m3") {
      db.water_density_kg_m3 = t.number("the water density");
    } else if (word == "gravity_m_s2") {
      db.gravity_m_s2 = t.number("gravity");
    } else if (word == "length_reference_m") {
      db.length_reference_m = t.number("the reference length");
    } else if (word == "reference_point_m") {
      for (int k = 0; k < 3; ++k) db.reference_point_m[k] = t.number("a reference point coordinate");
    } else if (word == "forward_speed_m_s") {
      db.forward_speed_m_s = t.number("the forward speed in m/s");
    } else if (word == "content_hash") {
      if (!t.next(db.content_hash)) t.fail("expected the content hash");
    } else if (word == "frequencies_rad_s") {
      db.frequencies_rad_s.resize(t.count("the number of frequencies"));
      for (auto& w : db.frequencies_rad_s) w = t.number("a frequency in rad/s");
      have_f = true;
    } else if (word == "headings_rad") {
      db.headings_rad.resize(t.count("the number of headings"));
      for (auto& h : db.headings_rad) h = t.number("a heading in rad");
      have_h = true;
    } else if (word == "restoring") {
      db.restoring = read_matrix(t, "a restoring coefficient");
    } else if (word == "added_mass_zero") {
      db.added_mass_zero = read_matrix(t, "an A(0) coefficient");
    } else if (word == "added_mass_infinite") {
      db.added_mass_infinite = read_matrix(t, "an A(inf) coefficient");
    } else if (word == "added_mass") {
      need_dims(word);
      db.added_mass.resize(db.frequency_count());
      for (auto& m : db.added_mass) m = read_matrix(t, "an added-mass coefficient");
    } else if (word == "damping") {
      need_dims(word);
      db.damping.resize(db.frequency_count());
      for (auto& m : db.damping) m = read_matrix(t, "a damping coefficient");
    } else if (word == "excitation") {
      need_dims(word);
      complex_rows(db.excitation, "an excitation Re or Im");
    } else if (word == "mean_drift") {
      need_dims(word);
      db.mean_drift.assign(db.heading_count() * db.frequency_count(), Vector6d::Zero());
      for (auto& d : db.mean_drift)
        for (int k = 0; k < 6; ++k) d[k] = t.number("a mean drift coefficient");
    } else if (word == "motion_rao") {
      need_dims(word);
      complex_rows(db.motion_rao, "a motion RAO Re or Im");
    } else if (word == "viscous_roll_damping") {
      ViscousRollDamping v;
      v.linear_n_m_s = t.number("the linear viscous roll damping in N m s");
      v.quadratic_kg_m2 = t.number("the quadratic viscous roll damping in kg m^2");
      db.viscous_roll_damping = v;
    } else {
      t.fail("unknown keyword '" + word +
             "' (expected water_density_kg_m3, gravity_m_s2, length_reference_m, reference_point_m, "
             "forward_speed_m_s, content_hash, "
             "frequencies_rad_s, headings_rad, restoring, added_mass_zero, added_mass_infinite, added_mass, damping, "
             "excitation, mean_drift, motion_rao, viscous_roll_damping or end)");
    }
  }
  if (!ended) t.fail("missing 'end' (file truncated?)");
  for (const char* required : {"frequencies_rad_s", "headings_rad", "restoring", "added_mass", "damping", "excitation"})
    if (!seen.count(required)) t.fail(std::string("missing block '") + required + "'");
  db.validate(source);
  return db;
}

std::string read_file_bytes(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCategory::io, what + ": cannot open '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_hydro_database(const HydroDatabase& db, const std::string& path) {
  const std::string text = format_hydro_database(db);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(ErrorCategory::io, "hydrodynamic database: cannot write '" + path + "'");
  out << text;
  if (!out) throw Error(ErrorCategory::io, "hydrodynamic database: write failed for '" + path + "'");
}

HydroDatabase read_hydro_database(const std::string& path) {
  return parse_hydro_database(read_file_bytes(path, "hydrodynamic database"), path);
}

}  // namespace marops::models::seakeeping
