#pragma once
// Sample percentiles, one definition for every statistic the simulator reports (pacer lateness, the console's round
// trips, sweep statistics).
//
// Definition: linear interpolation between the closest ranks, type 7 of Hyndman and Fan (1996), the default of R and
// NumPy. For the n values sorted ascending, x[0] <= ... <= x[n-1], and a fraction p in [0, 1]:
//   h = p (n - 1),  i = floor(h),  Q(p) = x[i] + (h - i) (x[min(i + 1, n - 1)] - x[i]).
// So Q(0) is the minimum, Q(1) the maximum, Q(0.5) the median (the mean of the two middle values when n is even).
#include <cstddef>
#include <vector>

namespace marops::math {

// Q(p) of values already sorted ascending. Throws marops::Error (usage) when sorted is empty or p is outside [0, 1].
double percentile_of_sorted(const std::vector<double>& sorted, double p);

// Q(p) of values in any order (sorts its copy).
double percentile(std::vector<double> values, double p);

}  // namespace marops::math
