#include "marops/models/hydro/multipole.hpp"

#include <cmath>
#include <vector>

#include <Eigen/QR>

#include "marops/core/error.hpp"
#include "marops/models/hydro/special_functions.hpp"
#include "marops/core/math/constants.hpp"

namespace marops::models::hydro {

namespace {
constexpr double kGamma = 0.57721566490153286061;
using cd = std::complex<double>;

// e^Z E1(Z) by its power series alone (A&S 5.1.11); the multipole method only needs |Z| up to a few.
cd exp_e1_power_series(cd Z) {
  cd term = 1.0;
  cd sum = 0.0;
  for (int n = 1; n < 300; ++n) {
    term *= -Z / static_cast<double>(n);
    sum += term / static_cast<double>(n);
    if (std::abs(term) < 1e-18 * std::abs(sum)) break;
  }
  return std::exp(Z) * (-kGamma - std::log(Z) - sum);
}

// Value and gradient (time-complex) of a harmonic function at a point of the physical plane.
struct Field {
  cd value;
  cd dy;
  cd dz;
};

// Wave source at the origin, G_s = -2 PV int e^{kz} cos(ky) / (k - K) dk + 2 pi i e^{Kz} cos(Ky), with
// PV = Re[F] - pi e^{Kz} sin(K y), F = e^Z E1(Z), Z = K (z + i y), y > 0 (Wehausen & Laitone 1960, sec. 13). With
// dipole = true its y-derivative, the wave dipole.
Field wave_singularity(double K, double y, double z, bool dipole) {
  const cd Z(K * z, K * y);
  const cd F = exp_e1_power_series(Z);
  const cd F1 = F - 1.0 / Z;        // dF/dZ
  const cd F2 = F1 + 1.0 / (Z * Z);  // d2F/dZ2
  const double e = std::exp(K * z);
  const double s = std::sin(K * y);
  const double c = std::cos(K * y);
  Field f;
  if (!dipole) {
    f.value = -2.0 * (F.real() - math::pi * e * s) + 2.0 * math::pi * kI * e * c;
    f.dy = -2.0 * (-K * F1.imag() - math::pi * K * e * c) - 2.0 * math::pi * kI * K * e * s;
    f.dz = -2.0 * (K * F1.real() - math::pi * K * e * s) + 2.0 * math::pi * kI * K * e * c;
  } else {
    f.value = -2.0 * (-K * F1.imag() - math::pi * K * e * c) - 2.0 * math::pi * kI * K * e * s;
    f.dy = -2.0 * (-K * K * F2.real() + math::pi * K * K * e * s) - 2.0 * math::pi * kI * K * K * e * c;
    f.dz = -2.0 * (-K * K * F2.imag() - math::pi * K * K * e * c) - 2.0 * math::pi * kI * K * K * e * s;
  }
  return f;
}

// The multipole Re f(zeta) satisfying the free-surface condition (derivation in the docs):
// symmetric   f_m = zeta^{-2m} + K M [zeta^{-(2m-1)}/(2m-1) + a1 zeta^{-(2m+1)}/(2m+1) - 3 a3 zeta^{-(2m+3)}/(2m+3)],
// antisymm.   f_m = i (zeta^{-(2m+1)} + K M [zeta^{-2m}/(2m) + a1 zeta^{-(2m+2)}/(2m+2) - 3 a3 zeta^{-(2m+4)}/(2m+4)]).
// Returns f and df/dzeta.
std::pair<cd, cd> multipole(const LewisSection& l, double K, int m, bool symmetric, cd zeta) {
  const double km = K * l.scale;
  const int lead = symmetric ? 2 * m : 2 * m + 1;
  const int p0 = lead - 1;
  const std::array<std::pair<int, double>, 4> terms = {
      std::pair<int, double>{lead, 1.0},
      {p0, km / p0},
      {p0 + 2, km * l.a1 / (p0 + 2)},
      {p0 + 4, -3.0 * km * l.a3 / (p0 + 4)}};
  cd f = 0.0;
  cd df = 0.0;
  for (const auto& [n, coef] : terms) {
    const cd zn = std::pow(zeta, -n);
    f += coef * zn;
    df += -coef * static_cast<double>(n) * zn / zeta;
  }
  if (!symmetric) {
    f *= kI;
    df *= kI;
  }
  return {f, df};
}

}  // namespace

MultipoleSolution lewis_multipole(const LewisSection& l, double omega, double rho, double g, MultipoleOptions options) {
  if (!(omega > 0.0)) throw_usage("lewis_multipole: omega must be > 0 rad/s, got " + std::to_string(omega));
  const double K = omega * omega / g;
  const int nt = options.terms;
  const int nc = options.collocation;

  // Body point, outward normal (n_y + i n_z), dw/dzeta and |dw/dtheta| at theta.
  struct BodyPoint {
    double y, z;
    cd normal;
    cd dw;
    double ds;
    cd zeta;
  };
  auto body = [&](double theta) {
    BodyPoint b;
    b.zeta = std::polar(1.0, theta);
    const cd w = -kI * l.scale * (b.zeta - l.a1 / b.zeta + l.a3 / std::pow(b.zeta, 3));
    b.dw = -kI * l.scale * (1.0 + l.a1 / (b.zeta * b.zeta) - 3.0 * l.a3 / std::pow(b.zeta, 4));
    b.y = w.real();
    b.z = w.imag();
    b.normal = b.dw * b.zeta / std::abs(b.dw * b.zeta);
    b.ds = std::abs(b.dw);
    return b;
  };
  // Basis j (0 = wave term, 1..nt = multipoles): value and normal derivative at a body point.
  auto basis = [&](const BodyPoint& b, int j, bool symmetric) -> std::pair<cd, cd> {
    if (j == 0) {
      const Field f = wave_singularity(K, b.y, b.z, !symmetric);
      return {f.value, f.dy * b.normal.real() + f.dz * b.normal.imag()};
    }
    const auto [f, df] = multipole(l, K, j, symmetric, b.zeta);
    // Each of the real and the imaginary part of f is a real harmonic function; we use Re f (the multipoles are real).
    const cd dfdw = df / b.dw;  // = phi_y - i phi_z for phi = Re f
    return {f.real(), (dfdw * b.normal).real()};
  };

  MultipoleSolution out;
  out.coefficients.omega = omega;
  out.far_field.setZero();
  const auto& gauss_nodes = [&]() {
    // 12-point Gauss-Legendre (A&S table 25.4) on each of 8 sub-intervals of [0, pi/2].
    std::vector<std::pair<double, double>> pts;
    const double x12[6] = {0.1252334085114689, 0.3678314989981802, 0.5873179542866175,
                           0.7699026741943047, 0.9041172563704749, 0.9815606342467192};
    const double w12[6] = {0.2491470458134028, 0.2334925365383548, 0.2031674267230659,
                           0.1600783285433462, 0.1069393259953184, 0.0471753363865118};
    const int sub = 8;
    const double h = 0.5 * math::pi / sub;
    for (int s = 0; s < sub; ++s) {
      const double c = (s + 0.5) * h;
      for (int k = 0; k < 6; ++k) {
        pts.emplace_back(c - 0.5 * h * x12[k], 0.5 * h * w12[k]);
        pts.emplace_back(c + 0.5 * h * x12[k], 0.5 * h * w12[k]);
      }
    }
    return pts;
  }();

  for (bool symmetric : {true, false}) {
    const std::vector<int> modes = symmetric ? std::vector<int>{kHeave} : std::vector<int>{kSway, kRoll};
    Eigen::MatrixXcd a(nc, nt + 1);
    Eigen::MatrixXcd rhs(nc, static_cast<Eigen::Index>(modes.size()));
    for (int k = 0; k < nc; ++k) {
      const BodyPoint b = body(0.5 * math::pi * (k + 0.5) / nc);
      for (int j = 0; j <= nt; ++j) a(k, j) = basis(b, j, symmetric).second;
      const Eigen::Vector3d n(b.normal.real(), b.normal.imag(), b.y * b.normal.imag() - b.z * b.normal.real());
      for (std::size_t c = 0; c < modes.size(); ++c) rhs(k, static_cast<Eigen::Index>(c)) = n(modes[c]);
    }
    const Eigen::MatrixXcd coef = a.colPivHouseholderQr().solve(rhs);
    out.max_residual = std::max(out.max_residual, (a * coef - rhs).cwiseAbs().maxCoeff());
    // Pressure integrals over both halves.
    for (const auto& [theta, weight] : gauss_nodes) {
      const BodyPoint b = body(theta);
      const Eigen::Vector3d n(b.normal.real(), b.normal.imag(), b.y * b.normal.imag() - b.z * b.normal.real());
      Eigen::VectorXcd values(nt + 1);
      for (int j = 0; j <= nt; ++j) values(j) = basis(b, j, symmetric).first;
      for (std::size_t c = 0; c < modes.size(); ++c) {
        const cd phi = (values.transpose() * coef.col(static_cast<Eigen::Index>(c)))(0);
        for (int r : modes) {
          const cd p = 2.0 * phi * n(r) * b.ds * weight;
          out.coefficients.added_mass(r, modes[c]) += -rho * p.real();
          out.coefficients.damping(r, modes[c]) += rho * omega * p.imag();
        }
      }
    }
    // Far field of the wave term: source 2 pi i e^{Kz} e^{-iK|y|}; dipole its y-derivative.
    for (std::size_t c = 0; c < modes.size(); ++c) {
      const cd c0 = coef(0, static_cast<Eigen::Index>(c));
      out.far_field(modes[c], 0) = symmetric ? 2.0 * math::pi * kI * c0 : 2.0 * math::pi * K * c0;
      out.far_field(modes[c], 1) = symmetric ? 2.0 * math::pi * kI * c0 : -2.0 * math::pi * K * c0;
    }
  }
  return out;
}

}  // namespace marops::models::hydro
