#pragma once
// Angle helpers of the DP chain (radians).
#include <cmath>

namespace marops::models {

// Wraps an angle to [-pi, pi).
inline double wrap_to_pi(double angle_rad) {
  constexpr double pi = 3.14159265358979323846;
  constexpr double two_pi = 2.0 * pi;
  double a = std::fmod(angle_rad + pi, two_pi);
  if (a < 0.0) a += two_pi;
  return a - pi;
}

}  // namespace marops::models
