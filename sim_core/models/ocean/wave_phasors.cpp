#include "marops/models/ocean/wave_phasors.hpp"

#include <cmath>

namespace marops::models::ocean {

void WavePhasors::reserve(std::size_t n) {
  for (auto* v : {&omega_, &k_north_, &k_east_, &cos0_, &sin0_}) v->reserve(n);
}

void WavePhasors::anchor(const std::vector<WaveComponent>& comps, double t0, double north0, double east0) {
  const std::size_t n = comps.size();
  for (auto* v : {&omega_, &k_north_, &k_east_, &cos0_, &sin0_}) v->resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const WaveComponent& c = comps[i];
    omega_[i] = c.omega;
    k_north_[i] = c.k_north;
    k_east_[i] = c.k_east;
    // The same expression as the direct evaluation (Environment::elevation).
    const double theta = c.omega * t0 + c.k_north * north0 + c.k_east * east0 + c.phase;
    cos0_[i] = std::cos(theta);
    sin0_[i] = std::sin(theta);
  }
  omega_max_ = 0.0;
  k_max_ = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    omega_max_ = std::fmax(omega_max_, std::fabs(omega_[i]));
    k_max_ = std::fmax(k_max_, std::hypot(k_north_[i], k_east_[i]));
  }
  t0_ = t0;
  north0_ = north0;
  east0_ = east0;
  valid_ = true;
}

double WavePhasors::delta_bound(double t, double north, double east) const {
  return omega_max_ * std::fabs(t - t0_) + k_max_ * std::hypot(north - north0_, east - east0_);
}

void WavePhasors::evaluate(double t, double north, double east, double* c, double* s) const {
  const std::size_t n = omega_.size();
  const double dt = t - t0_, dn = north - north0_, de = east - east0_;
  // First pass: delta per component into c (scratch) and the largest |delta|; vectorisable.
  double largest = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = omega_[i] * dt + k_north_[i] * dn + k_east_[i] * de;
    c[i] = d;
    const double a = std::fabs(d);
    largest = a > largest ? a : largest;
  }
  if (largest <= max_delta) {
    // exp(i d) = cos d + i sin d by Horner in d^2: cos to d^14, sin to d^15 (remainders d^16/16!, d^17/17!).
    for (std::size_t i = 0; i < n; ++i) {
      const double d = c[i], d2 = d * d;
      const double cd =
          1.0 - d2 * (1.0 / 2 - d2 * (1.0 / 24 - d2 * (1.0 / 720 - d2 * (1.0 / 40320 - d2 * (1.0 / 3628800 -
                d2 * (1.0 / 479001600 - d2 * (1.0 / 87178291200.0)))))));
      const double sd =
          d * (1.0 - d2 * (1.0 / 6 - d2 * (1.0 / 120 - d2 * (1.0 / 5040 - d2 * (1.0 / 362880 - d2 * (1.0 / 39916800 -
                d2 * (1.0 / 6227020800.0 - d2 * (1.0 / 1307674368000.0))))))));
      c[i] = cos0_[i] * cd - sin0_[i] * sd;
      s[i] = sin0_[i] * cd + cos0_[i] * sd;
    }
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double d = c[i];
    const double cd = std::cos(d), sd = std::sin(d);
    c[i] = cos0_[i] * cd - sin0_[i] * sd;
    s[i] = sin0_[i] * cd + cos0_[i] * sd;
  }
}

}  // namespace marops::models::ocean
