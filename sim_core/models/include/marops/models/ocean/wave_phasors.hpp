#pragma once
// The phases of a set of wave components, theta_i = omega_i t + k_north,i n + k_east,i e + phase_i, evaluated as
// cos/sin without a sine per component per call (docs/models/ocean.md, "Evaluating the phases").
//
// anchor(t0, n0, e0) computes exp(i theta_i) exactly (one sincos per component). evaluate(t, n, e) then rotates each
// anchored phasor by exp(i delta_i), delta_i = omega_i (t - t0) + k_north,i (n - n0) + k_east,i (e - e0), with
// exp(i delta) from its Taylor series to delta^15 while every |delta_i| <= max_delta (truncation below
// 0.5^16 / 16! = 7.3e-19), and from std::cos/std::sin of delta otherwise. One anchor serves several macro steps (the
// vessel keeps it while omega dt + k dx stays below a quarter radian), and each cos/sin differs from the direct
// cos(theta) by a few units of rounding of theta itself (tests/ocean/wave_phasors_test.cpp).
// The anchor is a pure function of (t0, n0, e0) and the components: a restored run evaluates the same values.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "marops/models/ocean/environment.hpp"

namespace marops::models::ocean {

class WavePhasors {
 public:
  static constexpr double max_delta = 0.5;  // rad: above it for any component, the rotation uses std::cos/sin

  // Reserves room for n components (no allocation later for up to n).
  void reserve(std::size_t n);
  // Exact phasors of comps at (t0, north0, east0); the components' frequencies and wavenumbers are copied.
  void anchor(const std::vector<WaveComponent>& comps, double t0, double north0, double east0);
  // True when anchored at exactly these values for a set of this generation (no new anchor needed).
  bool anchored_at(double t0, double north0, double east0, std::uint64_t generation) const {
    return valid_ && generation == generation_ && t0 == t0_ && north0 == north0_ && east0 == east0_;
  }
  void set_generation(std::uint64_t generation) { generation_ = generation; }
  // cos(theta_i) and sin(theta_i) at (t, north, east) into c[i], s[i] for every anchored component.
  void evaluate(double t, double north, double east, double* c, double* s) const;
  std::size_t size() const { return omega_.size(); }
  // Upper bound of |delta_i| at (t, north, east) from the largest frequency and wavenumber of the anchored set.
  double delta_bound(double t, double north, double east) const;
  void invalidate() { valid_ = false; }

 private:
  std::vector<double> omega_, k_north_, k_east_, cos0_, sin0_;
  double t0_ = 0.0, north0_ = 0.0, east0_ = 0.0;
  double omega_max_ = 0.0, k_max_ = 0.0;
  std::uint64_t generation_ = 0;
  bool valid_ = false;
};

}  // namespace marops::models::ocean
