#include "marops/models/ocean/measured_waves.hpp"

#include <algorithm>
#include <cmath>

#include "marops/core/math/constants.hpp"
#include "marops/core/math/dft.hpp"

namespace marops::models::ocean {

using math::pi;

std::vector<WaveComponent> harmonics_from_series(const std::vector<double>& eta, double dt, double omega_min,
                                                 double omega_max, std::size_t max_count) {
  const std::size_t n = eta.size();
  const auto spectrum = math::real_dft(eta);
  std::vector<WaveComponent> all;
  const double d_omega = 2.0 * pi / (static_cast<double>(n) * dt);
  for (std::size_t k = 1; k < spectrum.size(); ++k) {
    if (2 * k == n) continue;  // Nyquist bin: its phase is not recoverable
    const double w = d_omega * static_cast<double>(k);
    if (w < omega_min || w > omega_max) continue;
    WaveComponent c;
    c.omega = w;
    c.amplitude = 2.0 * std::abs(spectrum[k]) / static_cast<double>(n);
    c.phase = std::arg(spectrum[k]);
    all.push_back(c);
  }
  if (all.size() > max_count) {
    std::stable_sort(all.begin(), all.end(), [](const WaveComponent& a, const WaveComponent& b) {
      return a.amplitude > b.amplitude;
    });
    all.resize(max_count);
    std::sort(all.begin(), all.end(),
              [](const WaveComponent& a, const WaveComponent& b) { return a.omega < b.omega; });
  }
  return all;
}

}  // namespace marops::models::ocean
