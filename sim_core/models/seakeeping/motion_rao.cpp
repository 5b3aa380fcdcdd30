#include "marops/models/seakeeping/motion_rao.hpp"

#include <Eigen/Dense>
#include <cstdio>
#include <string>

#include "marops/core/error.hpp"

namespace marops::models::seakeeping {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& r) {
  Eigen::Matrix3d s;
  s << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  return s;
}

}  // namespace

Matrix6d rigid_body_mass_matrix(double mass_kg, const Eigen::Vector3d& r, const Eigen::Matrix3d& inertia_cg) {
  const Eigen::Matrix3d s = skew(r);
  Matrix6d m;
  m.topLeftCorner<3, 3>() = mass_kg * Eigen::Matrix3d::Identity();
  m.topRightCorner<3, 3>() = -mass_kg * s;
  m.bottomLeftCorner<3, 3>() = mass_kg * s;
  m.bottomRightCorner<3, 3>() = inertia_cg - mass_kg * s * s;
  return m;
}

Vector6cd solve_motion(double w, const Matrix6d& mass, const Matrix6d& added_mass, const Matrix6d& damping,
                       const Matrix6d& restoring, const Vector6cd& force) {
  using Matrix6cd = Eigen::Matrix<std::complex<double>, 6, 6>;
  const Matrix6cd h = (-w * w * (mass + added_mass) + restoring).cast<std::complex<double>>() +
                      std::complex<double>(0.0, w) * damping.cast<std::complex<double>>();
  Eigen::FullPivLU<Matrix6cd> lu(h);
  if (!lu.isInvertible()) {
    char buf[120];
    std::snprintf(buf, sizeof buf, "motion RAO: the equations of motion are singular at w = %.6g rad/s", w);
    throw_model(buf);
  }
  return lu.solve(force);
}

std::vector<Vector6cd> motion_raos(const HydroDatabase& db, const Matrix6d& mass, const Matrix6d& viscous_damping) {
  db.validate("for motion RAOs");
  // At speed the radiation coefficients are tabulated against the encounter frequency, the excitation against the
  // wave frequency: a strip-theory database at speed carries its RAOs (hydro/hull_database.hpp).
  if (db.forward_speed_m_s != 0.0)
    throw_usage("motion RAOs: the database is for a forward speed of " + std::to_string(db.forward_speed_m_s) +
                " m/s; this function solves zero-speed databases only");
  std::vector<Vector6cd> out(db.excitation.size());
  for (std::size_t f = 0; f < db.frequency_count(); ++f)
    for (std::size_t h = 0; h < db.heading_count(); ++h)
      out[db.at(h, f)] = solve_motion(db.frequencies_rad_s[f], mass, db.added_mass[f], db.damping[f] + viscous_damping,
                                      db.restoring, db.excitation[db.at(h, f)]);
  return out;
}

}  // namespace marops::models::seakeeping
