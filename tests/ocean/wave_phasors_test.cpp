// The anchored wave phases (ocean/wave_phasors.hpp) against the direct cos/sin of every component's phase, over the
// length of a 10-minute run with 0.01 s macro steps and a hull that moves as on DP.
#include "marops/models/ocean/wave_phasors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

using namespace marops::models::ocean;

namespace {

Environment sea(WaveKind kind, Spreading spreading) {
  EnvironmentSettings s;
  s.waves[0].components = 100;
  s.waves[0].spreading = spreading;
  Environment env;
  env.configure(s, 42);
  EnvironmentTarget t;
  t.waves[0].kind = kind;
  t.waves[0].hs_m = 2.5;
  t.waves[0].tp_s = 7.0;
  t.waves[0].direction_rad = 0.7;
  env.start(0.0, t);
  return env;
}

double phase(const WaveComponent& c, double t, double n, double e) {
  return c.omega * t + c.k_north * n + c.k_east * e + c.phase;
}

// Bound on |anchored - direct| for one cos or sin. The direct value rounds its argument theta (4 operations: about
// 2 eps |theta|, and cos/sin pass that on with slope <= 1); the anchored value carries the same rounding of the
// anchor's theta, plus the rotation (4 products, 2 sums of terms <= 1: a few eps) and the Taylor remainder of
// exp(i delta) (< 0.5^16 / 16! = 7.3e-19 for |delta| <= 0.5). 8 eps (1 + |theta|) covers both with a factor 2.
double bound(double theta) { return 8.0 * std::numeric_limits<double>::epsilon() * (1.0 + std::fabs(theta)); }

struct Pose {
  double n, e;
};
// A hull on DP: slow drift of a few metres plus wave-frequency motion.
Pose pose(double t) { return {3.0 * std::sin(0.011 * t) + 0.4 * std::sin(0.9 * t), -2.0 + 0.3 * std::cos(0.8 * t)}; }

// The anchor is renewed every `every` macro steps, as the vessel does when the rotation could pass 0.25 rad.
void check_run(const Environment& env, int every) {
  const auto& comps = env.components(0);
  ASSERT_EQ(comps.size(), 100u);
  WavePhasors phasors;
  phasors.reserve(comps.size());
  std::vector<double> c(comps.size()), s(comps.size());
  std::vector<double> re(comps.size()), im(comps.size());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coef(-1e5, 1e5);
  for (std::size_t i = 0; i < comps.size(); ++i) {
    re[i] = coef(rng);
    im[i] = coef(rng);
  }
  const double h = 0.01;
  double worst = 0.0;  // largest error / bound over all checks
  double worst_eta = 0.0, worst_force = 0.0;
  for (long k = 0; k < 60000; ++k) {
    const double t0 = k * h;
    if (k % every == 0) {
      const Pose p0 = pose(t0);
      phasors.anchor(comps, t0, p0.n, p0.e);
    }
    // The points inside the step where an integrator evaluates: a few fractions of the step, the end included.
    for (double f : {0.0, 0.3, 0.5, 1.0}) {
      const double t = t0 + f * h;
      const Pose p = pose(t);
      phasors.evaluate(t, p.n, p.e, c.data(), s.data());
      double eta_bound = 0.0, force = 0.0, force_direct = 0.0, force_bound = 0.0;
      for (std::size_t i = 0; i < comps.size(); ++i) {
        const double theta = phase(comps[i], t, p.n, p.e);
        const double b = bound(theta);
        worst = std::max(worst, std::fabs(c[i] - std::cos(theta)) / b);
        worst = std::max(worst, std::fabs(s[i] - std::sin(theta)) / b);
        const double a = comps[i].amplitude;
        eta_bound += a * b;
        force += a * (re[i] * c[i] - im[i] * s[i]);
        force_direct += a * (re[i] * std::cos(theta) - im[i] * std::sin(theta));
        force_bound += a * (std::fabs(re[i]) + std::fabs(im[i])) * b;
      }
      // The elevation as the vessel computes it from the phases, against Environment::elevation (direct cos):
      // within the sum of the per-component bounds plus the rounding of a 100-term sum.
      if (k % 10 == 0) {  // (every 10th step: the direct elevation costs a cos per component)
        const double direct = env.elevation(t, p.n, p.e);
        const double sum_rounding = 100 * std::numeric_limits<double>::epsilon() * 2.5;
        worst_eta = std::max(worst_eta, std::fabs(env.elevation_from_phases(t, c.data(), nullptr) - direct) /
                                            (eta_bound + sum_rounding));
      }
      // An excitation force with coefficients of the size of the hull's RAO (1e5 N/m): the same bound, weighted.
      worst_force = std::max(worst_force, std::fabs(force - force_direct) / (force_bound + 1e-9));
    }
  }
  EXPECT_LE(worst, 1.0);
  EXPECT_LE(worst_eta, 1.0);
  EXPECT_LE(worst_force, 1.0);
  std::printf("worst error / bound: cos,sin %.3f, elevation %.3f, force %.3f\n", worst, worst_eta, worst_force);
}

}  // namespace

TEST(WavePhasors, LongCrestedJonswapOverTenMinutesWithinRoundingOfTheDirectPhase) {
  check_run(sea(WaveKind::jonswap, Spreading::long_crested), 1);
}

TEST(WavePhasors, SpreadSeaAnchoredEveryEightStepsWithinRoundingOfTheDirectPhase) {
  // 8 steps at up to 3 rad/s: rotations up to 0.24 rad plus the hull's motion, the range the vessel uses.
  check_run(sea(WaveKind::jonswap, Spreading::cos_2s), 8);
}

TEST(WavePhasors, AnchorHeldForSixteenStepsStillWithinRounding) {
  // 16 steps: rotations up to 0.48 rad, the edge of the series' range (max_delta 0.5).
  check_run(sea(WaveKind::jonswap, Spreading::long_crested), 16);
}

TEST(WavePhasors, LargeRotationsFallBackToTheDirectSineAndCosine) {
  // One second after the anchor omega dt reaches 3 rad (> max_delta): the rotation is by std::cos/std::sin of delta.
  const Environment env = sea(WaveKind::jonswap, Spreading::long_crested);
  const auto& comps = env.components(0);
  WavePhasors phasors;
  phasors.anchor(comps, 100.0, 1.0, 2.0);
  std::vector<double> c(comps.size()), s(comps.size());
  phasors.evaluate(101.0, 6.0, -3.0, c.data(), s.data());
  for (std::size_t i = 0; i < comps.size(); ++i) {
    const double theta = phase(comps[i], 101.0, 6.0, -3.0);
    EXPECT_NEAR(c[i], std::cos(theta), bound(theta));
    EXPECT_NEAR(s[i], std::sin(theta), bound(theta));
  }
}

TEST(WavePhasors, AnchorIsAPureFunctionOfItsPoint) {
  // Same anchor point, same bits: a restored run evaluates what the original run did.
  const Environment env = sea(WaveKind::jonswap, Spreading::long_crested);
  WavePhasors a, b;
  a.anchor(env.components(0), 12.34, 0.5, -0.25);
  b.anchor(env.components(0), 3.0, 9.0, 9.0);
  b.anchor(env.components(0), 12.34, 0.5, -0.25);
  EXPECT_TRUE(b.anchored_at(12.34, 0.5, -0.25, 0));
  EXPECT_FALSE(b.anchored_at(12.34, 0.5, -0.26, 0));
  std::vector<double> ca(100), sa(100), cb(100), sb(100);
  a.evaluate(12.345, 0.51, -0.24, ca.data(), sa.data());
  b.evaluate(12.345, 0.51, -0.24, cb.data(), sb.data());
  EXPECT_EQ(ca, cb);
  EXPECT_EQ(sa, sb);
}
