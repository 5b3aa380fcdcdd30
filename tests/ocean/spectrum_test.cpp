// Spectra and spreading against their closed forms and normalizations.
#include "marops/models/ocean/spectrum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "marops/core/error.hpp"
#include "marops/core/math/constants.hpp"

using namespace marops::models::ocean;

namespace {
using marops::math::pi;

double integrate(double (*f)(double, double, double, double), double hs, double tp, double gamma) {
  // Trapezoid on a fine grid to 50 rad/s: the w^-5 tail beyond is below 1e-8 of m0.
  double sum = 0.0;
  const double dw = 1e-4;
  for (double w = dw; w < 50.0; w += dw) sum += f(w, hs, tp, gamma) * dw;
  return sum;
}
double pm4(double w, double hs, double tp, double) { return pierson_moskowitz_density(w, hs, tp); }
double js4(double w, double hs, double tp, double g) { return jonswap_density(w, hs, tp, g); }
}  // namespace

TEST(Spectrum, PiersonMoskowitzVarianceIsHsSquaredOver16) {
  // The PM form integrates to Hs^2/16 exactly; the trapezoid on a 1e-4 grid is good to 1e-6.
  EXPECT_NEAR(integrate(pm4, 2.0, 9.0, 1.0), 4.0 / 16.0, 1e-5);
}

TEST(Spectrum, JonswapNormalizationWithinDnvAccuracy) {
  // DNV-RP-C205: the factor (1 - 0.287 ln gamma) keeps m0 = Hs^2/16 to about 1-2 % for 1 <= gamma <= 7.
  for (double gamma : {1.0, 2.0, 3.3, 5.0}) {
    const double m0 = integrate(js4, 3.0, 10.0, gamma);
    EXPECT_NEAR(m0 / (9.0 / 16.0), 1.0, 0.02) << "gamma " << gamma;
  }
  EXPECT_DOUBLE_EQ(jonswap_density(0.7, 2.0, 9.0, 1.0), pierson_moskowitz_density(0.7, 2.0, 9.0));
}

TEST(Spectrum, PeakAtTp) {
  // The maximum of S on a fine grid lies at 2 pi / Tp (grid step 1e-4 rad/s).
  for (double gamma : {1.0, 3.3}) {
    double best_w = 0.0, best_s = 0.0;
    for (double w = 0.1; w < 3.0; w += 1e-4) {
      const double s = jonswap_density(w, 2.0, 8.0, gamma);
      if (s > best_s) best_s = s, best_w = w;
    }
    EXPECT_NEAR(best_w, 2.0 * pi / 8.0, 2e-4) << gamma;
  }
}

TEST(Spectrum, EncounterFrequency) {
  // Head sea (beta = pi): w_e = w + w^2 U / g; following: w - w^2 U / g; beam: unchanged.
  const double w = 0.8, u = 5.0, g = 9.81;
  EXPECT_NEAR(encounter_frequency(w, u, pi, g), w + w * w * u / g, 1e-12);
  EXPECT_NEAR(encounter_frequency(w, u, 0.0, g), w - w * w * u / g, 1e-12);
  EXPECT_NEAR(encounter_frequency(w, u, 0.5 * pi, g), w, 1e-12);
}

TEST(Spreading, DensitiesIntegrateToOne) {
  for (auto kind : {Spreading::cos_squared, Spreading::cos_2s}) {
    for (double s : {2.0, 10.0}) {
      double sum = 0.0;
      const double d = 1e-4;
      for (double th = -pi; th < pi; th += d) sum += spreading_density(kind, th + 0.5 * d, s) * d;
      EXPECT_NEAR(sum, 1.0, 1e-6);
    }
  }
}

TEST(Spreading, SamplerReproducesTheDistribution) {
  // Offsets at evenly spaced quantiles: their mean of cos(theta) equals int D cos = 8/(3 pi) for cos^2 (to the
  // 1/n quantile-discretization error, here 1e-3), and the offsets are symmetric and bounded by pi/2.
  const SpreadingSampler sampler(Spreading::cos_squared, 0.0);
  const int n = 2000;
  double mean_cos = 0.0, mean = 0.0;
  for (int i = 0; i < n; ++i) {
    const double th = sampler.offset((i + 0.5) / n);
    EXPECT_LE(std::fabs(th), 0.5 * pi + 1e-12);
    mean_cos += std::cos(th) / n;
    mean += th / n;
  }
  EXPECT_NEAR(mean_cos, 8.0 / (3.0 * pi), 1e-3);
  EXPECT_NEAR(mean, 0.0, 1e-6);
  EXPECT_EQ(SpreadingSampler(Spreading::long_crested, 0.0).offset(0.3), 0.0);
}

TEST(SpectrumTable, LoadsInterpolatesAndRejectsBadFiles) {
  const std::string path = ::testing::TempDir() + "marops_spectrum_table.csv";
  {
    std::ofstream out(path);
    out << "# test table\nomega_rad_s,density\n0.5,0\n1.0,2.0\n1.5,0\n";
  }
  const auto t = load_spectrum_table(path);
  ASSERT_EQ(t.omega.size(), 3u);
  EXPECT_DOUBLE_EQ(t.density_at(0.75), 1.0);
  EXPECT_DOUBLE_EQ(t.density_at(2.0), 0.0);
  EXPECT_DOUBLE_EQ(t.zeroth_moment(), 1.0);
  {
    std::ofstream out(path);
    out << "omega,density\n1.0,1\n0.5,1\n";
  }
  EXPECT_THROW(load_spectrum_table(path), marops::Error);
  EXPECT_THROW(load_spectrum_table(path + ".missing"), marops::Error);
  std::remove(path.c_str());
}
