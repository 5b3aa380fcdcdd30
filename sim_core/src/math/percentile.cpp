#include "marops/core/math/percentile.hpp"

#include <algorithm>
#include <string>

#include "marops/core/error.hpp"

namespace marops::math {

double percentile_of_sorted(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) throw_usage("percentile of an empty sample");
  if (!(p >= 0.0 && p <= 1.0)) throw_usage("percentile fraction " + std::to_string(p) + " is outside [0, 1]");
  const double h = p * double(sorted.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(h);
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - double(lo)) * (sorted[hi] - sorted[lo]);
}

double percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  return percentile_of_sorted(values, p);
}

}  // namespace marops::math
