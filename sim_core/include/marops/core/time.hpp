#pragma once
// Simulation time: an integer count of nanoseconds. A step of 0.01 s is exactly 10'000'000 ns, so events fire on exact
// steps and 10^7 steps accumulate no rounding. Convert to double seconds only at the edges (CVODE, JSON, CSV).
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace marops {

using time_ns = std::int64_t;

inline constexpr time_ns ns_per_second = 1'000'000'000;

inline constexpr double to_seconds(time_ns t) { return static_cast<double>(t) * 1e-9; }

// The largest magnitude of a time in seconds that time_ns holds (2^63 ns is about 9.22e9 s, 292 years), rounded down.
inline constexpr double max_seconds = 9.2e9;

// Rounds to the nearest nanosecond; throws std::invalid_argument for non-finite or out-of-range input.
inline time_ns from_seconds(double seconds) {
  if (!std::isfinite(seconds) || std::fabs(seconds) > max_seconds) {
    throw std::invalid_argument("time in seconds is not finite or out of range");
  }
  return static_cast<time_ns>(std::llround(seconds * 1e9));
}

}  // namespace marops
