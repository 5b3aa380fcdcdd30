#pragma once
// What the FMI 1.0 test FMU Dahlquist1 (test_fmus/fmi1_test_fmu.cpp) computes: x' = k x by forward Euler over each
// communication step h, x_n = x0 (1 + k h)^n exactly in real arithmetic, and how close its doubles must come.
//
// Each step, x + h (k x), rounds three times (below 3 * 2^-53 relative), so after n <= 100 steps the double is within
// 100 * 3 * 2^-53 ~ 3.3e-14 relative of x0 (1 + k h)^n (std::pow adds an ulp or so): `relative_tolerance` 1e-12
// leaves room. Against the closed form x0 e^{k t}: with a = e^{k h}, b = 1 + k h and -1 < k h <= 0, 0 < b <= a <= 1 and
// a - b <= (k h)^2 / 2, so |a^n - b^n| <= n (a - b) <= t h k^2 / 2 (t = n h): the Euler error bound `euler_bound`.
#include <cmath>

namespace fmu_test {

struct Decay {
  double x0, k, h_s;
  static constexpr double relative_tolerance = 1e-12;
  double discrete(int n) const { return x0 * std::pow(1.0 + k * h_s, n); }
  double closed_form(int n) const { return x0 * std::exp(k * n * h_s); }
  double euler_bound(int n) const { return std::abs(x0) * (n * h_s) * h_s * k * k / 2.0; }
};

}  // namespace fmu_test
