#include "marops/models/seakeeping/radiation_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "marops/core/error.hpp"

namespace marops::models::seakeeping {
namespace {

using cd = std::complex<double>;

// Polynomial value sum_k coeff[k] s^k (+ s^n when monic).
cd poly(const Eigen::VectorXd& coeff, cd s, bool monic) {
  cd v = monic ? 1.0 : 0.0;
  for (int k = int(coeff.size()) - 1; k >= 0; --k) v = v * s + coeff[k];
  return v;
}

// A fixed-order fit in scaled variables: s_m = i w_m / w0, data d_m (K/kappa when A(inf) is known, else
// (B + i w A)/kappa with alpha = A(inf) w0 / kappa unknown).
struct ScaledFit {
  Eigen::VectorXd q;  // Q monic: s^n + sum q_k s^k
  Eigen::VectorXd p;  // P = sum_{k=1}^{n-1} p_k s^k (p_0 = 0)
  double alpha = 0.0;
};

Eigen::VectorXd solve_ls(const Eigen::MatrixXd& m, const Eigen::VectorXd& rhs) {
  // Column scaling keeps the normal equations of high powers of s balanced.
  Eigen::VectorXd scale(m.cols());
  for (int k = 0; k < m.cols(); ++k) scale[k] = std::max(m.col(k).norm(), 1e-300);
  const Eigen::MatrixXd ms = m * scale.cwiseInverse().asDiagonal();
  const Eigen::VectorXd x = ms.colPivHouseholderQr().solve(rhs);
  return x.cwiseQuotient(scale);
}

ScaledFit fit_order(int n, const std::vector<cd>& s, const std::vector<cd>& d, bool estimate_alpha, double alpha_known,
                    int iterations) {
  const int M = int(s.size());
  const int np = n - 1, na = estimate_alpha ? 1 : 0;
  // Sanathanan-Koerner on Q d - R = 0 with R = sum_{k=1}^{nr} r_k s^k: for a known A(inf), d is K and R = P (degree
  // n - 1); otherwise d = K + alpha s and R = P + alpha s Q (degree n + 1, its constraints imposed in the final step
  // below). Both are linear in (q, r).
  const int nr = estimate_alpha ? n + 1 : n - 1;
  const int cols = n + nr;
  ScaledFit fit;
  fit.q = Eigen::VectorXd::Zero(n);
  fit.p = Eigen::VectorXd::Zero(n);
  std::vector<cd> q_prev(std::size_t(M), 1.0);
  // Data for the known-A(inf) case: K = d - alpha s.
  std::vector<cd> data(d);
  if (!estimate_alpha)
    for (int m = 0; m < M; ++m) data[std::size_t(m)] = d[std::size_t(m)] - alpha_known * s[std::size_t(m)];
  for (int it = 0; it < iterations; ++it) {
    Eigen::MatrixXd a(2 * M, cols);
    Eigen::VectorXd rhs(2 * M);
    for (int m = 0; m < M; ++m) {
      const cd w = 1.0 / q_prev[std::size_t(m)], sm = s[std::size_t(m)], dm = data[std::size_t(m)];
      std::vector<cd> row(static_cast<std::size_t>(cols), cd(0.0, 0.0));
      cd sk = 1.0;
      for (int k = 0; k <= std::max(n, nr); ++k) {
        if (k < n) row[std::size_t(k)] = sk * dm * w;
        if (k >= 1 && k <= nr) row[std::size_t(n + k - 1)] = -sk * w;
        if (k < std::max(n, nr)) sk *= sm;
      }
      const cd r = -std::pow(sm, n) * dm * w;
      for (int c = 0; c < cols; ++c) {
        a(2 * m, c) = row[std::size_t(c)].real();
        a(2 * m + 1, c) = row[std::size_t(c)].imag();
      }
      rhs[2 * m] = r.real();
      rhs[2 * m + 1] = r.imag();
    }
    const Eigen::VectorXd x = solve_ls(a, rhs);
    const Eigen::VectorXd q_old = fit.q;
    fit.q = x.head(n);
    for (int m = 0; m < M; ++m) q_prev[std::size_t(m)] = poly(fit.q, s[std::size_t(m)], true);
    if (it > 0 && (fit.q - q_old).norm() <= 1e-12 * (1.0 + fit.q.norm())) break;
  }

  // Poles: the companion matrix's eigenvalues; reflect those in the right half-plane and rebuild Q from them.
  Eigen::MatrixXd comp = Eigen::MatrixXd::Zero(n, n);
  for (int k = 1; k < n; ++k) comp(k, k - 1) = 1.0;
  for (int k = 0; k < n; ++k) comp(k, n - 1) = -fit.q[k];
  const Eigen::VectorXcd poles = comp.eigenvalues();
  Eigen::VectorXcd c = Eigen::VectorXcd::Zero(n + 1);
  c[0] = 1.0;  // highest power first while multiplying
  int deg = 0;
  for (int k = 0; k < n; ++k) {
    cd pole = poles[k];
    if (pole.real() >= 0.0) pole = cd(-std::max(std::fabs(pole.real()), 1e-6 * std::abs(pole) + 1e-9), pole.imag());
    for (int j = deg + 1; j >= 1; --j) c[j] -= pole * c[j - 1];
    ++deg;
  }
  for (int k = 0; k < n; ++k) fit.q[k] = c[n - k].real();

  // Numerator (and alpha) for the final, stable denominator: minimise |d - P/Q - alpha s| (or |K - P/Q|).
  const int cols2 = np + na;
  Eigen::MatrixXd a(2 * M, cols2);
  Eigen::VectorXd rhs(2 * M);
  for (int m = 0; m < M; ++m) {
    const cd sm = s[std::size_t(m)], qm = poly(fit.q, sm, true);
    cd sk = sm;
    for (int k = 1; k <= np; ++k) {
      const cd v = sk / qm;
      a(2 * m, k - 1) = v.real();
      a(2 * m + 1, k - 1) = v.imag();
      sk *= sm;
    }
    if (estimate_alpha) {
      a(2 * m, np) = sm.real();
      a(2 * m + 1, np) = sm.imag();
    }
    rhs[2 * m] = data[std::size_t(m)].real();
    rhs[2 * m + 1] = data[std::size_t(m)].imag();
  }
  const Eigen::VectorXd x = solve_ls(a, rhs);
  for (int k = 1; k <= np; ++k) fit.p[k] = x[k - 1];
  fit.alpha = estimate_alpha ? x[np] : alpha_known;
  return fit;
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

}  // namespace

double min_real_part(const RadiationStateSpace& model, double omega_min, double omega_max) {
  double m = std::numeric_limits<double>::infinity();
  const double lo = std::log(omega_min / 10.0), hi = std::log(omega_max * 10.0);
  for (int k = 0; k < 400; ++k) m = std::min(m, model.response(std::exp(lo + (hi - lo) * k / 399.0)).real());
  return m;
}

double impulse_response_from_damping(const std::vector<double>& w, const std::vector<double>& b, double t) {
  double sum = 0.0, w0 = 0.0, f0 = 0.0;
  for (std::size_t k = 0; k < w.size(); ++k) {
    const double f1 = b[k] * std::cos(w[k] * t);
    sum += 0.5 * (w[k] - w0) * (f0 + f1);
    w0 = w[k];
    f0 = f1;
  }
  return 2.0 / 3.14159265358979323846 * sum;
}

RadiationFitReport fit_radiation_kernel(const std::vector<double>& w, const std::vector<double>& added_mass,
                                        const std::vector<double>& damping, std::optional<double> a_inf,
                                        const RadiationFitOptions& o, bool diagonal) {
  const std::size_t M = w.size();
  if (added_mass.size() != M || damping.size() != M)
    throw_usage("radiation fit: one added mass and one damping value per frequency expected");
  if (o.min_order < 1 || o.max_order < o.min_order) throw_usage("radiation fit: need 1 <= min_order <= max_order");
  if (2 * M < std::size_t(2 * o.max_order + 1))
    throw_model("radiation fit: " + std::to_string(M) + " frequencies are too few for order " +
                std::to_string(o.max_order));
  for (std::size_t k = 0; k < M; ++k)
    if (!(w[k] > 0.0) || (k > 0 && !(w[k] > w[k - 1])))
      throw_model("radiation fit: frequencies must be positive and increase");
  const double w0 = w.back();
  // Data scaled: s = i w / w0, d = (B + i w A) / kappa.
  std::vector<cd> s(M), d(M);
  double kappa = 0.0;
  for (std::size_t k = 0; k < M; ++k) {
    const double a_rel = a_inf ? added_mass[k] - *a_inf : added_mass[k];
    kappa = std::max(kappa, std::abs(cd(damping[k], w[k] * a_rel)));
  }
  if (!(kappa > 0.0)) kappa = 1.0;
  for (std::size_t k = 0; k < M; ++k) {
    s[k] = cd(0.0, w[k] / w0);
    d[k] = cd(damping[k], w[k] * added_mass[k]) / kappa;
  }
  const double alpha_known = a_inf ? *a_inf * w0 / kappa : 0.0;
  const double b_max = max_abs(damping);

  RadiationFitReport report;
  bool have = false, have_ok = false;
  RadiationKernel best;
  for (int n = o.min_order; n <= o.max_order; ++n) {
    const ScaledFit f = fit_order(n, s, d, !a_inf, alpha_known, o.iterations);
    RadiationKernel k;
    k.model.a = Eigen::MatrixXd::Zero(n, n);
    for (int r = 0; r + 1 < n; ++r) k.model.a(r, r + 1) = w0;
    for (int c = 0; c < n; ++c) k.model.a(n - 1, c) = -f.q[c] * w0;
    k.model.b = Eigen::VectorXd::Zero(n);
    k.model.b[n - 1] = w0;
    k.model.c = kappa * f.p.transpose();
    k.added_mass_infinite = f.alpha * kappa / w0;
    double num = 0.0, den = 0.0;
    for (std::size_t m = 0; m < M; ++m) {
      const cd data(damping[m], w[m] * (added_mass[m] - k.added_mass_infinite));
      num += std::norm(k.model.response(w[m]) - data);
      den += std::norm(data);
    }
    k.fit_error = den > 0.0 ? std::sqrt(num / den) : 0.0;
    k.min_real_part = min_real_part(k.model, w.front(), w.back());
    k.passive = !diagonal || k.min_real_part >= -1e-6 * b_max;
    report.error_by_order.emplace_back(n, k.fit_error);
    const bool ok = k.passive && k.fit_error <= o.target_error;
    if (ok) {
      best = k;
      have_ok = true;
      break;
    }
    // Fallback ranking: passive before non-passive, then the smaller error.
    if (!have || (k.passive && !best.passive) || (k.passive == best.passive && k.fit_error < best.fit_error)) best = k;
    have = true;
  }
  (void)have_ok;
  report.kernel = best;
  return report;
}

RadiationModel fit_radiation_model(const HydroDatabase& db, const RadiationFitOptions& o) {
  db.validate("for the radiation fit");
  const std::size_t nf = db.frequency_count();
  RadiationModel out;
  double b_ref[6], k_ref[6];
  auto series = [&](int i, int j, std::vector<double>& a, std::vector<double>& b) {
    a.resize(nf);
    b.resize(nf);
    for (std::size_t f = 0; f < nf; ++f) {
      a[f] = db.added_mass[f](i, j);
      b[f] = db.damping[f](i, j);
    }
  };
  auto memory_size = [&](int i, int j, const std::vector<double>& a) {
    const double a_end = db.added_mass_infinite ? (*db.added_mass_infinite)(i, j) : a.back();
    double m = 0.0;
    for (std::size_t f = 0; f < nf; ++f) m = std::max(m, db.frequencies_rad_s[f] * std::fabs(a[f] - a_end));
    return m;
  };
  std::vector<double> a, b;
  for (int i = 0; i < 6; ++i) {
    series(i, i, a, b);
    b_ref[i] = max_abs(b);
    k_ref[i] = memory_size(i, i, a);
  }
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      series(i, j, a, b);
      const double bs = std::sqrt(b_ref[i] * b_ref[j]), ks = std::sqrt(k_ref[i] * k_ref[j]);
      const bool significant = (bs > 0.0 && max_abs(b) > o.negligible_fraction * bs) ||
                               (ks > 0.0 && memory_size(i, j, a) > o.negligible_fraction * ks);
      std::optional<double> a_inf;
      if (db.added_mass_infinite) a_inf = (*db.added_mass_infinite)(i, j);
      if (!significant) {
        out.added_mass_infinite(i, j) = a_inf ? *a_inf : a.back();
        continue;
      }
      RadiationKernel k = fit_radiation_kernel(db.frequencies_rad_s, a, b, a_inf, o, i == j).kernel;
      k.row = i;
      k.col = j;
      out.added_mass_infinite(i, j) = k.added_mass_infinite;
      out.kernels.push_back(std::move(k));
    }
  }
  return out;
}

}  // namespace marops::models::seakeeping
