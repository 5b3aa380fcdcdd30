// The sea state as a list of wave systems (ocean/wave_system.hpp, docs/models/ocean.md "Wave systems"): every kind's
// variance against the integral of its spectrum, equal-energy bins, superposition of systems, seeds, and a ramp of
// one system beside an unchanged one.
#include "marops/models/ocean/environment.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "marops/models/ocean/measured_waves.hpp"
#include "ocean_test_angles.hpp"

using namespace marops::models::ocean;

namespace {
using ocean_test::deg;
using ocean_test::pi;

Environment make_environment(std::uint64_t seed, const EnvironmentTarget& target, const EnvironmentSettings& s = {}) {
  Environment env;
  env.configure(s, seed);
  env.start(0.0, target);
  return env;
}

WaveSystemTarget system(WaveKind kind, double hs, double tp, double dir) {
  WaveSystemTarget w;
  w.kind = kind;
  w.hs_m = hs;
  w.tp_s = tp;
  w.direction_rad = dir;
  return w;
}

double sum_half_a2(const std::vector<WaveComponent>& comps, std::size_t begin, std::size_t end) {
  double sum = 0.0;
  for (std::size_t i = begin; i < end; ++i) sum += 0.5 * comps[i].amplitude * comps[i].amplitude;
  return sum;
}

// The variance of the elevation at a point over a record of n samples dt apart.
double record_variance(const Environment& env, double dt, std::size_t n, double north = 0.0, double east = 0.0) {
  double mean = 0.0, square = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double eta = env.elevation(static_cast<double>(i) * dt, north, east);
    mean += eta;
    square += eta * eta;
  }
  mean /= static_cast<double>(n);
  return square / static_cast<double>(n) - mean * mean;
}

// An independent integral of the system's density over [a, b]: the trapezoid rule on 200 000 intervals (error
// below 1e-6 relative for these smooth spectra; the component bins use Simpson on 16 intervals per bin).
double reference_integral(const WaveSystemGrid& grid, const WaveSystemTarget& t, double a, double b) {
  const int n = 200000;
  const double h = (b - a) / n;
  double sum = 0.5 * (grid.density(t, a) + grid.density(t, b));
  for (int i = 1; i < n; ++i) sum += grid.density(t, a + i * h);
  return sum * h;
}

SpectrumTable bimodal_table() {
  // A user table S(w) with two bumps (rad/s, m^2 s/rad), zero outside [0.4, 2.0].
  SpectrumTable table;
  for (int i = 0; i <= 80; ++i) {
    const double w = 0.4 + 0.02 * i;
    table.omega.push_back(w);
    table.density.push_back(0.3 * std::exp(-std::pow((w - 0.7) / 0.08, 2)) + 0.2 * std::exp(-std::pow((w - 1.3) / 0.15, 2)));
  }
  return table;
}

struct SpectralCase {
  std::string name;
  WaveKind kind;
  double hs, tp;
};

}  // namespace

// For every spectral kind, both discretisations and in either system slot: (1) sum a^2/2 equals the integral of S
// over the grid; (2) the variance of a 24-hour record at a point equals sum a^2/2. Tolerance 2 %: (1) differs only
// by the bins' Simpson quadrature (< 0.1 %), so 2 % is the requirement with room; (2) is a finite-record estimate:
// the cross terms a_i a_j cos((w_i - w_j) t + ...) average to a_i a_j / ((w_i - w_j) T) over the record T = 86 400 s,
// and with neighbouring frequencies about 0.03 rad/s (equal-frequency) or 0.005 rad/s (equal-energy, at the peak)
// apart a pair contributes ~1/(0.005 * 86 400) = 0.2 % of its energy; summed with random signs over 100 components,
// and more for the narrow swell peak of the swell-dominated Torsethaugen sea, the estimate scatters by up to about
// 1 % (worst 1.2 % over these 20 cases with seed 17, printed below; the seed is fixed, so the check is deterministic).
// A record of a finite number of independent-looking periods cannot promise better than ~1 %, so 2 % is the tightest
// bound that is not a statement about one seed's luck.
TEST(WaveSystems, EveryKindHasTheVarianceOfItsSpectrum) {
  const std::vector<SpectralCase> cases = {
      {"jonswap", WaveKind::jonswap, 1.5, 8.0},
      {"pierson_moskowitz", WaveKind::pierson_moskowitz, 1.5, 8.0},
      {"custom_table", WaveKind::custom_table, 1.0, 0.0},
      {"torsethaugen wind-dominated", WaveKind::torsethaugen, 2.0, 6.0},
      {"torsethaugen swell-dominated", WaveKind::torsethaugen, 2.0, 12.0},
  };
  double worst_sum = 0.0, worst_record = 0.0;
  for (const auto& c : cases) {
    for (Discretisation d : {Discretisation::equal_frequency, Discretisation::equal_energy}) {
      for (int k : {0, 1}) {
        SCOPED_TRACE(c.name + (d == Discretisation::equal_energy ? " equal-energy" : " equal-frequency") + " system " +
                     std::to_string(k + 1));
        EnvironmentSettings s;
        s.waves[k].discretisation = d;
        s.waves[k].custom_table = bimodal_table();
        EnvironmentTarget t;
        t.waves[k] = system(c.kind, c.hs, c.tp, 0.4);
        const Environment env = make_environment(17, t, s);
        const auto& comps = env.components(0);
        ASSERT_EQ(comps.size(), 100u);
        const double m0 = sum_half_a2(comps, 0, comps.size());
        const double integral = reference_integral(env.system(k), t.waves[k], s.omega_min, s.omega_max);
        EXPECT_GT(integral, 0.01);
        EXPECT_NEAR(m0 / integral, 1.0, 0.02);
        const double recorded = record_variance(env, 0.5, 172800, 30.0, -20.0);
        EXPECT_NEAR(recorded / m0, 1.0, 0.02);
        worst_sum = std::max(worst_sum, std::fabs(m0 / integral - 1.0));
        worst_record = std::max(worst_record, std::fabs(recorded / m0 - 1.0));
      }
    }
  }
  std::printf("worst |sum a^2/2 / integral - 1| %.2e, |record variance / sum a^2/2 - 1| %.2e\n", worst_sum, worst_record);
}

TEST(WaveSystems, CosNSpreadingKeepsTheVarianceWithinAHalfTurn) {
  // cos^n (n = 4) in system 2: the offsets stay within +-pi/2 of the mean direction, spread over it, and the
  // amplitudes (so the variance) are those of the long-crested system.
  EnvironmentSettings spread, long_crested;
  spread.waves[1].spreading = Spreading::cos_n;
  spread.waves[1].spreading_n = 4.0;
  EnvironmentTarget t;
  t.waves[1] = system(WaveKind::jonswap, 1.0, 7.0, 1.0);
  const Environment a = make_environment(9, t, spread), b = make_environment(9, t, long_crested);
  double largest = 0.0;
  for (std::size_t i = 0; i < a.components(0).size(); ++i) {
    const double offset = a.components(0)[i].direction - 1.0;
    EXPECT_LE(std::fabs(offset), 0.5 * pi);
    largest = std::max(largest, std::fabs(offset));
    EXPECT_EQ(a.components(0)[i].amplitude, b.components(0)[i].amplitude);
  }
  EXPECT_GT(largest, 0.5);
}

TEST(WaveSystems, RegularAndMeasuredKindsHaveTheirVariance) {
  // Regular (system 2): one component of amplitude H/2, variance H^2/8, exactly over a whole number of periods
  // (3600 s = 450 periods of 8 s, 16 samples per period: the mean of cos^2 is 1/2 to rounding).
  {
    EnvironmentTarget t;
    t.waves[1] = system(WaveKind::regular, 2.0, 8.0, 1.0);
    const Environment env = make_environment(3, t);
    ASSERT_EQ(env.components(0).size(), 1u);
    EXPECT_NEAR(record_variance(env, 0.5, 7200) / (2.0 * 2.0 / 8.0), 1.0, 0.02);
  }
  // Measured (system 1 only): a record of sines at DFT bins inside the grid, decomposed and replayed over its own
  // length, has the record's variance (Parseval; every bin inside the grid is kept), to rounding.
  {
    const std::size_t n = 2048;
    const double dt = 0.5, dw = 2.0 * pi / (n * dt);
    std::vector<double> eta(n);
    for (std::size_t j = 0; j < n; ++j) {
      const double tj = static_cast<double>(j) * dt;
      eta[j] = 0.5 * std::cos(70 * dw * tj + 0.3) + 0.3 * std::cos(150 * dw * tj - 1.0) + 0.1 * std::cos(400 * dw * tj + 2.0);
    }
    double mean = 0.0, var = 0.0;
    for (double e : eta) mean += e / n;
    for (double e : eta) var += (e - mean) * (e - mean) / n;
    EnvironmentSettings s;
    s.measured = harmonics_from_series(eta, dt, s.omega_min, s.omega_max, 1000);
    EnvironmentTarget t;
    t.waves[0] = system(WaveKind::measured, 0.0, 10.0, 0.5);
    const Environment env = make_environment(3, t, s);
    EXPECT_NEAR(record_variance(env, dt, n) / var, 1.0, 1e-9);
  }
}

TEST(WaveSystems, EqualEnergyBinsCarryEqualEnergy) {
  // Each bin's energy (the component's a^2/2) is m0 / N to the interpolation of the cumulative spectrum inside one of
  // 4096 fine intervals (< 0.1 % at the JONSWAP peak); 1 % is the check. The bins are narrow at the peak, wide in the
  // tails, and each frequency lies inside its bin.
  EnvironmentSettings s;
  s.waves[0].discretisation = Discretisation::equal_energy;
  EnvironmentTarget t;
  t.waves[0] = system(WaveKind::jonswap, 2.0, 9.0, 0.0);
  const Environment env = make_environment(5, t, s);
  const auto& comps = env.components(0);
  const double m0 = sum_half_a2(comps, 0, comps.size());
  for (const auto& c : comps) EXPECT_NEAR(0.5 * c.amplitude * c.amplitude / (m0 / comps.size()), 1.0, 0.01);
  std::vector<double> edges;
  env.system(0).bin_edges(t.waves[0], edges);
  ASSERT_EQ(edges.size(), comps.size() + 1);
  double narrowest = 1e9, narrowest_at = 0.0;
  for (std::size_t i = 0; i < comps.size(); ++i) {
    EXPECT_GE(comps[i].omega, edges[i]);
    EXPECT_LE(comps[i].omega, edges[i + 1]);
    if (edges[i + 1] - edges[i] < narrowest) narrowest = edges[i + 1] - edges[i], narrowest_at = edges[i];
  }
  EXPECT_NEAR(narrowest_at, 2.0 * pi / 9.0, 0.1);                                // narrowest at the peak
  EXPECT_LT(narrowest, 0.25 * (s.omega_max - s.omega_min) / comps.size());       // much narrower than equal widths
  EXPECT_DOUBLE_EQ(edges.front(), s.omega_min);
  EXPECT_DOUBLE_EQ(edges.back(), s.omega_max);
}

// Two short-crested wind seas 90 deg apart (the two_seas example): the field of both is the sum of the fields of
// each alone (to rounding: the same components, summed in another order), their variances add (sum a^2/2 exactly;
// the record's within the 2 % of the record estimate above), and system 1 is bit for bit the sea it is alone.
TEST(WaveSystems, TwoSystemsSuperpose) {
  EnvironmentSettings s;
  s.waves[0].spreading = Spreading::cos_2s;
  s.waves[1].spreading = Spreading::cos_2s;
  s.waves[1].discretisation = Discretisation::equal_energy;
  EnvironmentTarget both, first, second;
  first.waves[0] = both.waves[0] = system(WaveKind::jonswap, 0.5, 6.5, 340.0 * deg);
  second.waves[1] = both.waves[1] = system(WaveKind::jonswap, 0.5, 6.0, 80.0 * deg);
  const Environment a = make_environment(2019, both, s), b = make_environment(2019, first, s), c = make_environment(2019, second, s);
  for (double time = 0.0; time < 600.0; time += 7.3) {
    const double n = 10.0 * std::sin(0.01 * time), e = -5.0;
    const double sum = b.elevation(time, n, e) + c.elevation(time, n, e);
    EXPECT_NEAR(a.elevation(time, n, e), sum, 1e-14 * 200);  // 200 terms of size <= 0.1 m, rounding of each
  }
  const auto& all = a.components(0);
  ASSERT_EQ(all.size(), 200u);
  for (std::size_t i = 0; i < 100; ++i) {  // system 1's components are the ones it has alone, bit for bit
    EXPECT_EQ(all[i].omega, b.components(0)[i].omega);
    EXPECT_EQ(all[i].amplitude, b.components(0)[i].amplitude);
    EXPECT_EQ(all[i].phase, b.components(0)[i].phase);
    EXPECT_EQ(all[i].direction, b.components(0)[i].direction);
  }
  const double m1 = sum_half_a2(b.components(0), 0, 100), m2 = sum_half_a2(c.components(0), 0, 100);
  EXPECT_NEAR(sum_half_a2(all, 0, 200), m1 + m2, 1e-15);  // the same 200 terms, summed in another order
  EXPECT_NEAR(m1 + m2, 2.0 * 0.5 * 0.5 / 16.0, 0.02 * 2.0 * 0.5 * 0.5 / 16.0);  // total Hs = 0.5 sqrt(2) = 0.71 m
  EXPECT_NEAR(record_variance(a, 0.5, 172800) / (m1 + m2), 1.0, 0.02);
}

TEST(WaveSystems, SeedReproducesTheFieldAndSystemsDrawIndependently) {
  EnvironmentTarget t;
  t.waves[0] = system(WaveKind::jonswap, 1.0, 8.0, 0.0);
  t.waves[1] = system(WaveKind::jonswap, 1.0, 8.0, 0.0);  // the same sea state in both slots
  const Environment a = make_environment(7, t), b = make_environment(7, t), c = make_environment(8, t);
  double diff = 0.0, var = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double time = 0.3 * i;
    EXPECT_EQ(a.elevation(time, 1.0, 2.0), b.elevation(time, 1.0, 2.0));  // bit-identical
    const double d = a.elevation(time, 1.0, 2.0) - c.elevation(time, 1.0, 2.0);
    diff += d * d;
    var += a.elevation(time, 1.0, 2.0) * a.elevation(time, 1.0, 2.0);
  }
  EXPECT_GT(diff, 0.1 * var);  // another seed, another field
  // The two slots hold the same spectrum but their own draws: no phase repeats between them.
  const auto& comps = a.components(0);
  ASSERT_EQ(comps.size(), 200u);
  int same_phase = 0;
  for (std::size_t i = 0; i < 100; ++i) same_phase += comps[i].phase == comps[100 + i].phase;
  EXPECT_EQ(same_phase, 0);
  EXPECT_NE(WaveSystemGrid::system_seed(7, 1), WaveSystemGrid::system_seed(7, 2));
}

TEST(WaveSystems, OneSystemRampsBesideAnUnchangedOne) {
  // System 2 turns by 90 deg while system 1 stays: system 1 keeps its components at weight 1 throughout, system 2
  // cross-fades (energy-preserving), the field is continuous at the change, and after the ramp it is the new sea.
  EnvironmentSettings s;
  s.ramp_time_s = 10.0;
  EnvironmentTarget t;
  t.waves[0] = system(WaveKind::jonswap, 0.5, 6.5, 340.0 * deg);
  t.waves[1] = system(WaveKind::jonswap, 0.5, 6.0, 80.0 * deg);
  Environment env = make_environment(4, t, s);
  const double before = env.elevation(100.0, 3.0, 4.0);
  EnvironmentTarget turned = t;
  turned.waves[1].direction_rad = 170.0 * deg;
  env.update(100.0, turned);
  EXPECT_NEAR(env.elevation(100.0, 3.0, 4.0), before, 1e-12);
  WaveBlend blends[max_wave_systems];
  ASSERT_EQ(env.wave_blends(105.0, blends), 2);
  EXPECT_EQ(blends[0].w_target, 1.0);
  EXPECT_EQ(blends[0].w_origin, 0.0);
  EXPECT_FALSE(blends[1].coherent);
  EXPECT_NEAR(blends[1].w_target * blends[1].w_target + blends[1].w_origin * blends[1].w_origin, 1.0, 1e-12);
  EXPECT_TRUE(env.origin_phases_needed(105.0));
  env.update(111.0, turned);
  const Environment fresh = make_environment(4, turned, s);
  EXPECT_NEAR(env.elevation(150.0, 3.0, 4.0), fresh.elevation(150.0, 3.0, 4.0), 1e-12);
  EXPECT_FALSE(env.origin_phases_needed(150.0));
}
