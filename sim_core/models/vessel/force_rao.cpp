#include "marops/models/vessel/force_rao.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>

#include "marops/core/error.hpp"
#include "marops/core/numeric_table.hpp"

namespace marops::models {

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double two_pi = 2.0 * pi;

// Bracketing index and weight of v in an increasing grid, clamped at the ends.
void bracket(const std::vector<double>& grid, double v, std::size_t& i, double& f) {
  if (grid.size() == 1 || v <= grid.front()) {
    i = 0;
    f = 0.0;
    return;
  }
  if (v >= grid.back()) {
    i = grid.size() - 2;
    f = 1.0;
    return;
  }
  i = static_cast<std::size_t>(std::upper_bound(grid.begin(), grid.end(), v) - grid.begin()) - 1;
  f = (v - grid[i]) / (grid[i + 1] - grid[i]);
}
}  // namespace

void ForceRaoTable::interpolate_frequency(double omega, double* out) const {
  std::size_t i;
  double f;
  bracket(omegas, omega, i, f);
  const std::size_t nh = headings.size();
  const std::size_t i1 = omegas.size() > 1 ? i + 1 : i;
  const double* a = &values[i * nh * 12];
  const double* b = &values[i1 * nh * 12];
  for (std::size_t k = 0; k < nh * 12; ++k) out[k] = a[k] + f * (b[k] - a[k]);
}

void ForceRaoTable::interpolate(double omega, double beta, double* out) const {
  std::size_t iw;
  double fw;
  bracket(omegas, omega, iw, fw);
  const std::size_t iw1 = omegas.size() > 1 ? iw + 1 : iw;
  // Periodic heading: wrap into [0, 2 pi) and find the interval (the last one wraps to the first heading).
  double b = std::fmod(beta, two_pi);
  if (b < 0.0) b += two_pi;
  const std::size_t nh = headings.size();
  std::size_t ih = 0, ih1 = 0;
  double fh = 0.0;
  if (nh > 1) {
    if (b < headings.front() || b >= headings.back()) {
      ih = nh - 1;
      ih1 = 0;
      const double span = headings.front() + two_pi - headings.back();
      const double d = b >= headings.back() ? b - headings.back() : b + two_pi - headings.back();
      fh = d / span;
    } else {
      ih = static_cast<std::size_t>(std::upper_bound(headings.begin(), headings.end(), b) - headings.begin()) - 1;
      ih1 = ih + 1;
      fh = (b - headings[ih]) / (headings[ih1] - headings[ih]);
    }
  }
  for (int k = 0; k < 12; ++k) {
    const auto at = [&](std::size_t w, std::size_t h) { return values[(w * nh + h) * 12 + static_cast<std::size_t>(k)]; };
    const double lo = at(iw, ih) + fh * (at(iw, ih1) - at(iw, ih));
    const double hi = at(iw1, ih) + fh * (at(iw1, ih1) - at(iw1, ih));
    out[k] = lo + fw * (hi - lo);
  }
}

ForceRaoTable load_force_rao_csv(const std::string& path) {
  NumericTableRules rules;
  rules.columns = 14;
  rules.what = "force RAO table";
  const NumericTable table = read_numeric_table(path, rules);
  std::vector<std::vector<double>> rows;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    rows.emplace_back(table.values.begin() + static_cast<long>(r * 14), table.values.begin() + static_cast<long>(r * 14 + 14));
  }
  ForceRaoTable t;
  for (const auto& r : rows) {
    t.omegas.push_back(r[0]);
    t.headings.push_back(r[1]);
  }
  auto unique_sorted = [](std::vector<double>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  };
  unique_sorted(t.omegas);
  unique_sorted(t.headings);
  if (t.omegas.empty()) throw_config("force RAO table: " + path + ": no data rows");
  if (t.omegas.front() <= 0.0) throw_config("force RAO table: " + path + ": frequencies must be > 0");
  if (t.headings.front() < 0.0 || t.headings.back() >= two_pi) {
    throw_config("force RAO table: " + path + ": headings must lie in [0, 2 pi)");
  }
  if (rows.size() != t.omegas.size() * t.headings.size()) {
    throw_config("force RAO table: " + path + ": not a full grid (" + std::to_string(rows.size()) + " rows for " +
                 std::to_string(t.omegas.size()) + " frequencies x " + std::to_string(t.headings.size()) + " headings)");
  }
  t.resize(t.omegas.size(), t.headings.size());
  std::vector<char> seen(rows.size(), 0);
  for (const auto& r : rows) {
    const auto iw = static_cast<std::size_t>(std::lower_bound(t.omegas.begin(), t.omegas.end(), r[0]) - t.omegas.begin());
    const auto ih =
        static_cast<std::size_t>(std::lower_bound(t.headings.begin(), t.headings.end(), r[1]) - t.headings.begin());
    const std::size_t cell = iw * t.headings.size() + ih;
    if (seen[cell]) throw_config("force RAO table: " + path + ": duplicate row for omega " + std::to_string(r[0]));
    seen[cell] = 1;
    for (int k = 0; k < 12; ++k) t.values[cell * 12 + static_cast<std::size_t>(k)] = r[2 + static_cast<std::size_t>(k)];
  }
  return t;
}

void save_force_rao_csv(const ForceRaoTable& t, const std::string& path, const std::string& comment) {
  std::ofstream out(path);
  if (!out) throw Error(ErrorCategory::io, "force RAO table: cannot write '" + path + "'");
  std::size_t start = 0;
  while (start <= comment.size()) {
    const auto end = comment.find('\n', start);
    out << "# " << comment.substr(start, end == std::string::npos ? std::string::npos : end - start) << "\n";
    if (end == std::string::npos) break;
    start = end + 1;
  }
  out << "omega_rad_s,beta_rad,re_surge,im_surge,re_sway,im_sway,re_heave,im_heave,re_roll,im_roll,re_pitch,im_pitch,"
         "re_yaw,im_yaw\n";
  char buffer[64];
  for (std::size_t iw = 0; iw < t.omegas.size(); ++iw) {
    for (std::size_t ih = 0; ih < t.headings.size(); ++ih) {
      std::snprintf(buffer, sizeof buffer, "%.10g,%.10g", t.omegas[iw], t.headings[ih]);
      out << buffer;
      for (int k = 0; k < 12; ++k) {
        std::snprintf(buffer, sizeof buffer, ",%.10g", t.values[(iw * t.headings.size() + ih) * 12 + static_cast<std::size_t>(k)]);
        out << buffer;
      }
      out << "\n";
    }
  }
}

std::vector<double> default_rao_omegas() {
  std::vector<double> w;
  for (int i = 0; i < 60; ++i) w.push_back(0.05 + (3.0 - 0.05) * i / 59.0);
  return w;
}

std::vector<double> default_rao_headings() {
  std::vector<double> b;
  for (int i = 0; i < 36; ++i) b.push_back(i * 10.0 * pi / 180.0);
  return b;
}

namespace {
using cplx = std::complex<double>;

// Composite 8-point Gauss-Legendre over [a, b] with 8 panels: exact to round-off for the at most ~5 oscillations
// of a wave over the hull at 3 rad/s.
template <typename F>
cplx integrate(F f, double a, double b) {
  static const double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  static const double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  const int panels = 8;
  const double h = (b - a) / panels;
  cplx sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double mid = a + (p + 0.5) * h;
    for (int k = 0; k < 4; ++k) {
      sum += w[k] * (f(mid - 0.5 * h * x[k]) + f(mid + 0.5 * h * x[k]));
    }
  }
  return sum * (0.5 * h);
}

// Froude-Krylov force and moment (6 complex values) per unit amplitude on the equivalent box.
void box_fk(const BoxHull& hull, double omega, double beta, cplx* out) {
  const double k = omega * omega / hull.gravity;
  const double length = hull.waterplane_area / hull.beam;
  const double depth = hull.displaced_volume / hull.waterplane_area;
  const double x_mid = 0.5 * hull.lpp - hull.lcg_rel_ap;  // midship relative to the CG, forward
  const double xa = x_mid - 0.5 * length, xf = x_mid + 0.5 * length;
  const double yp = -0.5 * hull.beam, ys = 0.5 * hull.beam;
  const double zw = hull.vcg_rel_bl - hull.draught;  // waterline, z down from the CG
  const double zb = zw + depth;                      // bottom of the equivalent box
  const double kx = k * std::cos(beta), ky = k * std::sin(beta);
  const cplx i(0.0, 1.0);
  auto ex = [&](double x) { return std::exp(-i * kx * x); };
  auto ey = [&](double y) { return std::exp(-i * ky * y); };
  auto ez = [&](double z) { return cplx(std::exp(-k * (z - zw)), 0.0); };
  const cplx Ix0 = integrate(ex, xa, xf), Ix1 = integrate([&](double x) { return x * ex(x); }, xa, xf);
  const cplx Iy0 = integrate(ey, yp, ys), Iy1 = integrate([&](double y) { return y * ey(y); }, yp, ys);
  const cplx Iz0 = integrate(ez, zw, zb), Iz1 = integrate([&](double z) { return z * ez(z); }, zw, zb);
  const double rg = hull.water_density * hull.gravity;
  const cplx bottom = ez(zb);
  // F = -int p n dS, M = -int p (r x n) dS over bottom (n = +z), sides (n = +-y) and ends (n = +-x).
  out[0] = -rg * (ex(xf) - ex(xa)) * Iy0 * Iz0;
  out[1] = -rg * (ey(ys) - ey(yp)) * Ix0 * Iz0;
  out[2] = -rg * bottom * Ix0 * Iy0;
  out[3] = -rg * bottom * Ix0 * Iy1 + rg * (ey(ys) - ey(yp)) * Ix0 * Iz1;
  out[4] = rg * bottom * Ix1 * Iy0 - rg * (ex(xf) - ex(xa)) * Iy0 * Iz1;
  out[5] = -rg * (ey(ys) - ey(yp)) * Ix1 * Iz0 + rg * (ex(xf) - ex(xa)) * Iy1 * Iz0;
}
}  // namespace

ForceRaoTable box_froude_krylov_rao(const BoxHull& hull, const std::vector<double>& omegas,
                                    const std::vector<double>& headings) {
  // Long-wave consistency: scale roll and pitch so that M4 -> i k C44 (beam sea) and M5 -> -i k C55 (following sea).
  double scale[6] = {1, 1, 1, 1, 1, 1};
  cplx f[6];
  const double k_small = 1e-5;
  const double w_small = std::sqrt(k_small * hull.gravity);
  if (hull.restoring_roll > 0.0) {
    box_fk(hull, w_small, 0.5 * pi, f);
    scale[3] = hull.restoring_roll / (f[3].imag() / k_small);
  }
  if (hull.restoring_pitch > 0.0) {
    box_fk(hull, w_small, 0.0, f);
    scale[4] = hull.restoring_pitch / (-f[4].imag() / k_small);
  }
  ForceRaoTable t;
  t.omegas = omegas;
  t.headings = headings;
  t.resize(omegas.size(), headings.size());
  for (std::size_t iw = 0; iw < omegas.size(); ++iw) {
    for (std::size_t ih = 0; ih < headings.size(); ++ih) {
      box_fk(hull, omegas[iw], headings[ih], f);
      for (int d = 0; d < 6; ++d) {
        t.re(iw, ih, d) = scale[d] * f[d].real();
        t.im(iw, ih, d) = scale[d] * f[d].imag();
      }
    }
  }
  return t;
}

}  // namespace marops::models
