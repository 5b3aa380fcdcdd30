#include "marops/models/ocean/fft.hpp"

#include <algorithm>
#include <cmath>

namespace marops::models::ocean {

namespace {
constexpr double pi = 3.14159265358979323846;

bool is_power_of_two(std::size_t n) { return n != 0 && (n & (n - 1)) == 0; }

// In-place iterative radix-2 Cooley-Tukey (decimation in time), forward transform.
void fft_radix2(std::vector<std::complex<double>>& a) {
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {  // bit-reversal permutation
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const double angle = -2.0 * pi / static_cast<double>(len);
    for (std::size_t start = 0; start < n; start += len) {
      for (std::size_t k = 0; k < len / 2; ++k) {
        // Twiddle computed directly (not by recurrence) to keep round-off at the level of one sin/cos.
        const std::complex<double> w(std::cos(angle * static_cast<double>(k)), std::sin(angle * static_cast<double>(k)));
        const std::complex<double> u = a[start + k];
        const std::complex<double> v = a[start + k + len / 2] * w;
        a[start + k] = u + v;
        a[start + k + len / 2] = u - v;
      }
    }
  }
}
}  // namespace

std::vector<std::complex<double>> real_dft(const std::vector<double>& x) {
  const std::size_t n = x.size();
  std::vector<std::complex<double>> out(n / 2 + 1);
  if (n == 0) return out;
  if (is_power_of_two(n)) {
    std::vector<std::complex<double>> a(x.begin(), x.end());
    fft_radix2(a);
    std::copy(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(out.size()), out.begin());
    return out;
  }
  for (std::size_t k = 0; k < out.size(); ++k) {
    std::complex<double> sum = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      // Reduce k j modulo n before converting, so the angle stays accurate for long records.
      const double angle = -2.0 * pi * static_cast<double>((k * j) % n) / static_cast<double>(n);
      sum += x[j] * std::complex<double>(std::cos(angle), std::sin(angle));
    }
    out[k] = sum;
  }
  return out;
}

std::vector<HarmonicComponent> harmonics_from_series(const std::vector<double>& eta, double dt, double omega_min,
                                                     double omega_max, std::size_t max_count) {
  const std::size_t n = eta.size();
  const auto spectrum = real_dft(eta);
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
