#include "marops/models/hydro/section_bem.hpp"

#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "marops/core/error.hpp"
#include "marops/core/math/constants.hpp"
#include "marops/models/hydro/green_function.hpp"
#include "marops/models/hydro/special_functions.hpp"

namespace marops::models::hydro {

namespace {
using cd = std::complex<double>;

// Gauss points of the rule on a panel: (y, z, weight * length).
std::vector<Eigen::Vector3d> panel_gauss(const Eigen::Vector2d& a, const Eigen::Vector2d& b, int points) {
  const GaussRule& rule = gauss_legendre(points);
  const double half = 0.5 * (b - a).norm();
  std::vector<Eigen::Vector3d> out;
  for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
    const Eigen::Vector2d q = 0.5 * (a + b) + 0.5 * rule.nodes[k] * (b - a);
    out.emplace_back(q.x(), q.y(), rule.weights[k] * half);
  }
  return out;
}

Eigen::Vector2d mirror_y(const Eigen::Vector2d& p) { return {-p.x(), p.y()}; }
Eigen::Vector2d mirror_z(const Eigen::Vector2d& p) { return {p.x(), -p.y()}; }

}  // namespace

struct SectionBem::Influence {
  std::array<Eigen::MatrixXcd, 2> value;   // all collocation points x all sources
  std::array<Eigen::MatrixXcd, 2> normal;  // contour collocation points x all sources
};

SectionBem::SectionBem(SectionContour contour, double rho, double g, BemOptions options)
    : contour_(std::move(contour)), rho_(rho), g_(g), options_(options), panels_(contour_.panels()) {
  if (!(rho_ > 0.0) || !(g_ > 0.0)) {
    throw_config("section hydrodynamics: rho and g must be > 0, got rho = " + std::to_string(rho_) +
                 ", g = " + std::to_string(g_));
  }
  n_body_ = static_cast<int>(panels_.size());
  if (options_.irregular_frequency_lid) {
    double mean = 0.0;
    for (const auto& p : panels_) mean += p.length;
    mean /= n_body_;
    const double b = contour_.half_beam();
    const int m = std::max(2, static_cast<int>(std::ceil(b / (options_.lid_panel_ratio * mean))));
    for (int k = 0; k < m; ++k) {
      Panel p;
      p.start = {b * k / m, 0.0};
      p.end = {b * (k + 1) / m, 0.0};
      p.midpoint = 0.5 * (p.start + p.end);
      p.normal = {0.0, 1.0};
      p.length = b / m;
      lid_.push_back(p);
    }
  }
  sources_ = panels_;
  sources_.insert(sources_.end(), lid_.begin(), lid_.end());
  n_all_ = static_cast<int>(sources_.size());

  for (int m = 0; m < 2; ++m) {
    log1_value_[m].resize(n_all_, n_all_);
    log2_value_[m].resize(n_all_, n_all_);
    log1_normal_[m].resize(n_all_, n_all_);
    log2_normal_[m].resize(n_all_, n_all_);
    near_[m].resize(n_all_, n_all_);
    gauss_near_[m].resize(static_cast<std::size_t>(n_all_));
    gauss_mid_[m].resize(static_cast<std::size_t>(n_all_));
    gauss_far_[m].resize(static_cast<std::size_t>(n_all_));
    for (int j = 0; j < n_all_; ++j) {
      const Panel& s = sources_[static_cast<std::size_t>(j)];
      const Eigen::Vector2d a = m == 0 ? s.start : mirror_y(s.start);
      const Eigen::Vector2d b = m == 0 ? s.end : mirror_y(s.end);
      const Eigen::Vector2d ai = mirror_z(a);
      const Eigen::Vector2d bi = mirror_z(b);
      gauss_near_[m][static_cast<std::size_t>(j)] = panel_gauss(a, b, 8);
      gauss_mid_[m][static_cast<std::size_t>(j)] = panel_gauss(a, b, 4);
      gauss_far_[m][static_cast<std::size_t>(j)] = panel_gauss(a, b, 2);
      for (int i = 0; i < n_all_; ++i) {
        const Panel& c = sources_[static_cast<std::size_t>(i)];
        const Eigen::Vector2d p = c.midpoint;
        const auto l1 = log_segment_integral(p.x(), p.y(), a.x(), a.y(), b.x(), b.y());
        const auto l2 = log_segment_integral(p.x(), p.y(), ai.x(), ai.y(), bi.x(), bi.y());
        log1_value_[m](i, j) = l1.value;
        log2_value_[m](i, j) = l2.value;
        // Rule by distance: 8 points within 1.5 panel lengths (log-like behaviour of the regular part's gradient
        // near the free surface), 4 within 5, else 2.
        const double d = (p - 0.5 * (a + b)).norm() / s.length;
        near_[m](i, j) = d < 1.5 ? 2 : (d < 5.0 ? 1 : 0);
        log1_normal_[m](i, j) = l1.dy * c.normal.x() + l1.dz * c.normal.y();
        log2_normal_[m](i, j) = l2.dy * c.normal.x() + l2.dz * c.normal.y();
      }
    }
  }
  // Self terms: on the contour the limit from the fluid side of the normal derivative of the single layer; on the lid
  // the limit from below (inside the section) of d/dz, where source and image coincide (-pi each).
  for (int i = 0; i < n_body_; ++i) log1_normal_[0](i, i) = math::pi;
  for (int i = n_body_; i < n_all_; ++i) {
    log1_normal_[0](i, i) = -math::pi;
    log2_normal_[0](i, i) = -math::pi;
  }
}

Eigen::Vector3d SectionBem::normal_modes(const Panel& p) const {
  const double y = p.midpoint.x();
  const double z = p.midpoint.y();
  return {p.normal.x(), p.normal.y(), y * p.normal.y() - z * p.normal.x()};
}

SectionBem::Influence SectionBem::influence(double K) const {
  Influence inf;
  for (int m = 0; m < 2; ++m) {
    inf.value[m].resize(n_all_, n_all_);
    inf.normal[m].resize(n_all_, n_all_);
    for (int j = 0; j < n_all_; ++j) {
      for (int i = 0; i < n_all_; ++i) {
        const Eigen::Vector2d p = sources_[static_cast<std::size_t>(i)].midpoint;
        const auto js = static_cast<std::size_t>(j);
        const int rule = near_[m](i, j);
        const auto& pts = rule == 2 ? gauss_near_[m][js] : (rule == 1 ? gauss_mid_[m][js] : gauss_far_[m][js]);
        cd v = 0.0;
        cd dy = 0.0;
        cd dz = 0.0;
        for (const auto& q : pts) {
          const GreenValue gv = green_regular_part(K, p.x(), p.y(), q.x(), q.y());
          v += q.z() * gv.value;
          dy += q.z() * gv.dy;
          dz += q.z() * gv.dz;
        }
        inf.value[m](i, j) = log1_value_[m](i, j) + log2_value_[m](i, j) + v;
        const Eigen::Vector2d& n = sources_[static_cast<std::size_t>(i)].normal;
        inf.normal[m](i, j) = log1_normal_[m](i, j) + log2_normal_[m](i, j) + dy * n.x() + dz * n.y();
      }
    }
  }
  return inf;
}

namespace {

// The symmetric (sign +1) or antisymmetric (-1) system: the normal velocity on the contour, d phi / dz = 0 on the lid
// (from below).
Eigen::MatrixXcd system_matrix(const std::array<Eigen::MatrixXcd, 2>& normal, double sign) {
  return normal[0] + sign * normal[1];
}

}  // namespace

RadiationSolution SectionBem::solve(double omega) const {
  if (!(omega > 0.0)) throw_usage("SectionBem::solve: omega must be > 0 rad/s, got " + std::to_string(omega));
  const double K = omega * omega / g_;
  const Influence inf = influence(K);

  Eigen::VectorXcd rhs_sym = Eigen::VectorXcd::Zero(n_all_);
  Eigen::MatrixXcd rhs_anti = Eigen::MatrixXcd::Zero(n_all_, 2);
  for (int i = 0; i < n_body_; ++i) {
    const Eigen::Vector3d n = normal_modes(panels_[static_cast<std::size_t>(i)]);
    rhs_sym(i) = n(kHeave);
    rhs_anti(i, 0) = n(kSway);
    rhs_anti(i, 1) = n(kRoll);
  }
  const Eigen::VectorXcd sigma_sym = system_matrix(inf.normal, 1.0).partialPivLu().solve(rhs_sym);
  const Eigen::MatrixXcd sigma_anti = system_matrix(inf.normal, -1.0).partialPivLu().solve(rhs_anti);

  RadiationSolution out;
  out.potential.resize(n_body_, 3);
  out.potential.col(kHeave) = (inf.value[0] + inf.value[1]).topRows(n_body_) * sigma_sym;
  const Eigen::MatrixXcd phi_anti = (inf.value[0] - inf.value[1]).topRows(n_body_) * sigma_anti;
  out.potential.col(kSway) = phi_anti.col(0);
  out.potential.col(kRoll) = phi_anti.col(1);

  // Pressure integrals over both halves: P_ij = int phi_j n_i dl (midpoint rule on each panel).
  Eigen::Matrix3cd P = Eigen::Matrix3cd::Zero();
  for (int i = 0; i < n_body_; ++i) {
    const Panel& p = panels_[static_cast<std::size_t>(i)];
    const Eigen::Vector3d n = normal_modes(p);
    for (int r : {kSway, kRoll}) {
      for (int c : {kSway, kRoll}) P(r, c) += 2.0 * out.potential(i, c) * n(r) * p.length;
    }
    P(kHeave, kHeave) += 2.0 * out.potential(i, kHeave) * n(kHeave) * p.length;
  }
  out.coefficients.omega = omega;
  out.coefficients.added_mass = -rho_ * P.real();
  out.coefficients.damping = rho_ * omega * P.imag();

  // Far field: G -> 2 pi i e^{K(z + zeta)} e^{-+ i K (y - eta)} for y -> +-inf.
  out.far_field.setZero();
  for (int j = 0; j < n_all_; ++j) {
    for (int m = 0; m < 2; ++m) {
      cd plus = 0.0;
      cd minus = 0.0;
      for (const auto& q : gauss_far_[m][static_cast<std::size_t>(j)]) {
        plus += q.z() * std::exp(cd(K * q.y(), K * q.x()));
        minus += q.z() * std::exp(cd(K * q.y(), -K * q.x()));
      }
      const double anti = m == 0 ? 1.0 : -1.0;
      out.far_field(kHeave, 0) += 2.0 * math::pi * kI * sigma_sym(j) * plus;
      out.far_field(kHeave, 1) += 2.0 * math::pi * kI * sigma_sym(j) * minus;
      for (int c = 0; c < 2; ++c) {
        const int mode = c == 0 ? kSway : kRoll;
        out.far_field(mode, 0) += 2.0 * math::pi * kI * anti * sigma_anti(j, c) * plus;
        out.far_field(mode, 1) += 2.0 * math::pi * kI * anti * sigma_anti(j, c) * minus;
      }
    }
  }
  return out;
}

namespace {

// Added mass of the rigid-lid limits: sign_image -1 for phi = 0 on z = 0 (omega -> inf), +1 for d phi / dz = 0.
Eigen::Matrix3d limit_added_mass(const std::vector<Panel>& panels, const std::array<Eigen::MatrixXd, 2>& l1v,
                                 const std::array<Eigen::MatrixXd, 2>& l2v, const std::array<Eigen::MatrixXd, 2>& l1n,
                                 const std::array<Eigen::MatrixXd, 2>& l2n, double sign_image, double rho,
                                 bool with_heave) {
  const auto n = static_cast<Eigen::Index>(panels.size());
  Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
  Eigen::MatrixXd rhs(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Panel& p = panels[static_cast<std::size_t>(i)];
    rhs(i, kSway) = p.normal.x();
    rhs(i, kHeave) = p.normal.y();
    rhs(i, kRoll) = p.midpoint.x() * p.normal.y() - p.midpoint.y() * p.normal.x();
  }
  for (double sym : {1.0, -1.0}) {
    if (sym > 0.0 && !with_heave) continue;
    const Eigen::MatrixXd v = (l1v[0] + sign_image * l2v[0] + sym * (l1v[1] + sign_image * l2v[1])).topLeftCorner(n, n);
    const Eigen::MatrixXd a = (l1n[0] + sign_image * l2n[0] + sym * (l1n[1] + sign_image * l2n[1])).topLeftCorner(n, n);
    const std::vector<int> modes = sym > 0.0 ? std::vector<int>{kHeave} : std::vector<int>{kSway, kRoll};
    Eigen::MatrixXd r(n, static_cast<Eigen::Index>(modes.size()));
    for (std::size_t k = 0; k < modes.size(); ++k) r.col(static_cast<Eigen::Index>(k)) = rhs.col(modes[k]);
    const Eigen::MatrixXd phi = v * a.partialPivLu().solve(r);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Panel& p = panels[static_cast<std::size_t>(i)];
      for (std::size_t rr = 0; rr < modes.size(); ++rr) {
        for (std::size_t cc = 0; cc < modes.size(); ++cc) {
          P(modes[rr], modes[cc]) += 2.0 * phi(i, static_cast<Eigen::Index>(cc)) * rhs(i, modes[rr]) * p.length;
        }
      }
    }
  }
  Eigen::Matrix3d a = -rho * P;
  if (!with_heave) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    a.row(kHeave).setConstant(nan);
    a.col(kHeave).setConstant(nan);
  }
  return a;
}

}  // namespace

Eigen::Matrix3d SectionBem::infinite_frequency_added_mass() const {
  return limit_added_mass(panels_, log1_value_, log2_value_, log1_normal_, log2_normal_, -1.0, rho_, true);
}

Eigen::Matrix3d SectionBem::zero_frequency_added_mass() const {
  return limit_added_mass(panels_, log1_value_, log2_value_, log1_normal_, log2_normal_, 1.0, rho_, false);
}

SectionExcitation SectionBem::excitation(const RadiationSolution& radiation, double sin_beta) const {
  return excitation(radiation, radiation.coefficients.omega, sin_beta);
}

SectionExcitation SectionBem::excitation(const RadiationSolution& radiation, double omega_wave,
                                         double sin_beta) const {
  const double omega_e = radiation.coefficients.omega;
  const double K = omega_wave * omega_wave / g_;
  SectionExcitation out;
  for (int i = 0; i < n_body_; ++i) {
    const Panel& p = panels_[static_cast<std::size_t>(i)];
    for (double side : {1.0, -1.0}) {
      // The mirror half: y -> -y, n_y -> -n_y, n_4 -> -n_4, phi_2 and phi_4 odd, phi_3 even.
      const Eigen::Vector3d n0 = normal_modes(p);
      const Eigen::Vector3d n(side * n0(kSway), n0(kHeave), side * n0(kRoll));
      // Two Gauss points: K times the panel length stays below 1, the 2-point error below 1e-4 of the panel's force.
      for (const auto& q : panel_gauss(p.start, p.end, 2)) {
        const cd wave = std::exp(cd(K * q.y(), -K * side * q.x() * sin_beta));
        const Eigen::Vector3d nq(n(kSway), n(kHeave), side * (q.x() * p.normal.y() - q.y() * p.normal.x()));
        for (int k = 0; k < 3; ++k) out.froude_krylov(k) += -rho_ * g_ * q.z() * wave * nq(k);
      }
      const cd wave = std::exp(cd(K * p.midpoint.y(), -K * side * p.midpoint.x() * sin_beta));
      const cd dphi0_dn_factor = wave * cd(n(kHeave), -sin_beta * n(kSway));
      const Eigen::Vector3cd phi(side * radiation.potential(i, kSway), radiation.potential(i, kHeave),
                                 side * radiation.potential(i, kRoll));
      for (int k = 0; k < 3; ++k)
        out.diffraction(k) += rho_ * omega_e * omega_wave * phi(k) * dphi0_dn_factor * p.length;
    }
  }
  return out;
}

Eigen::Vector3cd SectionBem::diffraction_excitation_direct(double omega) const {
  if (!(omega > 0.0)) throw_usage("SectionBem: omega must be > 0 rad/s, got " + std::to_string(omega));
  const double K = omega * omega / g_;
  const Influence inf = influence(K);
  // Incident phi_0 = (i g / omega) e^{Kz} e^{-iKy} = symmetric (i g / omega) e^{Kz} cos Ky + antisymmetric
  // (g / omega) e^{Kz} sin Ky; the scattered potential cancels its normal derivative on the contour.
  Eigen::VectorXcd rhs_sym = Eigen::VectorXcd::Zero(n_all_);
  Eigen::VectorXcd rhs_anti = Eigen::VectorXcd::Zero(n_all_);
  for (int i = 0; i < n_body_; ++i) {
    const Panel& p = panels_[static_cast<std::size_t>(i)];
    const double y = p.midpoint.x();
    const double e = std::exp(K * p.midpoint.y());
    const double c = std::cos(K * y);
    const double s = std::sin(K * y);
    rhs_sym(i) = -kI * (g_ / omega) * K * e * (-s * p.normal.x() + c * p.normal.y());
    rhs_anti(i) = -(g_ / omega) * K * e * (c * p.normal.x() + s * p.normal.y());
  }
  const Eigen::VectorXcd sigma_sym = system_matrix(inf.normal, 1.0).partialPivLu().solve(rhs_sym);
  const Eigen::VectorXcd sigma_anti = system_matrix(inf.normal, -1.0).partialPivLu().solve(rhs_anti);
  const Eigen::VectorXcd phi_sym = (inf.value[0] + inf.value[1]).topRows(n_body_) * sigma_sym;
  const Eigen::VectorXcd phi_anti = (inf.value[0] - inf.value[1]).topRows(n_body_) * sigma_anti;
  Eigen::Vector3cd force = Eigen::Vector3cd::Zero();
  for (int i = 0; i < n_body_; ++i) {
    const Panel& p = panels_[static_cast<std::size_t>(i)];
    const Eigen::Vector3d n = normal_modes(p);
    // Scattered part by the midpoint rule; incident part with Gauss points.
    force(kHeave) += 2.0 * kI * omega * rho_ * phi_sym(i) * n(kHeave) * p.length;
    force(kSway) += 2.0 * kI * omega * rho_ * phi_anti(i) * n(kSway) * p.length;
    force(kRoll) += 2.0 * kI * omega * rho_ * phi_anti(i) * n(kRoll) * p.length;
    for (const auto& q : panel_gauss(p.start, p.end, 4)) {
      const double e = std::exp(K * q.y());
      const cd phi0_sym = kI * (g_ / omega) * e * std::cos(K * q.x());
      const cd phi0_anti = (g_ / omega) * e * std::sin(K * q.x());
      const double n4 = q.x() * p.normal.y() - q.y() * p.normal.x();
      force(kHeave) += 2.0 * kI * omega * rho_ * phi0_sym * p.normal.y() * q.z();
      force(kSway) += 2.0 * kI * omega * rho_ * phi0_anti * p.normal.x() * q.z();
      force(kRoll) += 2.0 * kI * omega * rho_ * phi0_anti * n4 * q.z();
    }
  }
  return force;
}

}  // namespace marops::models::hydro
