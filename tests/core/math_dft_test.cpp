// The real DFT (Eigen's FFT for 5-smooth lengths, Bluestein otherwise) against the definition.
#include "marops/core/math/dft.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "marops/core/math/constants.hpp"

namespace {

using marops::math::real_dft;

// The definition, accumulated in long double with the angle reduced exactly (k n mod N): an independent reference
// whose own error (~1e-19 relative per term) is negligible against the tolerance below.
std::vector<std::complex<long double>> direct_dft(const std::vector<double>& x) {
  const std::size_t n = x.size();
  const long double two_pi = 6.283185307179586476925286766559L;
  std::vector<std::complex<long double>> twiddle(n);  // exp(-i 2 pi m / N), m = k n mod N
  for (std::size_t m = 0; m < n; ++m) {
    const long double a = -two_pi * static_cast<long double>(m) / static_cast<long double>(n);
    twiddle[m] = std::complex<long double>(std::cos(a), std::sin(a));
  }
  std::vector<std::complex<long double>> out(n / 2 + 1);
  for (std::size_t k = 0; k < out.size(); ++k) {
    for (std::size_t j = 0; j < n; ++j) out[k] += static_cast<long double>(x[j]) * twiddle[(k * j) % n];
  }
  return out;
}

std::vector<double> noise(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> x(n);
  for (auto& v : x) v = static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5;
  return x;
}

// An FFT's round-off grows like eps log N times the norm of the data (|x_n| <= 0.5, so ||x|| <= 0.5 sqrt N); Bluestein
// adds two transforms of length M < 4N. 1e-12 sqrt(N) is about 1e3 eps log2(4N) ||x||, well above that and well below
// any wrong bin (whose error would be of order |X_k| ~ 0.3 sqrt N).
void expect_matches_definition(std::size_t n) {
  const auto x = noise(n, 7 + n);
  const auto a = real_dft(x);
  const auto b = direct_dft(x);
  ASSERT_EQ(a.size(), n / 2 + 1) << n;
  const double tol = 1e-12 * std::sqrt(static_cast<double>(n));
  for (std::size_t k = 0; k < a.size(); ++k) {
    const std::complex<double> ref(static_cast<double>(b[k].real()), static_cast<double>(b[k].imag()));
    EXPECT_LT(std::abs(a[k] - ref), tol) << "n " << n << " k " << k;
  }
}

TEST(Dft, FiveSmoothLengthsUseEigensFft) {
  for (std::size_t n : {1u, 2u, 3u, 4u, 5u, 6u, 8u, 15u, 45u, 256u, 1000u, 1024u, 3600u}) {
    EXPECT_TRUE(marops::math::is_five_smooth(n)) << n;
    expect_matches_definition(n);
  }
}

TEST(Dft, PrimeLengthsUseBluestein) {
  for (std::size_t n : {7u, 37u, 1009u, 4093u}) {
    EXPECT_FALSE(marops::math::is_five_smooth(n)) << n;
    expect_matches_definition(n);
  }
}

TEST(Dft, OtherCompositeLengths) {
  for (std::size_t n : {14u, 154u, 2002u, 3599u /* 59 * 61 */}) expect_matches_definition(n);
}

TEST(Dft, SmallCasesByHand) {
  EXPECT_EQ(real_dft({}).size(), 1u);
  const auto one = real_dft({2.5});
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0], std::complex<double>(2.5, 0.0));
  // x = (1, 0, -1, 0): X_0 = 0, X_1 = 2, X_2 = 0.
  const auto four = real_dft({1.0, 0.0, -1.0, 0.0});
  ASSERT_EQ(four.size(), 3u);
  EXPECT_NEAR(std::abs(four[0]), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(four[1] - std::complex<double>(2.0, 0.0)), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(four[2]), 0.0, 1e-15);
  // A pure cosine on bin 3 of a prime length 11: X_3 = N/2, the rest 0 (to round-off of 11 terms, 1e-13).
  std::vector<double> c(11);
  for (std::size_t j = 0; j < c.size(); ++j) c[j] = std::cos(2.0 * marops::math::pi * 3.0 * static_cast<double>(j) / 11.0);
  const auto X = real_dft(c);
  for (std::size_t k = 0; k < X.size(); ++k) EXPECT_NEAR(std::abs(X[k]), k == 3 ? 5.5 : 0.0, 1e-13) << k;
}

TEST(Dft, FiveSmooth) {
  EXPECT_FALSE(marops::math::is_five_smooth(0));
  EXPECT_TRUE(marops::math::is_five_smooth(36000));  // 2^5 3^2 5^3
  EXPECT_FALSE(marops::math::is_five_smooth(36007));  // prime
  EXPECT_FALSE(marops::math::is_five_smooth(7 * 1024));
}

}  // namespace
