#pragma once
// Angle wraps (radians). Each is std::fmod followed by a correction, in this order, so that results are reproducible
// bit for bit wherever they are used.
#include <cmath>

#include "marops/core/math/constants.hpp"

namespace marops::math {

// std::fmod(angle, 2 pi), plus 2 pi when negative: [0, 2 pi] in floating point. A negative angle closer to a multiple
// of 2 pi than half an ulp of 2 pi (|remainder| < 4.4e-16 rad) comes back as exactly 2 pi, because the sum rounds.
// Use it where 2 pi and 0 are handled alike (a periodic table); use wrap_to_two_pi for a result strictly below 2 pi.
inline double wrap_to_two_pi_closed(double angle_rad) {
  double a = std::fmod(angle_rad, two_pi);
  if (a < 0.0) a += two_pi;
  return a;
}

// Wraps an angle to [0, 2 pi): wrap_to_two_pi_closed, with exactly 2 pi mapped to 0.
inline double wrap_to_two_pi(double angle_rad) {
  double a = wrap_to_two_pi_closed(angle_rad);
  if (a >= two_pi) a = 0.0;
  return a;
}

// Wraps an angle to [-pi, pi): wrap_to_two_pi_closed(angle + pi) - pi. As with the closed wrap, an angle a hair below
// an odd multiple of pi can come back as +pi.
inline double wrap_to_pi(double angle_rad) { return wrap_to_two_pi_closed(angle_rad + pi) - pi; }

}  // namespace marops::math
