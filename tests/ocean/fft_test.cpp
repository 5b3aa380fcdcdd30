// The DFT/FFT and the series -> harmonics path against synthetic records of known sines.
#include "marops/models/ocean/fft.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace marops::models::ocean;

namespace {
constexpr double pi = 3.14159265358979323846;

std::vector<std::complex<double>> naive_dft(const std::vector<double>& x) {
  const std::size_t n = x.size();
  std::vector<std::complex<double>> out(n / 2 + 1);
  for (std::size_t k = 0; k < out.size(); ++k) {
    for (std::size_t j = 0; j < n; ++j) {
      const double a = -2.0 * pi * static_cast<double>(k) * static_cast<double>(j) / static_cast<double>(n);
      out[k] += x[j] * std::complex<double>(std::cos(a), std::sin(a));
    }
  }
  return out;
}
}  // namespace

TEST(Fft, Radix2AndDirectAgreeWithTheDefinition) {
  // Round-off of an n-point transform of O(1) data is about n eps log n: 1e-9 is far above it for n <= 1024.
  std::mt19937_64 rng(7);
  for (std::size_t n : {8u, 256u, 1024u, 1000u, 37u}) {
    std::vector<double> x(n);
    for (auto& v : x) v = static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5;
    const auto a = real_dft(x);
    const auto b = naive_dft(x);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_LT(std::abs(a[k] - b[k]), 1e-9) << "n " << n << " k " << k;
  }
}

TEST(Fft, SyntheticSeriesOfKnownSinesIsRecovered) {
  // Sines on exact bins (omega = 2 pi m / (N dt)) are recovered to round-off: amplitude, phase and frequency.
  for (std::size_t n : {2048u, 1500u}) {
    const double dt = 0.5;
    const double dw = 2.0 * pi / (n * dt);
    const int bins[3] = {40, 77, 130};
    const double amps[3] = {0.8, 0.3, 0.05}, phases[3] = {0.4, -2.0, 2.9};
    std::vector<double> eta(n, 0.1);  // a mean level, which is dropped
    for (std::size_t j = 0; j < n; ++j) {
      for (int c = 0; c < 3; ++c) eta[j] += amps[c] * std::cos(bins[c] * dw * (j * dt) + phases[c]);
    }
    const auto h = harmonics_from_series(eta, dt, 0.0, 100.0, 3);
    ASSERT_EQ(h.size(), 3u);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(h[c].omega_rad_s, bins[c] * dw, 1e-12);
      EXPECT_NEAR(h[c].amplitude_m, amps[c], 1e-9);
      EXPECT_NEAR(std::remainder(h[c].phase_rad - phases[c], 2.0 * pi), 0.0, 1e-8);
    }
  }
}

TEST(Fft, BandLimitsAndCountAreApplied) {
  const std::size_t n = 512;
  const double dt = 1.0, dw = 2.0 * pi / n;
  std::vector<double> eta(n);
  for (std::size_t j = 0; j < n; ++j) eta[j] = std::cos(10 * dw * j) + 0.5 * std::cos(100 * dw * j);
  const auto all = harmonics_from_series(eta, dt, 0.0, 10.0, 1000);
  EXPECT_EQ(all.size(), n / 2 - 1);  // every bin but the mean and Nyquist
  const auto low = harmonics_from_series(eta, dt, 0.0, 50 * dw, 1000);
  EXPECT_EQ(low.size(), 50u);
  const auto top = harmonics_from_series(eta, dt, 0.0, 10.0, 1);
  ASSERT_EQ(top.size(), 1u);
  EXPECT_NEAR(top[0].omega_rad_s, 10 * dw, 1e-12);
}
