#include "marops/models/vessel/force_rao.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>

#include "marops/core/error.hpp"
#include "marops/core/math/angles.hpp"
#include "marops/core/math/constants.hpp"
#include "marops/core/numeric_table.hpp"

namespace marops::models {

namespace {
using math::pi;
using math::two_pi;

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

void ForceRaoTable::interpolate(double omega, double beta, double* out, double* slope, double* curvature) const {
  std::size_t iw;
  double fw;
  bracket(omegas, omega, iw, fw);
  const std::size_t iw1 = omegas.size() > 1 ? iw + 1 : iw;
  const std::size_t nh = headings.size();
  const auto at = [&](std::size_t w, std::size_t h, int k) {
    return values[(w * nh + h) * 12 + static_cast<std::size_t>(k)];
  };
  // Linear in omega first: the value at each heading node used below.
  const auto node = [&](std::size_t h, int k) { return at(iw, h, k) + fw * (at(iw1, h, k) - at(iw, h, k)); };
  if (nh == 1) {
    for (int k = 0; k < 12; ++k) {
      out[k] = node(0, k);
      if (slope) slope[k] = 0.0;
      if (curvature) curvature[k] = 0.0;
    }
    return;
  }
  // Periodic heading: the interval [beta_i, beta_i+1) holding beta, unwrapped (node j is headings[j mod nh] plus
  // 2 pi per wrap), so that the interval after the last heading runs to the first one plus 2 pi.
  const double b = math::wrap_to_two_pi_closed(beta);
  const long n = static_cast<long>(nh);
  long i;
  double bu = b;
  if (b < headings.front()) {
    i = n - 1;
    bu = b + two_pi;
  } else {
    i = static_cast<long>(std::upper_bound(headings.begin(), headings.end(), b) - headings.begin()) - 1;
  }
  const auto angle = [&](long j) {
    const long wraps = j >= 0 ? j / n : -((-j + n - 1) / n);
    return headings[static_cast<std::size_t>(j - wraps * n)] + two_pi * static_cast<double>(wraps);
  };
  const auto index = [&](long j) { return static_cast<std::size_t>(((j % n) + n) % n); };
  const double b_m = angle(i - 1), b_0 = angle(i), b_1 = angle(i + 1), b_2 = angle(i + 2);
  const double span = b_1 - b_0, t = (bu - b_0) / span, t2 = t * t, t3 = t2 * t;
  // Cubic Hermite in heading with Catmull-Rom tangents (the central difference over the two neighbouring nodes):
  // C1 in beta, so the wave load of a turning hull has no kink at a table heading, and exact for a linear variation.
  const double h00 = 2.0 * t3 - 3.0 * t2 + 1.0, h10 = t3 - 2.0 * t2 + t, h01 = 3.0 * t2 - 2.0 * t3, h11 = t3 - t2;
  const double d00 = 6.0 * t2 - 6.0 * t, d10 = 3.0 * t2 - 4.0 * t + 1.0, d01 = 6.0 * t - 6.0 * t2, d11 = 3.0 * t2 - 2.0 * t;
  const double e00 = 12.0 * t - 6.0, e10 = 6.0 * t - 4.0, e01 = 6.0 - 12.0 * t, e11 = 6.0 * t - 2.0;
  for (int k = 0; k < 12; ++k) {
    const double y_m = node(index(i - 1), k), y_0 = node(index(i), k), y_1 = node(index(i + 1), k),
                 y_2 = node(index(i + 2), k);
    const double m_0 = (y_1 - y_m) / (b_1 - b_m), m_1 = (y_2 - y_0) / (b_2 - b_0);
    out[k] = h00 * y_0 + h10 * span * m_0 + h01 * y_1 + h11 * span * m_1;
    if (slope) slope[k] = (d00 * y_0 + d10 * span * m_0 + d01 * y_1 + d11 * span * m_1) / span;
    if (curvature) curvature[k] = (e00 * y_0 + e10 * span * m_0 + e01 * y_1 + e11 * span * m_1) / (span * span);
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
