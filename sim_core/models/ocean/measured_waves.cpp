#include "marops/models/ocean/measured_waves.hpp"

#include <algorithm>
#include <cmath>

#include "marops/core/math/constants.hpp"
#include "marops/core/math/dft.hpp"

namespace marops::models::ocean {

using math::pi;

std::vector<HarmonicComponent> harmonics_from_series(const std::vector<double>& eta, double dt, double omega_min,
                                                     double omega_max, std::size_t max_count) {
  const std::size_t n = eta.size();
  const auto spectrum = math::real_dft(eta);
  std::vector<HarmonicComponent> all;
  const double d_omega = 2.0 * pi / (static_cast<double>(n) * dt);
  for (std::size_t k = 1; k < spectrum.size(); ++k) {
    if (2 * k == n) continue;  // Nyquist bin: its phase is not recoverable
    const double w = d_omega * static_cast<double>(k);
    if (w < omega_min || w > omega_max) continue;
    HarmonicComponent c;
    c.omega_rad_s = w;
    c.amplitude_m = 2.0 * std::abs(spectrum[k]) / static_cast<double>(n);
    c.phase_rad = std::arg(spectrum[k]);
    all.push_back(c);
  }
  if (all.size() > max_count) {
    std::stable_sort(all.begin(), all.end(), [](const HarmonicComponent& a, const HarmonicComponent& b) {
      return a.amplitude_m > b.amplitude_m;
    });
    all.resize(max_count);
    std::sort(all.begin(), all.end(),
              [](const HarmonicComponent& a, const HarmonicComponent& b) { return a.omega_rad_s < b.omega_rad_s; });
  }
  return all;
}

}  // namespace marops::models::ocean
