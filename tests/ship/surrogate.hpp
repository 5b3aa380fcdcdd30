#pragma once
// A 3-DOF low-frequency vessel written independently of the models under test (Fossen 2011, eq. 7.18 without
// Coriolis): eta_dot = R(psi) nu, M nu_dot = -D nu + tau + R(psi)^T w, with w a constant NED disturbance (N, N, N m).
// Gunnerus numbers from physics.md. Classical RK4 with tau and w held over a step.
#include <array>
#include <cmath>

namespace marops::test {

struct Surrogate3Dof {
  std::array<double, 3> m{574128.0 + 4.07e4, 574128.0 + 2.03e5, 574128.0 * 8.475 * 8.475 + 1.85e7};
  std::array<double, 3> d{2.24e4, 1.11e5, 9.75e6};
  std::array<double, 6> x{};  // north, east, psi, u, v, r
  std::array<double, 3> tau{}, w{};

  std::array<double, 6> rhs(const std::array<double, 6>& s) const {
    const double c = std::cos(s[2]), sn = std::sin(s[2]);
    const double wb[3] = {c * w[0] + sn * w[1], -sn * w[0] + c * w[1], w[2]};
    return {c * s[3] - sn * s[4], sn * s[3] + c * s[4], s[5],
            (-d[0] * s[3] + tau[0] + wb[0]) / m[0], (-d[1] * s[4] + tau[1] + wb[1]) / m[1],
            (-d[2] * s[5] + tau[2] + wb[2]) / m[2]};
  }
  void step(double h) {
    auto add = [](const std::array<double, 6>& a, const std::array<double, 6>& b, double f) {
      std::array<double, 6> r{};
      for (int i = 0; i < 6; ++i) r[i] = a[i] + f * b[i];
      return r;
    };
    const auto k1 = rhs(x), k2 = rhs(add(x, k1, 0.5 * h)), k3 = rhs(add(x, k2, 0.5 * h)), k4 = rhs(add(x, k3, h));
    for (int i = 0; i < 6; ++i) x[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
};

}  // namespace marops::test
