// Directional estimators against theory: a spread sea simulated by ocean::Environment (cos-2s, cos^n) seen by a
// five-gauge cross, and a sea discretised from the example directional spectrum file, give back their mean direction,
// spread and variance; the Maximum Entropy estimate reproduces the coefficients it is built from.
#include "marops/models/ocean/directional_estimate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "marops/models/ocean/directional_components.hpp"
#include "marops/models/ocean/directional_spectrum.hpp"
#include "marops/models/ocean/environment.hpp"
#include "ocean_test_angles.hpp"

using namespace marops::models::ocean;

namespace {
using ocean_test::deg;
using ocean_test::pi;

double angle_difference(double a, double b) { return std::remainder(a - b, 2.0 * pi); }

struct Record {
  std::vector<double> eta, slope_north, slope_east;
};

// The elevation at the centre of a cross of gauges at (+-d, 0), (0, +-d) and the slopes by central differences:
// (eta(d, 0) - eta(-d, 0)) / 2d = k cos(chi) sinc-weighted, sin(k d cos chi) / d, within (k d)^2 / 6 of the slope.
Record cross_array(const Environment& env, double dt, std::size_t n, double d) {
  Record r;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = dt * static_cast<double>(i);
    r.eta.push_back(env.elevation(t, 0.0, 0.0));
    r.slope_north.push_back((env.elevation(t, d, 0.0) - env.elevation(t, -d, 0.0)) / (2.0 * d));
    r.slope_east.push_back((env.elevation(t, 0.0, d) - env.elevation(t, 0.0, -d)) / (2.0 * d));
  }
  return r;
}

struct Realised {
  double a1 = 0.0, b1 = 0.0, n_eff = 0.0;
};
// The moments the drawn components actually carry in the band (weights a^2): the estimators can at best recover these;
// n_eff = (sum w)^2 / sum w^2 is the number of equal components with the same sampling scatter.
template <class Components, class Amp, class Dir, class Omega>
Realised realised(const Components& cs, Amp amp, Dir dir, Omega omega, double lo, double hi) {
  Realised r;
  double w = 0.0, w2 = 0.0;
  for (const auto& c : cs) {
    if (omega(c) < lo || omega(c) > hi) continue;
    const double e = amp(c) * amp(c);
    w += e, w2 += e * e;
    r.a1 += e * std::cos(dir(c));
    r.b1 += e * std::sin(dir(c));
  }
  r.a1 /= w, r.b1 /= w;
  r.n_eff = w * w / w2;
  return r;
}

// One spread-sea case: simulate, estimate, compare with the realised moments and with theory.
void check_spread_sea(Spreading kind, double s, double r1_theory, double r2_theory, std::uint64_t seed) {
  EnvironmentSettings settings;
  settings.waves[0].components = 2000;
  settings.waves[0].spreading = kind;
  settings.waves[0].spreading_s = s;
  settings.waves[0].spreading_n = s;
  Environment env;
  env.configure(settings, seed);
  EnvironmentTarget target;
  target.waves[0].kind = WaveKind::jonswap;
  target.waves[0].hs_m = 2.5;
  target.waves[0].tp_s = 9.0;
  target.waves[0].direction_rad = 40.0 * deg;
  env.start(0.0, target);
  // 3 hours at 1 s (Nyquist pi rad/s above the band), Welch segments of 512 samples (512 s, bins of 0.0123 rad/s,
  // 41 segments half overlapping)
  const double dt = 1.0;
  const Record rec = cross_array(env, dt, 10800, 0.5);
  const auto moments = estimate_directional_moments(rec.eta, rec.slope_north, rec.slope_east, dt, 512);
  const double lo = 0.35, hi = 2.0;  // 99 % of the JONSWAP energy
  const auto est = summarise_directional_moments(moments, lo, hi);
  const auto& cs = env.components(0);
  const auto r = realised(
      cs, [](const WaveComponent& c) { return c.amplitude; }, [](const WaveComponent& c) { return c.direction; },
      [](const WaveComponent& c) { return c.omega; }, lo, hi);
  const double r1_realised = std::hypot(r.a1, r.b1), theta_realised = std::atan2(r.b1, r.a1);
  std::printf("spreading %d s %.1f: theta1 %.2f deg (realised %.2f, target 40), r1 %.4f (realised %.4f, theory %.4f),"
              " sigma1 %.2f deg, n_eff %.0f, variance %.4f m^2\n",
              static_cast<int>(kind), s, est.theta1_rad / deg, theta_realised / deg, est.r1, r1_realised, r1_theory,
              est.sigma1_rad / deg, r.n_eff, est.variance_m2);
  // (1) the estimator against what the sea holds: the cross terms of components sharing a Welch bin (random phases,
  // beat periods longer than a segment) and the slope's finite difference (k d <= 0.2 in the band: 0.7 % on a
  // slope, common to both axes but for the (k d)^2 cos^2 chi / 6 anisotropy). Measured over 7 seeds: at most
  // 0.4 deg and 0.0034 in r1; asserted: 1 deg and 0.01.
  EXPECT_LT(std::fabs(angle_difference(est.theta1_rad, theta_realised)), 1.0 * deg);
  EXPECT_NEAR(est.r1, r1_realised, 0.01);
  // (2) against theory: the N components draw their offsets independently, so the realised mean of sin(offset) and
  // cos(offset) scatter by sqrt(E[sin^2] / n_eff) and sqrt(Var[cos] / n_eff), E[sin^2] = (1 - r2) / 2,
  // Var[cos] = (1 + r2) / 2 - r1^2 (n_eff about 320: 1.6 deg and 0.007 for cos-2s s = 10; over 7 seeds the largest
  // deviation was 2.4 deg and 0.019). Asserted: 3.5 of those (realised scatter) plus the estimator's allowance above.
  const double sd_direction = std::sqrt((1.0 - r2_theory) / 2.0 / r.n_eff) / r1_theory;
  const double sd_r1 = std::sqrt(((1.0 + r2_theory) / 2.0 - r1_theory * r1_theory) / r.n_eff);
  EXPECT_LT(std::fabs(angle_difference(est.theta1_rad, 40.0 * deg)), 3.5 * sd_direction + 1.0 * deg)
      << "sd " << sd_direction / deg << " deg";
  EXPECT_NEAR(est.r1, r1_theory, 3.5 * sd_r1 + 0.01) << "sd " << sd_r1;
  EXPECT_NEAR(est.sigma1_rad, std::sqrt(2.0 * (1.0 - r1_theory)),
              (3.5 * sd_r1 + 0.01) / std::sqrt(2.0 * (1.0 - r1_theory)));  // d sigma1 = d r1 / sigma1
  // the variance of the record against Hs^2/16 (JONSWAP normalization ~1 %, band 99 %, 3-hour record ~3 %): 6 %
  EXPECT_NEAR(est.variance_m2 / (2.5 * 2.5 / 16.0), 1.0, 0.06);
}
}  // namespace

TEST(DirectionalEstimate, SingleComponentGivesItsDirectionExactly) {
  // One bin-exact component from 130 deg: a1 = cos chi, b1 = sin chi, a2 = cos 2 chi, b2 = sin 2 chi, r1 = 1.
  const double chi = 130.0 * deg, dt = 0.5, w = 2.0 * pi * 40.0 / (256 * dt), k = w * w / 9.81;
  std::vector<double> eta, sn, se;
  for (int i = 0; i < 2048; ++i) {
    const double psi = w * i * dt + 0.3;
    eta.push_back(1.2 * std::cos(psi));
    sn.push_back(-1.2 * k * std::cos(chi) * std::sin(psi));
    se.push_back(-1.2 * k * std::sin(chi) * std::sin(psi));
  }
  const auto m = estimate_directional_moments(eta, sn, se, dt, 256);
  const auto s = summarise_directional_moments(m, w - 0.1, w + 0.1);
  EXPECT_NEAR(s.theta1_rad, chi, 1e-9);
  EXPECT_NEAR(s.r1, 1.0, 1e-9);
  EXPECT_NEAR(s.a2, std::cos(2 * chi), 1e-9);
  EXPECT_NEAR(s.b2, std::sin(2 * chi), 1e-9);
  EXPECT_NEAR(s.variance_m2, 0.5 * 1.2 * 1.2, 1e-9);  // a bin-exact sine in a Hann window: all in three bins
}

TEST(DirectionalEstimate, Cos2sSpreadSeaFromTheEnvironment) {
  // cos-2s, s = 10: r1 = s / (s + 1), r2 = s (s - 1) / ((s + 1)(s + 2)) (Longuet-Higgins et al. 1963)
  check_spread_sea(Spreading::cos_2s, 10.0, 10.0 / 11.0, 90.0 / 132.0, 11);
}

TEST(DirectionalEstimate, CosNSpreadSeaFromTheEnvironment) {
  // cos^n, n = 2: r1 = Gamma(n/2+1)^2 / (Gamma(n/2+1/2) Gamma(n/2+3/2)) = 8 / (3 pi); r2 = int D cos 2 theta =
  // n / (n + 2) (ratio of the cos^{n+2} and cos^n integrals: 2 E[cos^2] - 1 = 2 (n+1)/(n+2) - 1) = 1/2.
  const double n = 2.0;
  check_spread_sea(Spreading::cos_n, n, spreading_first_moment(Spreading::cos_n, n), n / (n + 2.0), 12);
  EXPECT_NEAR(spreading_first_moment(Spreading::cos_n, n), 8.0 / (3.0 * pi), 1e-14);
}

TEST(DirectionalEstimate, TableSeaGivesBackItsMeanDirectionAndVariance) {
  // The example file's first window (PM Hs 2 m, Tp 9 s, cos-2s s = 10 about 200 deg), discretised with one component
  // per cell (1152 components, no Environment), summed at one point with its exact slopes for 3 hours.
  const auto table =
      read_directional_spectrum(std::string(MAROPS_SOURCE_DIR) + "/scenarios/data/example_directional_spectrum.csv");
  std::mt19937_64 rng(5);
  const auto cs = discretise_directional_window(table, 0, {}, rng);
  double variance = 0.0;
  for (const auto& c : cs) variance += 0.5 * c.amplitude_m * c.amplitude_m;
  EXPECT_NEAR(variance, table.variance(0), 1e-12 * variance);
  const double dt = 0.5, g = 9.81;
  const std::size_t n = 21600;
  std::vector<double> eta(n), sn(n), se(n);
  for (const auto& c : cs) {
    const double k = c.omega_rad_s * c.omega_rad_s / g, kn = k * std::cos(c.direction_from_rad),
                 ke = k * std::sin(c.direction_from_rad);
    for (std::size_t i = 0; i < n; ++i) {
      const double psi = c.omega_rad_s * dt * static_cast<double>(i) + c.phase_rad;
      const double cs_ = std::cos(psi), sn_ = std::sin(psi);
      eta[i] += c.amplitude_m * cs_;
      sn[i] -= c.amplitude_m * kn * sn_;
      se[i] -= c.amplitude_m * ke * sn_;
    }
  }
  const auto est = summarise_directional_moments(estimate_directional_moments(eta, sn, se, dt, 1024), 0.0, 10.0);
  const double mean = table.mean_direction_rad(0, 0.0);
  const auto r = realised(
      cs, [](const DirectionalComponent& c) { return c.amplitude_m; },
      [](const DirectionalComponent& c) { return c.direction_from_rad; },
      [](const DirectionalComponent& c) { return c.omega_rad_s; }, 0.0, 10.0);
  std::printf("table sea: theta1 %.2f deg (table %.2f, components %.2f), variance %.5f m^2 (table %.5f), r1 %.4f\n",
              est.theta1_rad / deg, mean / deg, std::atan2(r.b1, r.a1) / deg + 360.0, est.variance_m2,
              table.variance(0), est.r1);
  // Every cell has its component, so the components' mean direction differs from the table's only by the uniform
  // draw inside the 10-deg cells (sd 10/sqrt(12) deg / sqrt(n_eff) / r1, well under 1 deg); the estimator adds up to
  // 1 deg (as above). Asserted: 2 deg.
  EXPECT_LT(std::fabs(angle_difference(est.theta1_rad, mean)), 2.0 * deg);
  // variance of a 3-hour record of a sum with random phases: cross terms of components closer than 1/T average to a
  // few percent; 5 % asserted (the Environment's own variance test uses 5 % for 6 hours with 100 components).
  EXPECT_NEAR(est.variance_m2 / table.variance(0), 1.0, 0.05);
}

TEST(DirectionalEstimate, MaximumEntropyReproducesItsCoefficients) {
  // The MEM distribution is the one of maximum entropy with the given a1, b1, a2, b2: its own Fourier coefficients
  // are those (Lygre & Krogstad 1986) and it integrates to 1. For the coefficients of a cos-2s it is symmetric about
  // the mean direction; with s = 10 (r2 = 0.68 < r1^2 = 0.83) it has two peaks, at theta_m -+ 23.6 deg (measured):
  // MEM is known for narrow and sometimes split peaks, so the mean direction is read from theta1, not from its peak.
  const double theta_m = 75.0 * deg, r1 = 10.0 / 11.0, r2 = 90.0 / 132.0;
  const double a1 = r1 * std::cos(theta_m), b1 = r1 * std::sin(theta_m), a2 = r2 * std::cos(2 * theta_m),
               b2 = r2 * std::sin(2 * theta_m);
  double sum = 0.0, c1 = 0.0, s1 = 0.0, c2 = 0.0, s2 = 0.0, best = 0.0, best_theta = 0.0;
  const int steps = 36000;
  for (int i = 0; i < steps; ++i) {
    const double th = 2.0 * pi * (i + 0.5) / steps, d = maximum_entropy_density(a1, b1, a2, b2, th) * 2.0 * pi / steps;
    sum += d, c1 += d * std::cos(th), s1 += d * std::sin(th), c2 += d * std::cos(2 * th), s2 += d * std::sin(2 * th);
    if (d > best) best = d, best_theta = th;
  }
  for (double x : {0.1, 0.4, 0.9, 2.0}) {
    EXPECT_NEAR(maximum_entropy_density(a1, b1, a2, b2, theta_m + x), maximum_entropy_density(a1, b1, a2, b2, theta_m - x),
                1e-12);
  }
  // midpoint rule of a smooth periodic function: exponentially accurate; 1e-9 asserted
  EXPECT_NEAR(sum, 1.0, 1e-9);
  EXPECT_NEAR(c1, a1, 1e-9);
  EXPECT_NEAR(s1, b1, 1e-9);
  EXPECT_NEAR(c2, a2, 1e-9);
  EXPECT_NEAR(s2, b2, 1e-9);
  EXPECT_NEAR(std::fabs(angle_difference(best_theta, theta_m)), 23.6 * deg, 0.1 * deg);
}
