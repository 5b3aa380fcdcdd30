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
  }
  return 0.0;
}

SpreadingSampler::SpreadingSampler(Spreading kind, double s, int n) : kind_(kind) {
  if (kind == Spreading::long_crested) return;
  const double half = kind == Spreading::cos_squared ? 0.5 * pi : pi;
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
