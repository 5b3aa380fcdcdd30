#include "marops/models/hydro/special_functions.hpp"

#include <cmath>
#include <map>
#include <mutex>

#include "marops/core/error.hpp"

namespace marops::models::hydro {

namespace {

using cd = std::complex<double>;

// E1(z) = -gamma - ln z - sum_{n>=1} (-z)^n / (n n!)  (Abramowitz & Stegun 5.1.11).
cd e1_series(cd z) {
  cd term = 1.0;
  cd sum = 0.0;
  const double zr = -z.real();
  const double zi = -z.imag();
  for (int n = 1; n < 400; ++n) {
    // term *= -z / n, written out (std::complex multiplication checks for NaN and is slow).
    const double inv = 1.0 / static_cast<double>(n);
    term = cd((term.real() * zr - term.imag() * zi) * inv, (term.real() * zi + term.imag() * zr) * inv);
    const cd add = term / static_cast<double>(n);
    sum += add;
    if (std::norm(add) < 1e-34 * (std::norm(sum) + 1.0)) break;  // norm, not abs: no hypot in the loop
  }
  return -kEulerGamma - std::log(z) - sum;
}

// e^z E1(z) by the continued fraction 1/(z+1- 1/(z+3- 4/(z+5- ...))) (A&S 5.1.22), modified Lentz; Re z > 0.
cd exp_e1_continued_fraction(cd z) {
  const double tiny = 1e-300;
  cd b = z + 1.0;
  cd c = 1.0 / tiny;
  cd d = 1.0 / b;
  cd h = d;
  for (int i = 1; i < 5000; ++i) {
    const double an = -static_cast<double>(i) * static_cast<double>(i);
    b += 2.0;
    d = 1.0 / (an * d + b);
    c = b + an / c;
    const cd del = c * d;
    h *= del;
    if (std::norm(del - 1.0) < 1e-32) break;
  }
  return h;
}

// e^z E1(z) ~ (1/z) sum_n (-1)^n n! / z^n (A&S 5.1.51), truncated before the smallest term.
cd exp_e1_asymptotic(cd z) {
  cd term = 1.0 / z;
  cd sum = term;
  for (int n = 1; n < 60; ++n) {
    const cd next = term * (-static_cast<double>(n) / z);
    if (std::norm(next) >= std::norm(term)) break;
    term = next;
    sum += term;
    if (std::norm(term) < 1e-34 * std::norm(sum)) break;
  }
  return sum;
}

GaussRule make_rule(int n) {
  GaussRule rule;
  rule.nodes.resize(static_cast<std::size_t>(n));
  rule.weights.resize(static_cast<std::size_t>(n));
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < n; ++i) {
    // Newton on P_n from the Chebyshev-like first guess.
    double x = std::cos(pi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0;
      double p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      const double pn = (n == 1) ? x : p1;
      const double pnm1 = (n == 1) ? 1.0 : p0;
      dp = n * (x * pn - pnm1) / (x * x - 1.0);
      const double dx = pn / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    rule.nodes[static_cast<std::size_t>(i)] = x;
    rule.weights[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - x * x) * dp * dp);
  }
  return rule;
}

}  // namespace

std::complex<double> exp_e1(std::complex<double> z) { return exp_e1(z, std::exp(z)); }

std::complex<double> exp_e1(std::complex<double> z, std::complex<double> exp_z) {
  const double r = std::abs(z);
  if (r == 0.0) throw_usage("exp_e1: E1(z) is singular at z = 0");
  // The series loses about e^{|z| + Re z} times the machine precision (its terms reach e^{|z|}, the result is
  // e^{-Re z} / |z|): used while that stays below e^18 (1e-8 relative). The continued fraction converges fast in the
  // right half plane, the asymptotic series is exact to e^{-30} for |z| >= 30 (near the negative real axis the
  // Stokes term it misses is smaller still), the continued fraction covers what is left.
  if (r <= 4.0) return exp_z * e1_series(z);
  if (z.real() >= 0.0) return exp_e1_continued_fraction(z);
  if (r >= 30.0) return exp_e1_asymptotic(z);
  if (r + z.real() < 18.0) return exp_z * e1_series(z);
  return exp_e1_continued_fraction(z);
}

const GaussRule& gauss_legendre(int points) {
  if (points < 1) throw_usage("gauss_legendre: needs at least 1 point, got " + std::to_string(points));
  static std::mutex mutex;
  static std::map<int, GaussRule> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(points);
  if (it == cache.end()) it = cache.emplace(points, make_rule(points)).first;
  return it->second;
}

}  // namespace marops::models::hydro
