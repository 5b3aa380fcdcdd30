#pragma once
// Uniform random numbers that are the same on every platform (std::uniform_real_distribution is not specified bit
// for bit): the top 53 bits of one 64-bit draw.
#include <random>

namespace marops::math {

// Uniform in [0, 1) from one draw of rng.
inline double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace marops::math
