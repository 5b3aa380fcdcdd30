#include "marops/core/math/dft.hpp"

#include <cmath>
#include <cstdint>

#include <unsupported/Eigen/FFT>

#include "marops/core/error.hpp"
#include "marops/core/math/constants.hpp"

namespace marops::math {

namespace {

using Complex = std::complex<double>;

// Bluestein's chirp-z transform of a real x of any length n (see dft.hpp): the full spectrum's first n/2 + 1 bins.
std::vector<Complex> bluestein(const std::vector<double>& x) {
  const std::size_t n = x.size();
  std::size_t m = 1;
  while (m < 2 * n - 1) m <<= 1;
  // w_j = exp(-i pi j^2 / n), with j^2 reduced modulo 2 n exactly (the chirp's period).
  std::vector<Complex> w(n);
  const std::uint64_t period = 2 * static_cast<std::uint64_t>(n);
  for (std::size_t j = 0; j < n; ++j) {
    const std::uint64_t jj = (static_cast<std::uint64_t>(j) * j) % period;
    const double angle = -pi * static_cast<double>(jj) / static_cast<double>(n);
    w[j] = Complex(std::cos(angle), std::sin(angle));
  }
  std::vector<Complex> a(m, Complex(0.0, 0.0)), b(m, Complex(0.0, 0.0));
  for (std::size_t j = 0; j < n; ++j) a[j] = x[j] * w[j];
  b[0] = std::conj(w[0]);
  for (std::size_t j = 1; j < n; ++j) b[j] = b[m - j] = std::conj(w[j]);
  Eigen::FFT<double> fft;
  std::vector<Complex> fa, fb, conv;
  fft.fwd(fa, a);
  fft.fwd(fb, b);
  for (std::size_t j = 0; j < m; ++j) fa[j] *= fb[j];
  fft.inv(conv, fa);  // scaled by 1 / m
  std::vector<Complex> out(n / 2 + 1);
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = w[k] * conv[k];
  return out;
}

}  // namespace

bool is_five_smooth(std::size_t n) {
  if (n == 0) return false;
  for (std::size_t p : {2u, 3u, 5u}) {
    while (n % p == 0) n /= p;
  }
  return n == 1;
}

std::vector<Complex> real_dft(const std::vector<double>& x) {
  const std::size_t n = x.size();
  if (n == 0) return std::vector<Complex>(1, Complex(0.0, 0.0));
  if (n == 1) return std::vector<Complex>(1, Complex(x[0], 0.0));  // kissfft has no plan for a single point
  if (n > static_cast<std::size_t>(INT32_MAX / 4)) throw_usage("real_dft: a record of " + std::to_string(n) + " samples is too long");
  if (!is_five_smooth(n)) return bluestein(x);
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  std::vector<Complex> out;
  fft.fwd(out, x);
  return out;
}

}  // namespace marops::math
