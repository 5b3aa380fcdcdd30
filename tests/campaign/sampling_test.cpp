// The sweep's random samples (server/apps/sweep_design.cpp): Latin hypercube strata, distributions, reproducibility.
#include "sweep_design.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "marops/core/math/distributions.hpp"

namespace marops::app {
namespace {

SampledVariable variable(Distribution::Kind kind, double a, double b) {
  SampledVariable v;
  v.name = "v";
  v.variables = {"x.y"};
  v.origins = {"s.json: /sampling/variables/0/set/0"};
  v.distribution.kind = kind;
  v.distribution.a = a;
  v.distribution.b = b;
  return v;
}

TEST(Sampling, LatinHypercubeHitsEachStratumOncePerDimension) {
  Sampling s;
  s.method = Sampling::Method::latin_hypercube;
  s.samples = 50;
  s.variables = {variable(Distribution::Kind::uniform, 2, 7), variable(Distribution::Kind::normal, 10, 2),
                 variable(Distribution::Kind::lognormal, 0.1, 0.5)};
  const auto x = draw_samples(s, 42);
  ASSERT_EQ(x.size(), 50u);
  // Map each value back to its probability with the distribution's own CDF; stratum floor(50 F(x)) must be a permutation.
  const auto cdf = [](const Distribution& d, double v) {
    switch (d.kind) {
      case Distribution::Kind::uniform: return (v - d.a) / (d.b - d.a);
      case Distribution::Kind::normal: return math::normal_cdf((v - d.a) / d.b);
      default: return math::normal_cdf((std::log(v) - d.a) / d.b);
    }
  };
  for (std::size_t d = 0; d < 3; ++d) {
    std::vector<int> hits(50, 0);
    for (const auto& row : x) ++hits[static_cast<std::size_t>(std::floor(50 * cdf(s.variables[d].distribution, row[d])))];
    EXPECT_EQ(std::count(hits.begin(), hits.end(), 1), 50) << "dimension " << d;
  }
  EXPECT_EQ(draw_samples(s, 42), x);  // the sweep's seed reproduces the draw
  EXPECT_NE(draw_samples(s, 43), x);
}

TEST(Sampling, MonteCarloMomentsAndDiscreteWeights) {
  Sampling s;
  s.method = Sampling::Method::monte_carlo;
  s.samples = 20000;
  auto discrete = variable(Distribution::Kind::discrete, 0, 0);
  discrete.distribution.values = {0, 45, 90};
  discrete.distribution.weights = {0.5, 0.25, 0.25};
  s.variables = {variable(Distribution::Kind::normal, 3, 0.5), discrete};
  const auto x = draw_samples(s, 7);
  double sum = 0, sum2 = 0;
  std::size_t zeros = 0;
  for (const auto& row : x) {
    sum += row[0];
    sum2 += row[0] * row[0];
    zeros += row[1] == 0 ? 1 : 0;
  }
  const double n = 20000, mean = sum / n, var = sum2 / n - mean * mean;
  // Standard errors with n = 20000: mean 0.5 / sqrt(n) = 0.0035, variance 0.25 sqrt(2 / n) = 0.0025, the share of
  // the first value sqrt(0.25 / n) = 0.0035; the bounds are about 4 of them.
  EXPECT_NEAR(mean, 3.0, 0.015);
  EXPECT_NEAR(var, 0.25, 0.01);
  EXPECT_NEAR(double(zeros) / n, 0.5, 0.015);
}

TEST(Sampling, TruncatedNormalStaysWithinItsBounds) {
  auto v = variable(Distribution::Kind::normal, 1.0, 1.0);
  v.distribution.lower = 0.5;
  v.distribution.upper = 1.2;
  for (double u : {1e-9, 0.1, 0.5, 0.9, 1 - 1e-9}) {
    const double x = distribution_quantile(v.distribution, u);
    EXPECT_GE(x, 0.5);
    EXPECT_LE(x, 1.2);
  }
  // The median of the truncated normal: Phi^-1 of the middle of [Phi(-0.5), Phi(0.2)].
  const double mid = 0.5 * (math::normal_cdf(-0.5) + math::normal_cdf(0.2));
  EXPECT_NEAR(distribution_quantile(v.distribution, 0.5), 1.0 + math::normal_quantile(mid), 1e-12);
}

}  // namespace
}  // namespace marops::app
