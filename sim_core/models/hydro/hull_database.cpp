#include "marops/models/hydro/hull_database.hpp"

#include <cmath>
#include <cstdio>

#include "marops/core/error.hpp"
#include "marops/models/hydro/roll_damping.hpp"
#include "marops/models/hydro/strip_theory.hpp"
#include "marops/models/seakeeping/forward_speed.hpp"
#include "marops/models/seakeeping/hull_sections.hpp"
#include "marops/models/seakeeping/hydrostatics.hpp"
#include "marops/models/seakeeping/motion_rao.hpp"
#include "marops/models/seakeeping/restoring.hpp"

namespace marops::models::hydro {

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
// Bump when the computation changes in a way that changes results for the same inputs (invalidates caches).
constexpr int kMethodVersion = 2;  // 2: viscous roll damping

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string number_list(const std::vector<double>& v) {
  std::string out = std::to_string(v.size());
  for (double x : v) out += " " + number(x);
  return out;
}

void check_settings(const HullDatabaseSettings& s) {
  s.hull.validate("hull database: offsets table");
  if (!(s.water_density_kg_m3 > 0.0)) throw_config("hull database: water density must be > 0 kg/m^3");
  if (!(s.gravity_m_s2 > 0.0)) throw_config("hull database: gravity must be > 0 m/s^2");
  if (s.frequencies_rad_s.empty()) throw_config("hull database: no frequencies");
  for (std::size_t i = 0; i < s.frequencies_rad_s.size(); ++i) {
    const double w = s.frequencies_rad_s[i];
    if (!(w > 0.0) || (i > 0 && !(w > s.frequencies_rad_s[i - 1]))) {
      throw_config("hull database: frequency " + std::to_string(i) + " is " + number(w) +
                   " rad/s, expected > 0 and increasing");
    }
  }
  if (s.headings_rad.empty()) throw_config("hull database: no headings");
  for (std::size_t i = 0; i < s.headings_rad.size(); ++i) {
    const double h = s.headings_rad[i];
    if (!(h >= 0.0 && h < kTwoPi) || (i > 0 && !(h > s.headings_rad[i - 1]))) {
      throw_config("hull database: heading " + std::to_string(i) + " is " + number(h) +
                   " rad, expected increasing in [0, 2 pi)");
    }
  }
  if (s.panels_per_section < 0) throw_config("hull database: panels per section must be >= 0");
  if (!std::isfinite(s.forward_speed_m_s) || !(s.min_encounter_frequency_rad_s > 0.0))
    throw_config("hull database: the forward speed must be finite and the lowest encounter frequency > 0, got " +
                 number(s.forward_speed_m_s) + " m/s and " + number(s.min_encounter_frequency_rad_s) + " rad/s");
  if (s.roll_damping) {
    if (!s.radii_of_gyration_m) throw_config("hull database: viscous roll damping needs the radii of gyration");
    if (!(s.roll_damping->kinematic_viscosity_m2_s > 0.0) || !(s.roll_damping->reference_amplitude_rad > 0.0))
      throw_config("hull database: roll damping needs a kinematic viscosity > 0 and a reference amplitude > 0, got " +
                   number(s.roll_damping->kinematic_viscosity_m2_s) + " m^2/s and " +
                   number(s.roll_damping->reference_amplitude_rad) + " rad");
  }
}

// xi_O = T xi_G for the origin O and the reference point G = O + r: T = [I, S(r); 0, I].
Matrix6d shift_matrix(const Eigen::Vector3d& r) {
  Matrix6d t = Matrix6d::Identity();
  // t_O = t_G + theta x (O - G) = t_G + r x theta.
  t(0, 4) = -r.z();
  t(0, 5) = r.y();
  t(1, 3) = r.z();
  t(1, 5) = -r.x();
  t(2, 3) = -r.y();
  t(2, 4) = r.x();
  return t;
}

}  // namespace

std::vector<double> HullDatabaseSettings::linear_frequencies(std::size_t n, double lo_rad_s, double hi_rad_s) {
  if (n < 2 || !(lo_rad_s > 0.0) || !(hi_rad_s > lo_rad_s)) {
    throw_config("hull database: frequencies need n >= 2 and 0 < min < max, got n " + std::to_string(n) + ", " +
                 number(lo_rad_s) + " to " + number(hi_rad_s) + " rad/s");
  }
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = lo_rad_s + (hi_rad_s - lo_rad_s) * static_cast<double>(i) / static_cast<double>(n - 1);
  }
  return out;
}

std::vector<double> HullDatabaseSettings::headings_every(double step_rad) {
  const double count = kTwoPi / step_rad;
  const long n = std::lround(count);
  if (!(step_rad > 0.0) || n < 1 || std::abs(count - static_cast<double>(n)) > 1e-9 * count) {
    throw_config("hull database: heading step " + number(step_rad) + " rad must divide 360 deg");
  }
  std::vector<double> out(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = kTwoPi * static_cast<double>(i) / count;
  return out;
}

std::vector<double> HullDatabaseSettings::default_headings() { return headings_every(kTwoPi / 36.0); }

std::string canonical_settings_text(const HullDatabaseSettings& s) {
  std::string t = "marops hull database method " + std::to_string(kMethodVersion) + "\n";
  t += "draught_m " + number(s.draught_m) + "\n";
  t += "kg_m " + number(s.kg_m) + "\n";
  t += "ap_from_aft_end_m " + number(s.ap_from_aft_end_m) + "\n";
  t += "lcg_rel_ap_m " + (s.lcg_rel_ap_m ? number(*s.lcg_rel_ap_m) : std::string("over_lcb")) + "\n";
  if (s.targets) {
    const auto& g = *s.targets;
    t += "targets " + number(g.draught_m) + " " + number(g.volume_m3) + " " + number(g.waterplane_area_m2) + " " +
         number(g.lcb_m) + " " + number(g.lcf_m) + "\n";
    t += std::string("scaling ") +
         (s.scaling == seakeeping::ScalingMode::proportional ? "proportional" : "beam_preserving") + "\n";
  } else {
    t += "targets none\n";
  }
  t += "water_density_kg_m3 " + number(s.water_density_kg_m3) + "\n";
  t += "gravity_m_s2 " + number(s.gravity_m_s2) + "\n";
  t += "frequencies_rad_s " + number_list(s.frequencies_rad_s) + "\n";
  t += "headings_rad " + number_list(s.headings_rad) + "\n";
  t += "panels_per_section " + std::to_string(s.panels_per_section) + "\n";
  // Only at speed: a zero-speed database keeps the text, and so the content hash, it had before speeds existed.
  if (s.forward_speed_m_s != 0.0) {
    t += "forward_speed_m_s " + number(s.forward_speed_m_s) + " min_encounter_frequency_rad_s " +
         number(s.min_encounter_frequency_rad_s) + "\n";
  }
  if (s.radii_of_gyration_m) {
    const auto& r = *s.radii_of_gyration_m;
    t += "radii_of_gyration_m " + number(r.x()) + " " + number(r.y()) + " " + number(r.z()) + "\n";
  } else {
    t += "radii_of_gyration_m none\n";
  }
  if (s.roll_damping) {
    t += "roll_damping " + number(s.roll_damping->kinematic_viscosity_m2_s) + " " +
         number(s.roll_damping->reference_amplitude_rad) + "\n";
  } else {
    t += "roll_damping none\n";
  }
  return t;
}

std::string hull_database_hash(const HullDatabaseSettings& s) {
  return seakeeping::content_hash({s.hull_bytes, canonical_settings_text(s)});
}

seakeeping::HullOffsets database_hull(const HullDatabaseSettings& s) {
  if (s.targets) return seakeeping::scale_hull_to_targets(s.hull, *s.targets, s.scaling).hull;
  return seakeeping::with_waterline(s.hull, s.draught_m);
}

RollDampingInput hull_roll_damping_input(const HullDatabaseSettings& s) {
  RollDampingInput in;
  in.stations = seakeeping::station_contours(database_hull(s), s.draught_m);
  in.roll_axis_depth_m = s.draught_m - s.kg_m;
  in.water_density_kg_m3 = s.water_density_kg_m3;
  in.kinematic_viscosity_m2_s = s.roll_damping ? s.roll_damping->kinematic_viscosity_m2_s : 1.19e-6;
  return in;
}

double natural_roll_frequency(const seakeeping::HydroDatabase& db, double roll_inertia_kg_m2) {
  const auto& f = db.frequencies_rad_s;
  const auto a44 = [&](double w) {
    if (f.size() == 1 || w <= f.front()) return db.added_mass.front()(3, 3);
    if (w >= f.back()) return db.added_mass.back()(3, 3);
    std::size_t i = 0;
    while (f[i + 1] < w) ++i;
    const double u = (w - f[i]) / (f[i + 1] - f[i]);
    return (1.0 - u) * db.added_mass[i](3, 3) + u * db.added_mass[i + 1](3, 3);
  };
  const double c44 = db.restoring(3, 3);
  if (!(c44 > 0.0) || !(roll_inertia_kg_m2 > 0.0))
    throw_config("hull database: no natural roll frequency for C44 " + number(c44) + " N m and I44 " +
                 number(roll_inertia_kg_m2) + " kg m^2");
  double w = std::sqrt(c44 / roll_inertia_kg_m2);
  for (int it = 0; it < 200; ++it) {
    const double next = std::sqrt(c44 / (roll_inertia_kg_m2 + a44(w)));
    if (std::abs(next - w) < 1e-12 * w) return next;
    w = next;
  }
  return w;
}

seakeeping::HydroDatabase compute_hull_database(const HullDatabaseSettings& s) {
  check_settings(s);
  if (s.targets && std::abs(s.targets->draught_m - s.draught_m) > 1e-9) {
    throw_config("hull database: the scaling targets are for draught " + number(s.targets->draught_m) +
                 " m, the database for " + number(s.draught_m) + " m");
  }
  const seakeeping::HullOffsets hull = database_hull(s);
  const seakeeping::Hydrostatics hs = seakeeping::compute_hydrostatics(hull, s.draught_m);
  const double x_cg = s.lcg_rel_ap_m ? s.ap_from_aft_end_m + *s.lcg_rel_ap_m : hs.lcb_m;  // from the aft end

  // Strip theory about O = (x_cg, 0, waterline), WAMIT axes; headings beta = -psi.
  StripTheoryInput in;
  for (const auto& st : seakeeping::station_contours(hull, s.draught_m))
    in.stations.push_back({st.x_m - x_cg, st.contour});
  in.rho = s.water_density_kg_m3;
  in.g = s.gravity_m_s2;
  in.panels_per_section = s.panels_per_section;
  in.speed_m_s = s.forward_speed_m_s;
  in.min_encounter_frequency_rad_s = s.min_encounter_frequency_rad_s;
  for (double psi : s.headings_rad) in.headings.push_back(psi == 0.0 ? 0.0 : kTwoPi - psi);

  seakeeping::HydroDatabase db;
  db.water_density_kg_m3 = s.water_density_kg_m3;
  db.gravity_m_s2 = s.gravity_m_s2;
  db.length_reference_m = hs.waterline_fwd_m - hs.waterline_aft_m;
  db.reference_point_m = Eigen::Vector3d(x_cg - s.ap_from_aft_end_m, 0.0, s.kg_m);
  db.frequencies_rad_s = s.frequencies_rad_s;
  db.headings_rad = s.headings_rad;
  db.content_hash = hull_database_hash(s);
  db.forward_speed_m_s = s.forward_speed_m_s;
  const double speed = s.forward_speed_m_s;

  // Shift to G (r = G - O, WAMIT z up), then flip to body axes: one matrix P = diag(s) T, A_body = P^T A_O P.
  const Matrix6d t = shift_matrix(Eigen::Vector3d(0.0, 0.0, s.kg_m - s.draught_m));
  Eigen::Matrix<double, 6, 1> flip;
  flip << 1.0, -1.0, -1.0, 1.0, -1.0, -1.0;
  const Matrix6d p = t * flip.asDiagonal();  // xi_O (WAMIT) = T xi_G (WAMIT) = T diag(s) xi_G (body)
  // Reciprocity (A_ij = A_ji, B_ij = B_ji at zero speed) holds for the exact solution; the panel method's sway-roll
  // terms differ by its discretisation error (a few % on coarse sections), so the database takes the mean.
  const auto to_body = [&](const Matrix6d& m) -> Matrix6d {
    const Matrix6d sym = 0.5 * (m + m.transpose());
    return p.transpose() * sym * p;
  };

  const std::size_t n_w = s.frequencies_rad_s.size(), n_h = s.headings_rad.size();
  db.added_mass.resize(n_w);
  db.damping.resize(n_w);
  db.excitation.assign(n_w * n_h, seakeeping::Vector6cd::Zero());
  // At speed: per (heading, frequency) the encounter frequency and A(U), B(U) there, for the motion RAOs.
  std::vector<double> encounter(speed != 0.0 ? n_w * n_h : 0);
  std::vector<seakeeping::RadiationCoefficients> encounter_coefficients(encounter.size());
  for (std::size_t i = 0; i < n_w; ++i) {
    in.omegas = {s.frequencies_rad_s[i]};
    const StripTheoryResult r = strip_theory(in);
    if (i == 0) db.added_mass_infinite = to_body(r.added_mass_infinite);
    db.added_mass[i] = to_body(r.added_mass[0]);
    db.damping[i] = to_body(r.damping[0]);
    if (speed != 0.0) {
      const seakeeping::RadiationCoefficients c =
          seakeeping::with_forward_speed(db.added_mass[i], db.damping[i], speed, s.frequencies_rad_s[i]);
      db.added_mass[i] = c.added_mass;
      db.damping[i] = c.damping;
    }
    for (std::size_t h = 0; h < n_h; ++h) {
      db.excitation[db.at(h, i)] = p.transpose().cast<std::complex<double>>() * r.excitation(0, h);
      if (speed == 0.0) continue;
      encounter[db.at(h, i)] = r.encounter_frequency[0][h];
      encounter_coefficients[db.at(h, i)] =
          seakeeping::with_forward_speed(to_body(r.encounter_added_mass[0][h]), to_body(r.encounter_damping[0][h]),
                                         speed, r.encounter_frequency[0][h]);
    }
    if (s.progress) s.progress(i + 1, n_w);
  }
  db.restoring = seakeeping::restoring_matrix(hs, s.kg_m, x_cg, s.water_density_kg_m3, s.gravity_m_s2);
  if (s.radii_of_gyration_m) {
    const double mass = s.water_density_kg_m3 * hs.volume_m3;
    const Eigen::Vector3d k = *s.radii_of_gyration_m;
    const Eigen::Matrix3d inertia = (mass * k.cwiseProduct(k)).asDiagonal();
    const Matrix6d m = seakeeping::rigid_body_mass_matrix(mass, Eigen::Vector3d::Zero(), inertia);
    if (speed == 0.0) {
      db.motion_rao = seakeeping::motion_raos(db, m, Matrix6d::Zero());
    } else {
      db.motion_rao.assign(db.excitation.size(), seakeeping::Vector6cd::Zero());
      for (std::size_t k = 0; k < db.excitation.size(); ++k) {
        const auto& c = encounter_coefficients[k];
        db.motion_rao[k] = seakeeping::solve_motion(encounter[k], m, c.added_mass, c.damping, db.restoring,
                                                    db.excitation[k]);
      }
    }
    if (s.roll_damping) {
      const RollDamping rd = ikeda_roll_damping(hull_roll_damping_input(s));
      const double wn = natural_roll_frequency(db, inertia(0, 0));
      const double friction = rd.friction(wn, s.roll_damping->reference_amplitude_rad);
      db.viscous_roll_damping = seakeeping::ViscousRollDamping{friction, rd.eddy_quadratic_kg_m2};
    }
  }
  db.validate("hull database");
  return db;
}

}  // namespace marops::models::hydro
