#pragma once
// A small, fully populated hydrodynamic database with distinct values in every slot (for format round trips).
#include "marops/models/seakeeping/hydro_database.hpp"

namespace marops::models::seakeeping::fixture {

inline HydroDatabase sample_database(bool optional_parts) {
  HydroDatabase db;
  db.water_density_kg_m3 = 1025.0;
  db.gravity_m_s2 = 9.81;
  db.length_reference_m = 33.9;
  db.reference_point_m = Eigen::Vector3d(15.56, 0.0, 2.79);
  db.frequencies_rad_s = {0.25, 0.5, 1.0 / 3.0 + 0.5, 1.7};
  db.headings_rad = {0.0, 0.5, 3.14159, 4.5};
  double v = 0.1;
  auto next = [&] {
    v = v * 1.37 + 0.113;
    if (v > 50) v -= 49.7;
    return v * 1e3 / 7.0;
  };
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) db.restoring(i, j) = next();
  for (std::size_t f = 0; f < db.frequency_count(); ++f) {
    Matrix6d a, b;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        a(i, j) = next();
        b(i, j) = -next();
      }
    db.added_mass.push_back(a);
    db.damping.push_back(b);
  }
  for (std::size_t k = 0; k < db.frequency_count() * db.heading_count(); ++k) {
    Vector6cd x;
    for (int i = 0; i < 6; ++i) x[i] = {next(), -next()};
    db.excitation.push_back(x);
  }
  if (optional_parts) {
    Matrix6d a0, ai;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        a0(i, j) = next();
        ai(i, j) = next();
      }
    db.added_mass_zero = a0;
    db.added_mass_infinite = ai;
    for (std::size_t k = 0; k < db.frequency_count() * db.heading_count(); ++k) {
      Vector6d d;
      Vector6cd r;
      for (int i = 0; i < 6; ++i) {
        d[i] = next();
        r[i] = {next(), next()};
      }
      db.mean_drift.push_back(d);
      db.motion_rao.push_back(r);
    }
    db.content_hash = "0123456789abcdef";
  }
  return db;
}

}  // namespace marops::models::seakeeping::fixture
