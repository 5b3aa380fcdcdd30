#pragma once
// A measured wave-elevation record as a sum of harmonics (wave_spectrum 5, docs/models/ocean.md), at initialize only.
#include <cstddef>
#include <vector>

#include "marops/models/ocean/environment.hpp"

namespace marops::models::ocean {

// Decomposes an evenly sampled record (step dt_s, N samples) into harmonics by its DFT X_k (marops/core/math/dft.hpp,
// O(N log N) for every N): wave components with omega_k = 2 pi k / (N dt), amplitude 2 |X_k| / N and phase arg X_k,
// so that eta(t) = sum a cos(omega t + phase), t = 0 at the first sample; their direction and wavenumbers are left 0
// (the environment places the record: Environment::build_components). The mean (k = 0) and the Nyquist bin are
// dropped; only bins with omega in [omega_min, omega_max] are kept, and of those the max_count largest (ties by
// frequency), sorted by frequency.
std::vector<WaveComponent> harmonics_from_series(const std::vector<double>& elevation_m, double dt_s,
                                                 double omega_min, double omega_max, std::size_t max_count);

}  // namespace marops::models::ocean
