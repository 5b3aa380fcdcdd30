#include "marops/models/ocean/spectrum.hpp"

#include <algorithm>
#include <cmath>

#include "marops/core/error.hpp"
#include "marops/core/math/constants.hpp"
#include "marops/core/numeric_table.hpp"

namespace marops::models::ocean {

using math::pi;

double pierson_moskowitz_density(double w, double hs, double tp) {
  if (w <= 0.0 || hs <= 0.0 || tp <= 0.0) return 0.0;
  const double wp = 2.0 * pi / tp;
  const double r = wp / w;
  const double r4 = r * r * r * r;
  // (5/16) Hs^2 wp^4 w^-5 exp(-5/4 (w/wp)^-4)
  return 5.0 / 16.0 * hs * hs * r4 / w * std::exp(-1.25 * r4);
}

double jonswap_density(double w, double hs, double tp, double gamma) {
  if (w <= 0.0 || hs <= 0.0 || tp <= 0.0) return 0.0;
  const double wp = 2.0 * pi / tp;
  const double sigma = w <= wp ? 0.07 : 0.09;
  const double d = (w - wp) / (sigma * wp);
  const double peak = std::pow(gamma, std::exp(-0.5 * d * d));
  return (1.0 - 0.287 * std::log(gamma)) * pierson_moskowitz_density(w, hs, tp) * peak;
}

namespace {

// One Torsethaugen system: significant height hj, peak period tpj, peak factor gamma (1 for none). The generalized
// JONSWAP shape with N = M = 4 in circular frequency,
//   S_j(w) = G0 A_gamma hj^2 / 16 * wpj^3 w^-4 exp(-(wpj / w)^4) gamma^exp(-(w/wpj - 1)^2 / (2 sigma^2)),
// is DNV's E_j S_j(f~) with f~ = w / wpj, moved from frequency in Hz to rad/s. G0 = 4 / Gamma(3/4) (DNV prints 3.26)
// makes the gamma = 1 shape integrate to hj^2 / 16 exactly; A_gamma = (1 + 1.1 (ln gamma)^1.19) / gamma is DNV's fit.
double torsethaugen_system(double w, double hj, double tpj, double gamma) {
  if (hj <= 0.0 || tpj <= 0.0) return 0.0;
  const double g0 = 4.0 / std::tgamma(0.75);
  const double wp = 2.0 * pi / tpj;
  const double r = wp / w;
  const double r4 = r * r * r * r;
  double shape = g0 * hj * hj / 16.0 * wp * wp * wp / (w * w * w * w) * std::exp(-r4);
  if (gamma > 1.0) {
    const double sigma = w <= wp ? 0.07 : 0.09;
    const double d = (w / wp - 1.0) / sigma;
    shape *= (1.0 + 1.1 * std::pow(std::log(gamma), 1.19)) / gamma * std::pow(gamma, std::exp(-0.5 * d * d));
  }
  return shape;
}

}  // namespace

double torsethaugen_density(double w, double hs, double tp) {
  if (w <= 0.0 || hs <= 0.0 || tp <= 0.0) return 0.0;
  // DNV-RP-C205 (2010) 3.5.7, Torsethaugen & Haver (2004) Table 1.
  constexpr double a_f = 6.6, a_e = 2.0, t_u = 25.0, a10 = 0.7, a1 = 0.5, k_g = 35.0, b1 = 2.0, a20 = 0.6, a2 = 0.3,
                   a3 = 6.0, g = 9.81;
  const double t_f = a_f * std::cbrt(hs);   // peak period of a fully developed sea of height hs
  const double t_l = a_e * std::sqrt(hs);   // lower limit of Tp
  // gamma of the wind-sea peak from its steepness; below 1 (a gentle sea of small Hs near Tf) it is held at 1, where
  // A_gamma = 1 (the published fit (ln gamma)^1.19 is undefined for gamma < 1).
  const auto steep_gamma = [&](double h, double t) { return k_g * std::pow(2.0 * pi / g * h / (t * t), 6.0 / 7.0); };
  if (tp <= t_f) {
    // wind-dominated: the wind sea at Tp is primary, a swell peak at Tf + b1 secondary.
    const double eps_l = t_f > t_l ? std::clamp((t_f - tp) / (t_f - t_l), 0.0, 1.0) : 1.0;
    const double r_w = (1.0 - a10) * std::exp(-(eps_l / a1) * (eps_l / a1)) + a10;
    const double h1 = r_w * hs;
    const double h2 = std::sqrt(1.0 - r_w * r_w) * hs;
    return torsethaugen_system(w, h1, tp, std::max(1.0, steep_gamma(h1, tp))) +
           torsethaugen_system(w, h2, t_f + b1, 1.0);
  }
  // swell-dominated: the swell at Tp is primary, a wind sea at 6.6 H2^(1/3) secondary.
  const double eps_u = t_u > t_f ? std::clamp((tp - t_f) / (t_u - t_f), 0.0, 1.0) : 1.0;
  const double r_s = (1.0 - a20) * std::exp(-(eps_u / a2) * (eps_u / a2)) + a20;
  const double h1 = r_s * hs;
  const double h2 = std::sqrt(1.0 - r_s * r_s) * hs;
  const double gamma1 = std::max(1.0, steep_gamma(hs, t_f) * (1.0 + a3 * eps_u));
  return torsethaugen_system(w, h1, tp, gamma1) + torsethaugen_system(w, h2, a_f * std::cbrt(h2), 1.0);
}

double encounter_frequency(double w, double speed, double beta, double g) {
  return w - w * w * speed * std::cos(beta) / g;
}

double SpectrumTable::density_at(double w) const {
  if (omega.empty() || w < omega.front() || w > omega.back()) return 0.0;
  const auto it = std::upper_bound(omega.begin(), omega.end(), w);
  if (it == omega.end()) return density.back();
  const std::size_t i = static_cast<std::size_t>(it - omega.begin());
  if (i == 0) return density.front();
  const double f = (w - omega[i - 1]) / (omega[i] - omega[i - 1]);
  return density[i - 1] + f * (density[i] - density[i - 1]);
}

double SpectrumTable::zeroth_moment() const {
  double m0 = 0.0;
  for (std::size_t i = 1; i < omega.size(); ++i) m0 += 0.5 * (density[i] + density[i - 1]) * (omega[i] - omega[i - 1]);
  return m0;
}

std::vector<std::pair<double, double>> read_two_column_csv(const std::string& path, const std::string& what) {
  NumericTableRules rules;
  rules.min_columns = 2;
  rules.min_rows = 2;
  rules.what = what;
  const NumericTable table = read_numeric_table(path, rules);
  std::vector<std::pair<double, double>> rows;
  for (std::size_t r = 0; r < table.rows(); ++r) rows.emplace_back(table.at(r, 0), table.at(r, 1));
  return rows;
}

SpectrumTable load_spectrum_table(const std::string& path) {
  const auto rows = read_two_column_csv(path, "spectrum table");
  SpectrumTable t;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].first < 0.0 || rows[i].second < 0.0) {
      throw_config("spectrum table: " + path + ": row " + std::to_string(i + 1) + ": negative frequency or density");
    }
    if (i > 0 && !(rows[i].first > rows[i - 1].first)) {
      throw_config("spectrum table: " + path + ": row " + std::to_string(i + 1) + ": frequencies must increase");
    }
    t.omega.push_back(rows[i].first);
    t.density.push_back(rows[i].second);
  }
  return t;
}

double spreading_density(Spreading kind, double theta, double s) {
  switch (kind) {
    case Spreading::long_crested: return 0.0;
    case Spreading::cos_squared:
      if (std::fabs(theta) > 0.5 * pi) return 0.0;
      return 2.0 / pi * std::cos(theta) * std::cos(theta);
    case Spreading::cos_2s: {
      if (std::fabs(theta) > pi) return 0.0;
      // Gamma(s+1) / (2 sqrt(pi) Gamma(s+1/2)) cos^{2s}(theta/2)
      const double norm = std::exp(std::lgamma(s + 1.0) - std::lgamma(s + 0.5)) / (2.0 * std::sqrt(pi));
      return norm * std::pow(std::fabs(std::cos(0.5 * theta)), 2.0 * s);
    }
    case Spreading::cos_n: {
      if (std::fabs(theta) > 0.5 * pi) return 0.0;
      // Gamma(n/2+1) / (sqrt(pi) Gamma(n/2+1/2)) cos^n(theta)
      const double norm = std::exp(std::lgamma(0.5 * s + 1.0) - std::lgamma(0.5 * s + 0.5)) / std::sqrt(pi);
      return norm * std::pow(std::max(0.0, std::cos(theta)), s);
    }
  }
  return 0.0;
}

double spreading_first_moment(Spreading kind, double s) {
  switch (kind) {
    case Spreading::long_crested: return 1.0;
    case Spreading::cos_squared: return 8.0 / (3.0 * pi);
    case Spreading::cos_2s: return s / (s + 1.0);
    case Spreading::cos_n:
      return std::exp(2.0 * std::lgamma(0.5 * s + 1.0) - std::lgamma(0.5 * s + 0.5) - std::lgamma(0.5 * s + 1.5));
  }
  return 1.0;
}

SpreadingSampler::SpreadingSampler(Spreading kind, double s, int n) : kind_(kind) {
  if (kind == Spreading::long_crested) return;
  const double half = kind == Spreading::cos_2s ? pi : 0.5 * pi;
  theta_.resize(static_cast<std::size_t>(n) + 1);
  cdf_.resize(theta_.size());
  for (int i = 0; i <= n; ++i) theta_[static_cast<std::size_t>(i)] = -half + 2.0 * half * i / n;
  cdf_[0] = 0.0;
  for (std::size_t i = 1; i < theta_.size(); ++i) {
    cdf_[i] = cdf_[i - 1] + 0.5 * (spreading_density(kind, theta_[i], s) + spreading_density(kind, theta_[i - 1], s)) *
                                (theta_[i] - theta_[i - 1]);
  }
  const double total = cdf_.back();
  for (double& c : cdf_) c /= total;
}

double SpreadingSampler::offset(double u) const {
  if (kind_ == Spreading::long_crested) return 0.0;
  const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), u);
  if (it == cdf_.begin()) return theta_.front();
  if (it == cdf_.end()) return theta_.back();
  const std::size_t i = static_cast<std::size_t>(it - cdf_.begin());
  const double span = cdf_[i] - cdf_[i - 1];
  const double f = span > 0.0 ? (u - cdf_[i - 1]) / span : 0.5;
  return theta_[i - 1] + f * (theta_[i] - theta_[i - 1]);
}

}  // namespace marops::models::ocean
