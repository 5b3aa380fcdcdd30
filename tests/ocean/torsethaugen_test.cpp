// Torsethaugen two-peak spectrum and cos^n spreading against their published forms (DNV-RP-C205 (2010) 3.5.7 and
// 3.5.8.4) and normalizations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "marops/models/ocean/spectrum.hpp"
#include "marops/core/math/constants.hpp"

using namespace marops::models::ocean;

namespace {
using marops::math::pi;

// Midpoint rule on [1e-3, 60] rad/s with step 5e-4 (more than 30 points per peak width sigma wp >= 0.017 rad/s:
// relative error below 1e-5): the w^-4 tail above 60 rad/s holds (G0/48) H^2 wp^3 / 60^3 < 1e-5 of m0 for
// Tp >= 2 s, and below 1e-3 rad/s the density is exp(-10^9)-small.
double torsethaugen_m0(double hs, double tp) {
  double sum = 0.0;
  const double dw = 5e-4;
  for (double w = 1e-3 + 0.5 * dw; w < 60.0; w += dw) sum += torsethaugen_density(w, hs, tp) * dw;
  return sum;
}

// Local maxima of S on a grid of 1e-4 rad/s over [0.1, 3] rad/s.
std::vector<double> peaks(double hs, double tp) {
  std::vector<double> out;
  const double dw = 1e-4;
  for (double w = 0.1; w < 3.0; w += dw) {
    const double s = torsethaugen_density(w, hs, tp);
    if (s > torsethaugen_density(w - dw, hs, tp) && s >= torsethaugen_density(w + dw, hs, tp)) out.push_back(w);
  }
  return out;
}
}  // namespace

TEST(Torsethaugen, VarianceIsHsSquaredOver16) {
  // Each system carries H_j^2/16 with H_1^2 + H_2^2 = Hs^2; the gamma = 1 system integrates exactly (G0 = 4/Gamma(3/4)),
  // the peaked one is off by DNV's fit A_gamma = (1 + 1.1 (ln gamma)^1.19)/gamma of the N = M = 4 shape: the
  // peaked system alone integrates to +3.3 % of its H^2/16 at gamma 2..3.3, +1.4 % at 5, -1.9 % at 10 (computed
  // separately). Over Hs 1..12 m and Tp from 2 sqrt(Hs) to 25 s (gamma 1..13) the published form is therefore
  // within 3.5 % of Hs^2/16; 4 % is asserted, and the measured extremes are recorded.
  double lowest = 2.0, highest = 0.0;
  for (double hs : {1.0, 2.0, 4.0, 8.0, 12.0}) {
    for (double tp = 2.0 * std::sqrt(hs); tp <= 25.0; tp += 2.0) {
      const double ratio = torsethaugen_m0(hs, tp) / (hs * hs / 16.0);
      lowest = std::min(lowest, ratio);
      highest = std::max(highest, ratio);
      EXPECT_NEAR(ratio, 1.0, 0.04) << "Hs " << hs << " Tp " << tp;
    }
  }
  RecordProperty("m0_ratio_lowest", std::to_string(lowest));
  RecordProperty("m0_ratio_highest", std::to_string(highest));
  std::printf("Torsethaugen m0 / (Hs^2/16) over the grid: %.4f .. %.4f\n", lowest, highest);
}

TEST(Torsethaugen, SwellDominatedHasTwoPeaksAndThePrimaryAtTp) {
  // Hs 3 m, Tp 16 s > Tf = 6.6 * 3^(1/3) = 9.52 s: swell at 2 pi/16 = 0.393 rad/s, wind sea at 2 pi/(6.6 H2^(1/3)) with
  // H2 = sqrt(1 - Rs^2) Hs = 2.26 m, i.e. Tp2 = 8.66 s, 0.725 rad/s. Each system peaks exactly at its wp (d/dw of
  // w^-4 exp(-(wp/w)^4) vanishes there, the gamma factor too); the other system's slope moves the maxima by less than
  // 0.005 rad/s for the tall swell peak; the wind-sea peak sits on the falling w^-4 flank of the swell, which pulls
  // its maximum below its wp (0.693 vs 0.725 rad/s, i.e. by less than 0.05 rad/s).
  const auto p = peaks(3.0, 16.0);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NEAR(p[0], 2.0 * pi / 16.0, 0.005);
  EXPECT_LT(p[1], 2.0 * pi / 8.663);
  EXPECT_GT(p[1], 2.0 * pi / 8.663 - 0.05);
  // a wind sea near Tf is single-peaked in practice: the swell system is weak (Rw near 1)
  EXPECT_EQ(peaks(4.0, 10.0).size(), 1u);
  // global maximum at 2 pi / Tp for both regimes
  for (auto [hs, tp] : {std::pair{3.0, 16.0}, std::pair{4.0, 8.0}, std::pair{2.0, 6.0}}) {
    double best_w = 0.0, best_s = 0.0;
    for (double w = 0.1; w < 3.0; w += 1e-4) {
      const double s = torsethaugen_density(w, hs, tp);
      if (s > best_s) best_s = s, best_w = w;
    }
    EXPECT_NEAR(best_w, 2.0 * pi / tp, 0.005) << hs << " " << tp;
  }
}

TEST(Torsethaugen, MatchesThePublishedFormulaEvaluatedIndependently) {
  // Reference values: the DNV-RP-C205 (2010) 3.5.7 form written in frequency f (Hz),
  //   S(f) = sum_j Hj^2 Tpj / 16 * 3.26 A_gamma fn^-4 exp(-fn^-4) gamma^exp(-(fn - 1)^2 / (2 sigma^2)),  fn = f Tpj,
  // with the Table 1 parameters computed by hand in double precision outside this code base (Python) and divided by
  // 2 pi for rad/s. Wind-dominated Hs 4 m, Tp 8 s: Tf 10.477, eps_l 0.3824, Rw 0.8671, gamma 1.964, Tp2 12.477 s.
  // Swell-dominated Hs 3 m, Tp 16 s: Tf 9.519, eps_u 0.4186, Rs 0.6571, gamma 4.520, Tp2 8.663 s.
  // The code uses G0 = 4/Gamma(3/4) = 3.2637 where DNV prints 3.26: a factor 1.0011, so 2e-3 relative is asserted.
  struct Point {
    double hs, tp, w, s;
  };
  for (const Point& p : {Point{4, 8, 0.5, 0.6276315443124963}, Point{4, 8, 0.785, 2.168606804602839},
                         Point{4, 8, 1.2, 0.45827572537295513}, Point{3, 16, 0.3, 0.19520522551021666},
                         Point{3, 16, 0.3927, 2.072445969912002}, Point{3, 16, 0.72, 0.6292846529018263},
                         Point{3, 16, 1.5, 0.0801807379553058}}) {
    EXPECT_NEAR(torsethaugen_density(p.w, p.hs, p.tp) / p.s, 1.0, 2e-3) << p.hs << " " << p.tp << " " << p.w;
  }
  EXPECT_EQ(torsethaugen_density(0.0, 3.0, 10.0), 0.0);
  EXPECT_EQ(torsethaugen_density(1.0, 0.0, 10.0), 0.0);
}

TEST(CosN, IntegratesToOneAndEqualsCosSquaredForTwo) {
  for (double n : {1.0, 2.0, 4.0, 7.5, 20.0}) {
    double sum = 0.0, first = 0.0;
    const double d = 1e-5;
    for (double th = -pi; th < pi; th += d) {
      const double dens = spreading_density(Spreading::cos_n, th + 0.5 * d, n);
      sum += dens * d;
      first += dens * std::cos(th + 0.5 * d) * d;
    }
    // midpoint rule, smooth integrand (the kink at +-pi/2 is of order n): error below 1e-8
    EXPECT_NEAR(sum, 1.0, 1e-7) << n;
    EXPECT_NEAR(first, spreading_first_moment(Spreading::cos_n, n), 1e-7) << n;
    EXPECT_EQ(spreading_density(Spreading::cos_n, 0.5 * pi + 1e-9, n), 0.0);
  }
  for (double th : {-1.5, -0.7, 0.0, 0.3, 1.2}) {
    EXPECT_NEAR(spreading_density(Spreading::cos_n, th, 2.0), spreading_density(Spreading::cos_squared, th, 0.0),
                1e-14);
  }
  EXPECT_NEAR(spreading_first_moment(Spreading::cos_n, 2.0), 8.0 / (3.0 * pi), 1e-14);
  EXPECT_NEAR(spreading_first_moment(Spreading::cos_2s, 10.0), 10.0 / 11.0, 1e-15);
}

TEST(CosN, SamplerCdfMatchesTheClosedForm) {
  // cos^4: CDF(theta) = 1/2 + (12 theta + 8 sin 2 theta + sin 4 theta) / (12 pi) on |theta| <= pi/2 (integrating
  // (8/(3 pi)) cos^4). The sampler inverts a 2048-interval trapezoid table: the offset at quantile u has
  // CDF(offset) = u within 1e-5 (the linear interpolation of a smooth CDF with step pi/2048).
  const SpreadingSampler sampler(Spreading::cos_n, 4.0);
  const auto cdf = [](double th) { return 0.5 + (12.0 * th + 8.0 * std::sin(2.0 * th) + std::sin(4.0 * th)) / (12.0 * pi); };
  for (double u = 0.0005; u < 1.0; u += 0.0173) {
    const double th = sampler.offset(u);
    EXPECT_LE(std::fabs(th), 0.5 * pi);
    EXPECT_NEAR(cdf(th), u, 1e-5) << u;
  }
  // the density and its cos^4 closed form agree too
  EXPECT_NEAR(spreading_density(Spreading::cos_n, 0.4, 4.0), 8.0 / (3.0 * pi) * std::pow(std::cos(0.4), 4), 1e-14);
}
