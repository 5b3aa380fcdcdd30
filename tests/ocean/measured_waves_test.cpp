// The series -> harmonics path against synthetic records of known sines, and against the former O(N^2) transform.
#include "marops/models/ocean/measured_waves.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>

#include "marops/core/math/constants.hpp"

using namespace marops::models::ocean;

namespace {
using marops::math::pi;

// The decomposition as it was before the O(N log N) transform (the former fft.cpp's direct DFT for lengths that are not
// powers of two, same operations): the reference for the before/after bound below.
std::vector<WaveComponent> harmonics_before(const std::vector<double>& eta, double dt) {
  const std::size_t n = eta.size();
  std::vector<WaveComponent> out;
  const double d_omega = 2.0 * pi / (static_cast<double>(n) * dt);
  for (std::size_t k = 1; k < n / 2 + 1; ++k) {
    if (2 * k == n) continue;
    std::complex<double> sum = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const double angle = -2.0 * pi * static_cast<double>((k * j) % n) / static_cast<double>(n);
      sum += eta[j] * std::complex<double>(std::cos(angle), std::sin(angle));
    }
    WaveComponent c;
    c.omega = d_omega * static_cast<double>(k);
    c.amplitude = 2.0 * std::abs(sum) / static_cast<double>(n);
    c.phase = std::arg(sum);
    out.push_back(c);
  }
  return out;
}

double synthesis(const std::vector<WaveComponent>& h, double t) {
  double eta = 0.0;
  for (const auto& c : h) eta += c.amplitude * std::cos(c.omega * t + c.phase);
  return eta;
}

}  // namespace

// A measured record's synthesis (the sea the simulator replays) before and after the change of transform: the
// harmonics differ only by the transforms' round-off, ~N eps |x| per bin (~1e-12 m here), and the synthesis sums N/2
// of them weighted 2/N, so 1e-10 m (1e-10 of the record's ~1 m amplitude) bounds the difference with margin. Lengths: a
// 5-smooth one (Eigen's FFT) and a prime one (Bluestein), both handled by the O(N^2) loop before.
TEST(MeasuredWaves, SynthesisBeforeAndAfterTheFastTransformAgree) {
  for (std::size_t n : {3600u, 3607u}) {
    const double dt = 0.1;
    std::mt19937_64 rng(n);
    std::vector<double> eta(n, 0.05);
    for (int c = 0; c < 40; ++c) {
      const double w = 0.3 + 1.5 * static_cast<double>(rng() >> 11) * 0x1.0p-53;
      const double a = 0.05 * static_cast<double>(rng() >> 11) * 0x1.0p-53;
      const double p = 2.0 * pi * static_cast<double>(rng() >> 11) * 0x1.0p-53;
      for (std::size_t j = 0; j < n; ++j) eta[j] += a * std::cos(w * static_cast<double>(j) * dt + p);
    }
    const auto before = harmonics_before(eta, dt);
    const auto after = harmonics_from_series(eta, dt, 0.0, 1e9, n);
    ASSERT_EQ(after.size(), before.size());
    double worst = 0.0;
    for (std::size_t j = 0; j < n; j += 7) {
      const double t = static_cast<double>(j) * dt;
      worst = std::max(worst, std::fabs(synthesis(after, t) - synthesis(before, t)));
    }
    EXPECT_LT(worst, 1e-10) << "n " << n;
  }
}

TEST(MeasuredWaves, SyntheticSeriesOfKnownSinesIsRecovered) {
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
      EXPECT_NEAR(h[c].omega, bins[c] * dw, 1e-12);
      EXPECT_NEAR(h[c].amplitude, amps[c], 1e-9);
      EXPECT_NEAR(std::remainder(h[c].phase - phases[c], 2.0 * pi), 0.0, 1e-8);
    }
  }
}

TEST(MeasuredWaves, BandLimitsAndCountAreApplied) {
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
  EXPECT_NEAR(top[0].omega, 10 * dw, 1e-12);
}
