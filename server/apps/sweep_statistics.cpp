#include "sweep_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "marops/core/math/distributions.hpp"
#include "marops/core/math/percentile.hpp"

namespace marops::app {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}

std::vector<std::string> statistic_columns(const StatisticSpec& spec) {
  std::vector<std::string> c = {"mean", "std", "min", "p25", "median", "p75", "max"};
  if (!spec.extended) return c;
  for (const auto& q : spec.quantile_labels) c.push_back(q);
  for (const char* k : {"up_rate", "significant", "mpm"}) c.push_back(k);
  for (const auto& l : spec.limit_labels) {
    c.push_back("exceed_" + l);
    c.push_back("up_rate_" + l);
  }
  return c;
}

std::size_t up_crossings(const std::vector<double>& x, double level) {
  std::size_t n = 0;
  for (std::size_t i = 1; i < x.size(); ++i) n += (x[i - 1] < level && level <= x[i]) ? 1 : 0;
  return n;
}

double most_probable_maximum(double mean, double sigma, double cycles) {
  if (!(cycles >= 1.0)) return nan;
  return mean + sigma * std::sqrt(2.0 * std::log(cycles));
}

std::vector<double> statistics_of(std::vector<double> v, double dt, const StatisticSpec& spec) {
  // The seven columns keep the exact operations the sweep has always used (their output is pinned byte for byte).
  double sum = 0;
  for (double x : v) sum += x;
  const double mean = sum / double(v.size());
  double var = 0;
  for (double x : v) var += (x - mean) * (x - mean);
  const double stddev = std::sqrt(var / double(v.size()));
  std::vector<double> out = {mean, stddev};
  if (!spec.extended) {
    std::sort(v.begin(), v.end());
    out.push_back(v.front());
    for (double p : {0.25, 0.5, 0.75}) out.push_back(math::percentile_of_sorted(v, p));
    out.push_back(v.back());
    return out;
  }
  const double window = double(v.size() - 1) * dt;  // the time the samples span
  const auto rate = [&](std::size_t crossings) { return window > 0 ? double(crossings) / window : nan; };
  const double up_rate = rate(up_crossings(v, mean));
  // Over the window N is the number of zero up-crossings itself; over another duration, the rate times it.
  const double cycles = spec.duration_s ? up_rate * *spec.duration_s : double(up_crossings(v, mean));
  std::vector<double> limit_columns;
  for (double limit : spec.limits) {
    std::size_t above = 0;
    for (double x : v) above += x > limit ? 1 : 0;
    limit_columns.push_back(double(above) / double(v.size()));
    limit_columns.push_back(rate(up_crossings(v, limit)));
  }
  std::sort(v.begin(), v.end());
  out.push_back(v.front());
  for (double p : {0.25, 0.5, 0.75}) out.push_back(math::percentile_of_sorted(v, p));
  out.push_back(v.back());
  for (double q : spec.quantiles) out.push_back(math::percentile_of_sorted(v, q));
  out.push_back(up_rate);
  out.push_back(mean + 2.0 * stddev);
  out.push_back(most_probable_maximum(mean, stddev, cycles));
  out.insert(out.end(), limit_columns.begin(), limit_columns.end());
  return out;
}

SeedSummary seed_summary(const std::vector<double>& values, double confidence) {
  SeedSummary s;
  double sum = 0;
  for (double x : values) {
    if (std::isfinite(x)) {
      sum += x;
      ++s.count;
    }
  }
  if (s.count == 0) return {nan, nan, 0};
  s.mean = sum / double(s.count);
  if (s.count < 2) {
    s.half_width = nan;
    return s;
  }
  double var = 0;
  for (double x : values) {
    if (std::isfinite(x)) var += (x - s.mean) * (x - s.mean);
  }
  const double sd = std::sqrt(var / double(s.count - 1));
  s.half_width = math::student_t_two_sided_quantile(confidence, s.count - 1) * sd / std::sqrt(double(s.count));
  return s;
}

}  // namespace marops::app
