// The wave field, current and wind of ocean::Environment: variance, peak, seeds, measured series, ramps.
#include "marops/models/ocean/environment.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "marops/core/math/dft.hpp"
#include "marops/models/ocean/measured_waves.hpp"
#include "marops/core/math/constants.hpp"

using namespace marops::models::ocean;

namespace {
using marops::math::pi;

Environment make(std::uint64_t seed, const EnvironmentTarget& target, EnvironmentSettings s = {}) {
  Environment env;
  env.configure(s, seed);
  env.start(0.0, target);
  return env;
}

EnvironmentTarget jonswap(double hs, double tp, double dir = 0.0) {
  EnvironmentTarget t;
  t.waves[0].kind = WaveKind::jonswap;
  t.waves[0].hs_m = hs;
  t.waves[0].tp_s = tp;
  t.waves[0].direction_rad = dir;
  return t;
}

std::vector<double> record(const Environment& env, double dt, std::size_t n, double north = 0.0, double east = 0.0) {
  std::vector<double> eta(n);
  for (std::size_t i = 0; i < n; ++i) eta[i] = env.elevation(i * dt, north, east);
  return eta;
}

double variance(const std::vector<double>& x) {
  double m = 0.0, v = 0.0;
  for (double e : x) m += e / x.size();
  for (double e : x) v += (e - m) * (e - m) / x.size();
  return v;
}
}  // namespace

TEST(Waves, ElevationVarianceIsHsSquaredOver16) {
  // Each component carries its bin's energy, so sum a^2/2 equals the integral of S over [0.2, 3] rad/s, which is
  // Hs^2/16 to the JONSWAP normalization (~1 %) and the cut tail (0.2 %). A 6-hour record at 0.5 s averages the
  // cross terms between components down to ~1 %. Tolerance 5 % (the requirement), checked for several seeds.
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto env = make(seed, jonswap(2.5, 9.0, 0.3));
    const auto eta = record(env, 0.5, 43200, 120.0, -40.0);
    EXPECT_NEAR(variance(eta) / (2.5 * 2.5 / 16.0), 1.0, 0.05) << "seed " << seed;
    double sum = 0.0;
    for (const auto& c : env.components(0)) sum += 0.5 * c.amplitude * c.amplitude;
    EXPECT_NEAR(sum / (2.5 * 2.5 / 16.0), 1.0, 0.02);
  }
}

TEST(Waves, SpectralPeakAtTp) {
  // Welch estimate (16 segments of 1024 s) of the elevation, smoothed over +-0.05 rad/s: its maximum lies within
  // 5 % of 2 pi / Tp (the component grid is 0.028 rad/s wide, 4.5 % of the peak frequency).
  const double tp = 10.0, dt = 0.5;
  const auto env = make(11, jonswap(2.0, tp));
  const std::size_t seg = 2048, nseg = 16;
  const auto eta = record(env, dt, seg * nseg);
  std::vector<double> power(seg / 2 + 1, 0.0);
  for (std::size_t s = 0; s < nseg; ++s) {
    std::vector<double> x(eta.begin() + s * seg, eta.begin() + (s + 1) * seg);
    for (std::size_t i = 0; i < seg; ++i) x[i] *= 0.5 - 0.5 * std::cos(2.0 * pi * i / seg);  // Hann
    const auto X = marops::math::real_dft(x);
    for (std::size_t k = 0; k < X.size(); ++k) power[k] += std::norm(X[k]);
  }
  const double dw = 2.0 * pi / (seg * dt);
  const int half = static_cast<int>(0.05 / dw);
  double best = 0.0, best_w = 0.0;
  for (int k = half; k + half < static_cast<int>(power.size()); ++k) {
    double p = 0.0;
    for (int j = -half; j <= half; ++j) p += power[static_cast<std::size_t>(k + j)];
    if (p > best) best = p, best_w = k * dw;
  }
  EXPECT_NEAR(best_w / (2.0 * pi / tp), 1.0, 0.05);
}

TEST(Waves, SameSeedSameSeaOtherSeedOtherSea) {
  const auto a = record(make(42, jonswap(1.5, 8.0)), 0.3, 2000);
  const auto b = record(make(42, jonswap(1.5, 8.0)), 0.3, 2000);
  const auto c = record(make(43, jonswap(1.5, 8.0)), 0.3, 2000);
  EXPECT_EQ(a, b);  // bit-identical
  double diff = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) diff += (a[i] - c[i]) * (a[i] - c[i]);
  EXPECT_GT(diff / a.size(), 0.1 * variance(a));
}

TEST(Waves, DirectionConventionComingFrom) {
  // A regular wave coming from the north (0 rad) travels south: the crest seen at the origin at t = 0 is found a
  // quarter period later a quarter wavelength to the south.
  EnvironmentTarget t;
  t.waves[0].kind = WaveKind::regular;
  t.waves[0].hs_m = 2.0;
  t.waves[0].tp_s = 8.0;
  t.waves[0].direction_rad = 0.0;
  const auto env = make(1, t);
  const double k = std::pow(2.0 * pi / 8.0, 2) / 9.81;
  const double quarter_wavelength = 0.25 * 2.0 * pi / k;
  EXPECT_NEAR(env.elevation(0.0, 0.0, 0.0), 1.0, 1e-12);
  EXPECT_NEAR(env.elevation(2.0, -quarter_wavelength, 0.0), 1.0, 1e-9);
  EXPECT_NEAR(env.elevation(2.0, quarter_wavelength, 0.0), -1.0, 1e-9);
}

TEST(Waves, SpreadingKeepsTheVarianceAndSpreadsDirections) {
  EnvironmentSettings s;
  s.waves[0].spreading = Spreading::cos_2s;
  s.waves[0].spreading_s = 4.0;
  const auto env = make(5, jonswap(2.0, 9.0, 1.0), s);
  double sum = 0.0, spread = 0.0;
  for (const auto& c : env.components(0)) {
    sum += 0.5 * c.amplitude * c.amplitude;
    spread = std::max(spread, std::fabs(c.direction - 1.0));
  }
  EXPECT_NEAR(sum / 0.25, 1.0, 0.02);
  EXPECT_GT(spread, 0.3);
}

TEST(Waves, MeasuredSeriesIsReproducedAtTheOrigin) {
  // A record built from bin-exact sines, decomposed and replayed: the elevation at the origin equals the record.
  const std::size_t n = 1024;
  const double dt = 0.5, dw = 2.0 * pi / (n * dt);
  std::vector<double> eta(n);
  for (std::size_t j = 0; j < n; ++j) eta[j] = 0.7 * std::cos(60 * dw * j * dt + 1.0) + 0.2 * std::cos(95 * dw * j * dt - 0.5);
  EnvironmentSettings s;
  s.measured = harmonics_from_series(eta, dt, 0.2, 3.0, 100);
  EnvironmentTarget t;
  t.waves[0].kind = WaveKind::measured;
  t.waves[0].direction_rad = 2.0;
  const auto env = make(1, t, s);
  for (std::size_t j = 0; j < n; j += 37) EXPECT_NEAR(env.elevation(j * dt, 0.0, 0.0), eta[j], 1e-9);
}

TEST(Waves, CustomTableIsScaledToHs) {
  EnvironmentSettings s;
  for (int i = 0; i <= 40; ++i) {
    s.waves[0].custom_table.omega.push_back(0.3 + 0.02 * i);
    s.waves[0].custom_table.density.push_back(std::sin(pi * i / 40.0));
  }
  EnvironmentTarget t;
  t.waves[0].kind = WaveKind::custom_table;
  t.waves[0].hs_m = 1.2;
  const auto env = make(3, t, s);
  double sum = 0.0;
  for (const auto& c : env.components(0)) sum += 0.5 * c.amplitude * c.amplitude;
  EXPECT_NEAR(sum, 1.2 * 1.2 / 16.0, 0.01 * 1.2 * 1.2 / 16.0);  // Simpson vs trapezoid on the table: < 1 %
}

TEST(Ramp, HsChangeBlendsAmplitudesWithoutAJump) {
  EnvironmentSettings s;
  s.ramp_time_s = 10.0;
  Environment env = make(9, jonswap(1.0, 9.0), s);
  const double before = env.elevation(50.0, 0.0, 0.0);
  env.update(50.0, jonswap(3.0, 9.0));
  WaveBlend blends[max_wave_systems];
  ASSERT_EQ(env.wave_blends(55.0, blends), 1);
  EXPECT_TRUE(blends[0].coherent);
  EXPECT_DOUBLE_EQ(env.elevation(50.0, 0.0, 0.0), before);  // s = 0 at the change: no jump
  // After the ramp the sea is exactly the Hs = 3 sea: three times the Hs = 1 elevation (same phases).
  const Environment ref = make(9, jonswap(1.0, 9.0), s);
  env.update(61.0, jonswap(3.0, 9.0));
  EXPECT_NEAR(env.elevation(70.0, 5.0, 5.0), 3.0 * ref.elevation(70.0, 5.0, 5.0), 1e-9);
}

TEST(Ramp, DirectionChangeCrossFadesAndLaterChangesWait) {
  EnvironmentSettings s;
  s.ramp_time_s = 10.0;
  Environment env = make(9, jonswap(2.0, 9.0, 0.0), s);
  const double before = env.elevation(20.0, 30.0, 0.0);
  env.update(20.0, jonswap(2.0, 9.0, 1.0));
  WaveBlend blends[max_wave_systems];
  ASSERT_EQ(env.wave_blends(25.0, blends), 1);
  EXPECT_FALSE(blends[0].coherent);
  EXPECT_NEAR(env.elevation(20.0, 30.0, 0.0), before, 1e-12);
  const double w0 = blends[0].w_target, w1 = blends[0].w_origin;
  EXPECT_NEAR(w0 * w0 + w1 * w1, 1.0, 1e-12);  // energy-preserving cross-fade
  // A second change during the ramp waits: the target stays at 1.0 rad until the first ramp is over.
  env.update(25.0, jonswap(2.0, 9.0, 2.0));
  EXPECT_DOUBLE_EQ(env.target().waves[0].direction_rad, 1.0);
  env.update(30.5, jonswap(2.0, 9.0, 2.0));
  EXPECT_DOUBLE_EQ(env.target().waves[0].direction_rad, 2.0);
}

TEST(Ramp, CurrentRampsSmoothlyToTheNewVector) {
  EnvironmentSettings s;
  s.ramp_time_s = 10.0;
  EnvironmentTarget t;
  t.current_speed = 0.5;
  t.current_direction_rad = 0.0;  // from the north: the water moves south
  Environment env = make(1, t, s);
  double vn, ve, an, ae;
  env.current_ned(0.0, vn, ve, an, ae);
  EXPECT_NEAR(vn, -0.5, 1e-12);
  t.current_direction_rad = 0.5 * pi;  // from the east: moves west
  env.update(100.0, t);
  env.current_ned(100.0, vn, ve, an, ae);
  EXPECT_NEAR(vn, -0.5, 1e-12);
  EXPECT_NEAR(an, 0.0, 1e-12);
  env.current_ned(105.0, vn, ve, an, ae);
  EXPECT_NEAR(vn, -0.25, 1e-12);
  EXPECT_NEAR(ve, -0.25, 1e-12);
  EXPECT_NEAR(an, 0.5 * 6.0 * 0.25 / 10.0, 1e-12);  // smoothstep rate 6 tau (1 - tau) / T times the change
  env.current_ned(111.0, vn, ve, an, ae);
  EXPECT_NEAR(vn, 0.0, 1e-12);
  EXPECT_NEAR(ve, -0.5, 1e-12);
}

TEST(Wind, GustVarianceMatchesTheSpectrum) {
  // Harris gusts at 10 m/s: the speed variance over a long record equals the sum of b^2/2 (within 10 %: 50
  // components over 0.001-0.5 Hz, record of 20 h sees every component for many periods).
  EnvironmentSettings s;
  s.gust = GustSpectrum::harris;
  EnvironmentTarget t;
  t.wind_speed = 10.0;
  t.wind_direction_rad = 0.7;
  Environment env = make(4, t, s);
  std::vector<double> amplitude(50);
  env.build_gust(10.0, amplitude);
  double expected = 0.0;
  for (double b : amplitude) expected += 0.5 * b * b;
  std::vector<double> speed;
  for (double time = 0.0; time < 72000.0; time += 0.5) {
    double vn, ve;
    env.wind_ned(time, vn, ve);
    speed.push_back(std::hypot(vn, ve));
    // The gust is along the mean direction (coming from 0.7 rad: the air moves towards 0.7 + pi).
    ASSERT_NEAR(std::atan2(-ve, -vn), 0.7, 1e-9);
  }
  EXPECT_GT(expected, 0.5);
  EXPECT_NEAR(variance(speed) / expected, 1.0, 0.1);
}
