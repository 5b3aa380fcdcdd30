#pragma once
// The statistics of one recorded variable over a sweep's statistics window (docs/campaigns.md, "Statistics"): the
// seven columns of every sweep (mean, std, min, p25, median, p75, max), and for an entry given as an object its
// quantiles, the zero up-crossing rate, the significant value, the most probable maximum and, per limit, the fraction
// of time above it and its up-crossing rate. Also the mean and confidence interval of a column over replications.
#include <cstddef>
#include <string>
#include <vector>

#include "sweep_file.hpp"

namespace marops::app {

// The column suffixes of one variable under spec, in the order statistics_of writes them ("mean", ..., "p99", "mpm").
std::vector<std::string> statistic_columns(const StatisticSpec& spec);

// The values of those columns for the samples x[0..n-1] taken every dt seconds (n >= 1). A value that is not defined
// (a rate with one sample, the most probable maximum with fewer than one up-crossing over the duration) is NaN.
std::vector<double> statistics_of(std::vector<double> x, double dt, const StatisticSpec& spec);

// Up-crossings of level: the indices i >= 1 with x[i-1] < level <= x[i].
std::size_t up_crossings(const std::vector<double>& x, double level);

// The most probable maximum of a narrow-band Gaussian process of mean m and standard deviation sigma over N cycles
// (Rayleigh-distributed peaks): m + sigma sqrt(2 ln N); NaN for N < 1.
double most_probable_maximum(double mean, double sigma, double cycles);

struct SeedSummary {
  double mean = 0, half_width = 0;  // NaN when no replication gave a value, the half width NaN with fewer than two
  std::size_t count = 0;
};
// The mean of the finite values and the half width of its Student t interval at the confidence level:
// t(confidence, n - 1) s / sqrt(n), s the sample standard deviation (n - 1 in the denominator).
SeedSummary seed_summary(const std::vector<double>& values, double confidence);

}  // namespace marops::app
