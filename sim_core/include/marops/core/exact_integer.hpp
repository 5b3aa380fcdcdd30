#pragma once
// Integers carried in doubles (JSON numbers, XML attributes, telemetry). A double holds every integer up to 2^53 in
// magnitude exactly; casting a double outside an integer type's range (or NaN, or infinity) to it is undefined
// behaviour in C++, so every such conversion of outside input goes through here.
#include <cmath>
#include <cstdint>
#include <limits>

namespace marops {

inline constexpr double max_exact_integer = 9007199254740992.0;  // 2^53

// True for a finite whole number a double represents exactly (|v| <= 2^53).
inline bool is_exact_integer(double v) { return std::isfinite(v) && v == std::floor(v) && std::fabs(v) <= max_exact_integer; }

// Rounds to the nearest integer, saturating at the int64 range; NaN gives 0. Defined for every double.
inline std::int64_t saturating_int64(double v) {
  constexpr double two_to_63 = 9223372036854775808.0;
  if (std::isnan(v)) return 0;
  const double r = std::round(v);
  if (r >= two_to_63) return std::numeric_limits<std::int64_t>::max();
  if (r < -two_to_63) return std::numeric_limits<std::int64_t>::min();
  return static_cast<std::int64_t>(r);
}

}  // namespace marops
