// Statistics over a window (server/apps/sweep_statistics.cpp): the most probable maximum of a narrow-band Gaussian
// process against the Rayleigh closed form, exceedance and up-crossings of a limit, the interval over seeds.
#include "sweep_statistics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>

#include "marops/core/math/constants.hpp"

namespace marops::app {
namespace {

// A narrow-band Gaussian process: K equal cosines with random frequencies, one in each of K equal parts of
// [0.8, 1.2] rad/s (not evenly spaced, so the sum never repeats), and random phases; variance 1. Each cosine advances
// by a complex rotation per step.
struct NarrowBand {
  static constexpr int components = 200;
  std::vector<double> omega;
  std::vector<std::complex<double>> z, rotate;
  double m0 = 1.0, nu0 = 0;  // variance and theoretical zero up-crossing rate sqrt(m2 / m0) / 2 pi
  NarrowBand(double dt, unsigned seed) {
    std::mt19937_64 rng(seed);
    const double a = std::sqrt(2.0 / components);
    double m2 = 0;
    for (int k = 0; k < components; ++k) {
      const double w = 0.8 + 0.4 * (k + double(rng() >> 11) * 0x1.0p-53) / components;
      const double phase = math::two_pi * double(rng() >> 11) * 0x1.0p-53;
      omega.push_back(w);
      z.push_back(std::polar(a, phase));
      rotate.push_back(std::polar(1.0, w * dt));
      m2 += 0.5 * a * a * w * w;
    }
    nu0 = std::sqrt(m2 / m0) / math::two_pi;
  }
  std::vector<double> samples(std::size_t n) {
    std::vector<double> x(n);
    for (auto& v : x) {
      double sum = 0;
      for (int k = 0; k < components; ++k) {
        sum += z[k].real();
        z[k] *= rotate[k];
      }
      v = sum;
    }
    return x;
  }
};

StatisticSpec extended(std::optional<double> duration = std::nullopt) {
  StatisticSpec s;
  s.variable = "x";
  s.extended = true;
  s.duration_s = duration;
  return s;
}

std::size_t column(const StatisticSpec& spec, const std::string& name) {
  const auto c = statistic_columns(spec);
  return static_cast<std::size_t>(std::find(c.begin(), c.end(), name) - c.begin());
}

TEST(SweepStatistics, MostProbableMaximumOfANarrowBandProcessMatchesRayleigh) {
  const double dt = 0.1;
  NarrowBand process(dt, 11);
  // One long window, T = 80000 s (about 12700 cycles). The window's variance of a Gaussian process with a flat band
  // B = 0.4 rad/s has a relative standard error sqrt(2 pi / (T B)) = 1.4 %, so its standard deviation 0.7 %; the count
  // of zero up-crossings (about 12700) spreads by about 1 %, which moves sqrt(2 ln N) by 0.05 %. 2.5 % on the
  // three-hour most probable maximum is three and a half standard errors.
  const auto x = process.samples(800001);
  const auto spec = extended(10800.0);
  const auto v = statistics_of(x, dt, spec);
  const double closed = std::sqrt(2.0 * std::log(process.nu0 * 10800.0));  // sigma = 1, mean 0
  EXPECT_NEAR(v[column(spec, "up_rate")], process.nu0, 0.02 * process.nu0);
  EXPECT_NEAR(v[column(spec, "mpm")], closed, 0.025 * closed);
  EXPECT_NEAR(v[column(spec, "significant")], v[0] + 2 * v[1], 1e-12);

  // Against the maxima themselves: 400 windows of 300 s (about 48 cycles each). With N independent Rayleigh peaks,
  // P(max < sigma sqrt(2 ln N)) = (1 - 1/N)^N, about 1/e: the window maxima's quantile at that level is the most
  // probable maximum. The quantile of 400 maxima has a standard error of about 0.025 sigma (their spread, about
  // 0.45 sigma at N = 48, times sqrt(p (1 - p)) / density / sqrt(400)), 1 % of the 2.8 sigma value; the peaks of a
  // process this narrow are not quite independent (its envelope stays correlated over about 2 pi / 0.4 rad/s =
  // 16 s, 2.5 cycles), which lowers the maxima a little. 4 % holds both.
  std::vector<double> maxima, predicted;
  const std::size_t window = 3000;
  for (int w = 0; w < 400; ++w) {
    const auto part = process.samples(window + 1);
    const auto s = statistics_of(part, dt, extended());
    maxima.push_back(s[6]);
    predicted.push_back(s[column(extended(), "mpm")]);
  }
  std::sort(maxima.begin(), maxima.end());
  double mean_predicted = 0;
  for (double p : predicted) mean_predicted += p / double(predicted.size());
  const double n = process.nu0 * 300.0;
  const double level = std::pow(1.0 - 1.0 / n, n);
  const double observed = maxima[static_cast<std::size_t>(level * double(maxima.size()))];
  EXPECT_NEAR(observed, mean_predicted, 0.04 * mean_predicted) << "level " << level;
  EXPECT_NEAR(mean_predicted, std::sqrt(2.0 * std::log(n)), 0.04 * mean_predicted);
}

TEST(SweepStatistics, ExceedanceAndUpCrossingsOfALimit) {
  // A sine of amplitude 1 and period 10 s sampled every 0.01 s for 100 s: above 0.5 a third of the time
  // (asin(0.5) = pi/6 on each side of the crest), 10 up-crossings of 0.5 in 100 s.
  std::vector<double> x;
  for (int i = 0; i <= 10000; ++i) x.push_back(std::sin(math::two_pi * i * 0.01 / 10.0));
  StatisticSpec spec = extended();
  spec.limits = {0.5};
  spec.limit_labels = {"0.5"};
  spec.quantiles = {0.9};
  spec.quantile_labels = {"p90"};
  const auto v = statistics_of(x, 0.01, spec);
  ASSERT_EQ(v.size(), statistic_columns(spec).size());
  // 1000 samples a period resolve the fraction to 1 / 1000 (333 of them are above 0.5).
  EXPECT_NEAR(v[column(spec, "exceed_0.5")], 1.0 / 3.0, 1e-3);
  EXPECT_NEAR(v[column(spec, "up_rate_0.5")], 10.0 / 100.0, 1e-12);
  // p90 of a sine: sin(pi/2 (1 - 0.2)) ... the value below which 90 % of the time is spent, cos(0.1 pi).
  EXPECT_NEAR(v[column(spec, "p90")], std::cos(0.1 * math::pi), 1e-3);
  EXPECT_EQ(up_crossings({-1, 1, -1, 1}, 0.0), 2u);
  EXPECT_TRUE(std::isnan(most_probable_maximum(0, 1, 0.5)));
}

TEST(SweepStatistics, SeedSummaryIsTheStudentInterval) {
  // Values 1..5: mean 3, s = sqrt(2.5), t(0.95, 4) = 2.7764451: half width 2.7764451 sqrt(2.5 / 5) = 1.9632.
  const SeedSummary s = seed_summary({1, 2, std::nan(""), 3, 4, 5}, 0.95);
  EXPECT_EQ(s.count, 5u);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_NEAR(s.half_width, 2.7764451 * std::sqrt(0.5), 1e-6);
  EXPECT_TRUE(std::isnan(seed_summary({4}, 0.95).half_width));
}

}  // namespace
}  // namespace marops::app
