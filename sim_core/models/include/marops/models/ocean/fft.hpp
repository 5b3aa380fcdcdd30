#pragma once
// A small discrete Fourier transform for the measured-wave path (no dependency): an iterative radix-2 FFT when the
// length is a power of two, otherwise a direct O(n^2) DFT (used at initialize only).
//   X_k = sum_{n=0}^{N-1} x_n exp(-i 2 pi k n / N),  k = 0 .. N/2
#include <complex>
#include <vector>

namespace marops::models::ocean {

// The one-sided spectrum X_0 .. X_{N/2} of a real sequence.
std::vector<std::complex<double>> real_dft(const std::vector<double>& x);

// One harmonic component of a wave-elevation record: eta(t) = sum a cos(omega t + phase), t = 0 at the first sample.
struct HarmonicComponent {
  double omega_rad_s = 0.0;
  double amplitude_m = 0.0;
  double phase_rad = 0.0;
};

// Decomposes an evenly sampled record (step dt_s) into harmonics: a_k = 2 |X_k| / N, phase = arg X_k,
// omega_k = 2 pi k / (N dt). The mean (k = 0) and the Nyquist bin are dropped; only bins with omega in
// [omega_min, omega_max] are kept, and of those the max_count largest (ties by frequency), sorted by frequency.
std::vector<HarmonicComponent> harmonics_from_series(const std::vector<double>& elevation_m, double dt_s,
                                                     double omega_min, double omega_max, std::size_t max_count);

}  // namespace marops::models::ocean
