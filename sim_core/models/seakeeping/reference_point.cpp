#include "marops/models/seakeeping/reference_point.hpp"
#include "marops/core/math/constants.hpp"

#include <cmath>

namespace marops::models::seakeeping {
namespace {

using math::pi;

Matrix6d transfer(const Eigen::Vector3d& d) {
  Eigen::Matrix3d s;
  s << 0.0, -d.z(), d.y(), d.z(), 0.0, -d.x(), -d.y(), d.x(), 0.0;
  Matrix6d t = Matrix6d::Identity();
  t.topRightCorner<3, 3>() = -s;
  return t;
}

}  // namespace

HydroDatabase move_reference_point(const HydroDatabase& db, const Eigen::Vector3d& new_point_m) {
  db.validate("to move to a new reference point");
  const Eigen::Vector3d p = db.reference_point_m - new_point_m;
  const Eigen::Vector3d d(p.x(), p.y(), -p.z());  // z up from the baseline -> body z down
  const Matrix6d t = transfer(d);
  const Matrix6d tt = t.transpose();
  HydroDatabase out = db;
  out.reference_point_m = new_point_m;
  out.restoring = tt * db.restoring * t;
  if (db.added_mass_zero) out.added_mass_zero = Matrix6d(tt * *db.added_mass_zero * t);
  if (db.added_mass_infinite) out.added_mass_infinite = Matrix6d(tt * *db.added_mass_infinite * t);
  for (std::size_t f = 0; f < db.frequency_count(); ++f) {
    out.added_mass[f] = tt * db.added_mass[f] * t;
    out.damping[f] = tt * db.damping[f] * t;
  }
  for (std::size_t h = 0; h < db.heading_count(); ++h) {
    const double beta = db.headings_rad[h];
    const double along = d.x() * std::cos(beta) + d.y() * std::sin(beta);
    for (std::size_t f = 0; f < db.frequency_count(); ++f) {
      const double k = db.frequencies_rad_s[f] * db.frequencies_rad_s[f] / db.gravity_m_s2;
      const std::complex<double> shift = std::polar(1.0, -k * along);
      const std::size_t i = db.at(h, f);
      out.excitation[i] = (tt.cast<std::complex<double>>() * db.excitation[i]) * shift;
      if (!db.mean_drift.empty()) out.mean_drift[i] = tt * db.mean_drift[i];
    }
  }
  out.motion_rao.clear();
  return out;
}

HydroDatabase complete_headings_by_symmetry(const HydroDatabase& db) {
  db.validate("to complete by symmetry");
  const auto& h = db.headings_rad;
  if (h.back() > pi + 1e-9) return db;
  // Mirror every heading strictly inside (0, pi): beta' = 2 pi - beta, in increasing order after pi.
  std::vector<std::size_t> mirrored;
  for (std::size_t i = h.size(); i-- > 0;) {
    if (h[i] > 1e-9 && h[i] < pi - 1e-9) mirrored.push_back(i);
  }
  HydroDatabase out = db;
  const std::size_t nf = db.frequency_count();
  out.excitation.clear();
  out.mean_drift.clear();
  out.motion_rao.clear();
  out.headings_rad = h;
  for (std::size_t i : mirrored) out.headings_rad.push_back(2.0 * pi - h[i]);
  const double sign[6] = {1, -1, 1, -1, 1, -1};
  auto copy = [&](std::size_t src, bool flip) {
    for (std::size_t f = 0; f < nf; ++f) {
      Vector6cd x = db.excitation[db.at(src, f)];
      if (flip)
        for (int k = 0; k < 6; ++k) x[k] *= sign[k];
      out.excitation.push_back(x);
      if (!db.mean_drift.empty()) {
        Vector6d m = db.mean_drift[db.at(src, f)];
        if (flip)
          for (int k = 0; k < 6; ++k) m[k] *= sign[k];
        out.mean_drift.push_back(m);
      }
    }
  };
  for (std::size_t i = 0; i < h.size(); ++i) copy(i, false);
  for (std::size_t i : mirrored) copy(i, true);
  out.validate("completed by symmetry");
  return out;
}

}  // namespace marops::models::seakeeping
