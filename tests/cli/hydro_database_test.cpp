// The committed Gunnerus hydrodynamic database (scenarios/data/gunnerus_hydro.txt) is what `marops hydro` computes
// today from the committed hull and parameter set with the default settings: recomputed here, its content hash must
// match (so the file never goes stale) and its numbers agree; plus the database's basic physical sanity.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cli_hydro.hpp"
#include "marops/models/seakeeping/hydro_database_io.hpp"

namespace sk = marops::models::seakeeping;

namespace {
constexpr double kPi = 3.14159265358979323846;
const std::string kSource = MAROPS_SOURCE_DIR;
const std::string kCommitted = kSource + "/scenarios/data/gunnerus_hydro.txt";

marops::app::HydroOptions gunnerus_options() {
  // = marops hydro scenarios/data/gunnerus_hull_offsets.csv --scale-to-parameters
  //   scenarios/parameters/gunnerus_vessel.json --out scenarios/data/gunnerus_hydro.txt
  marops::app::HydroOptions o;
  o.hull = kSource + "/scenarios/data/gunnerus_hull_offsets.csv";
  o.parameters = kSource + "/scenarios/parameters/gunnerus_vessel.json";
  return o;
}
}  // namespace

TEST(GunnerusHydroDatabase, CommittedFileIsCurrent) {
  const sk::HydroDatabase committed = sk::read_hydro_database(kCommitted);
  auto settings = marops::app::hydro_settings(gunnerus_options());
  const sk::HydroDatabase db = marops::models::hydro::compute_hull_database(settings);
  ASSERT_EQ(db.content_hash, committed.content_hash)
      << "scenarios/data/gunnerus_hydro.txt is stale: regenerate it with the command in scenarios/data/README.md";
  ASSERT_EQ(db.frequency_count(), committed.frequency_count());
  ASSERT_EQ(db.heading_count(), committed.heading_count());
  // Same inputs, same code: equal up to the compiler's freedom in floating-point contraction (1e-9 relative).
  for (std::size_t f = 0; f < db.frequency_count(); ++f) {
    EXPECT_LE((db.added_mass[f] - committed.added_mass[f]).norm(), 1e-9 * db.added_mass[f].norm()) << f;
    EXPECT_LE((db.damping[f] - committed.damping[f]).norm(), 1e-9 * db.damping[f].norm() + 1e-9) << f;
  }
  for (std::size_t k = 0; k < db.excitation.size(); ++k) {
    EXPECT_LE((db.excitation[k] - committed.excitation[k]).norm(), 1e-9 * db.excitation[k].norm() + 1e-9) << k;
  }
  EXPECT_LE((db.restoring - committed.restoring).norm(), 1e-9 * db.restoring.norm());
  ASSERT_TRUE(db.viscous_roll_damping.has_value());
  ASSERT_TRUE(committed.viscous_roll_damping.has_value());
  EXPECT_NEAR(committed.viscous_roll_damping->linear_n_m_s / db.viscous_roll_damping->linear_n_m_s, 1.0, 1e-9);
  EXPECT_NEAR(committed.viscous_roll_damping->quadratic_kg_m2 / db.viscous_roll_damping->quadratic_kg_m2, 1.0, 1e-9);
}

TEST(GunnerusHydroDatabase, IkedaRollDamping) {
  // Ikeda's viscous roll damping of the scaled Gunnerus hull about the CG's axis (docs/models/vessel.md, "Viscous
  // roll damping"): the components, the equivalent linear damping at 2-5 deg and the total damping ratio with the
  // radiation damping of the database, printed for the docs; checks against independent figures below.
  namespace hy = marops::models::hydro;
  const auto settings = marops::app::hydro_settings(gunnerus_options());
  const hy::RollDamping rd = hy::ikeda_roll_damping(hy::hull_roll_damping_input(settings));
  const sk::HydroDatabase db = sk::read_hydro_database(kCommitted);
  const double k44 = (*settings.radii_of_gyration_m)(0);
  const double mass = 574128.0, inertia = mass * k44 * k44;
  const double wn = hy::natural_roll_frequency(db, inertia);
  std::printf("station  x[m]   d[m]   b[m]  sigma  Lewis  R[m]  gamma   C_P    C_R\n");
  int adjusted = 0;
  for (std::size_t k = 0; k < rd.sections.size(); ++k) {
    const auto& c = rd.sections[k];
    adjusted += c.lewis_sigma != c.area_coefficient;
    std::printf("%3zu  %6.2f  %5.3f  %5.3f  %5.3f  %5.3f  %5.3f  %5.3f  %6.3f  %6.3f\n", k, rd.station_x_m[k],
                c.draft_m, c.half_beam_m, c.area_coefficient, c.lewis_sigma, c.bilge_radius_m, c.velocity_ratio,
                c.pressure_coefficient, c.eddy_coefficient);
  }
  // A44 and B44 (radiation) at the natural frequency, linear between the database's frequencies.
  const auto& f = db.frequencies_rad_s;
  std::size_t i = 0;
  while (f[i + 1] < wn) ++i;
  const double u = (wn - f[i]) / (f[i + 1] - f[i]);
  const double a44 = (1 - u) * db.added_mass[i](3, 3) + u * db.added_mass[i + 1](3, 3);
  const double b44 = (1 - u) * db.damping[i](3, 3) + u * db.damping[i + 1](3, 3);
  const double critical = 2.0 * std::sqrt(db.restoring(3, 3) * (inertia + a44));
  std::printf("S %.1f m^2, mean radius %.3f m, B_q (eddy) %.4g kg m^2, %d sections with another sigma for the Lewis "
              "form (sigma > 1 taken as 1, or out of reach)\n",
              rd.wetted_surface_m2, rd.mean_radius_m, rd.eddy_quadratic_kg_m2, adjusted);
  std::printf("w_n %.4f rad/s (T %.3f s), B44 radiation %.4g N m s (zeta %.4f), critical %.4g N m s\n", wn,
              2 * kPi / wn, b44, b44 / critical, critical);
  std::printf("phi_a[deg]  B_F[N m s]  B_E[N m s]  zeta_F  zeta_E  zeta_viscous  zeta_total\n");
  for (double deg : {1.0, 2.0, 3.0, 4.0, 5.0, 8.0, 10.0}) {
    const double phi = deg * kPi / 180.0;
    const double bf = rd.friction(wn, phi), be = rd.eddy(wn, phi);
    std::printf("%5.1f  %10.4g  %10.4g  %.4f  %.4f  %.4f  %.4f\n", deg, bf, be, bf / critical, be / critical,
                (bf + be) / critical, (bf + be + b44) / critical);
  }
  // The wetted surface of the stations against the parameter set's 378.9 m^2 (physics.md; the strips stop at the
  // end stations and the hull is scaled, so 10 %), and the mean radius against Ikeda's regression for a whole ship,
  // r_f = ((0.887 + 0.145 C_b) S / L + 2 OG) / pi with C_b 0.618 (physics.md) and OG = 0 (within 15 %: a regression).
  EXPECT_NEAR(rd.wetted_surface_m2 / 378.9, 1.0, 0.10);
  const double lwl = db.length_reference_m;
  const double r_ikeda = (0.887 + 0.145 * 0.618) * rd.wetted_surface_m2 / lwl / kPi;
  std::printf("Ikeda's regression r_f %.3f m (L %.2f m)\n", r_ikeda, lwl);
  EXPECT_NEAR(rd.mean_radius_m / r_ikeda, 1.0, 0.15);
  // The committed linear part is the friction at w_n and 3 deg, the quadratic the eddy coefficient (the database's
  // w_n is for its mass rho V, 1e-5 from the parameter set's: 1e-5).
  ASSERT_TRUE(db.viscous_roll_damping.has_value());
  EXPECT_NEAR(db.viscous_roll_damping->linear_n_m_s / rd.friction(wn, 3.0 * kPi / 180.0), 1.0, 1e-5);
  EXPECT_NEAR(db.viscous_roll_damping->quadratic_kg_m2 / rd.eddy_quadratic_kg_m2, 1.0, 1e-12);
}

TEST(GunnerusHydroDatabase, Sanity) {
  const sk::HydroDatabase db = sk::read_hydro_database(kCommitted);
  EXPECT_GE(db.frequency_count(), 40u);
  EXPECT_GE(db.heading_count(), 36u);
  ASSERT_TRUE(db.added_mass_infinite.has_value());
  // Strip theory has no surge (row and column 0 zero); every other diagonal term of A(inf) is positive.
  for (int i = 1; i < 6; ++i) EXPECT_GT((*db.added_mass_infinite)(i, i), 0.0) << i;
  for (std::size_t f = 0; f < db.frequency_count(); ++f) {
    const auto& a = db.added_mass[f];
    const auto& b = db.damping[f];
    for (int i = 0; i < 6; ++i) EXPECT_GE(b(i, i), 0.0) << "B" << i + 1 << i + 1 << " at w " << db.frequencies_rad_s[f];
    EXPECT_LE((a - a.transpose()).norm(), 1e-12 * a.norm());  // zero speed: reciprocity
    EXPECT_LE((b - b.transpose()).norm(), 1e-12 * b.norm() + 1e-12);
  }
  // Port/starboard symmetry: no coupling between the symmetric (surge, heave, pitch) and the antisymmetric modes.
  EXPECT_NEAR(db.added_mass[10](2, 3) / db.added_mass[10](2, 2), 0.0, 1e-9);
  // Restoring about the CG: C33 = rho g A_wp of the parameter set (the hull is scaled to it), 0.5 %.
  EXPECT_NEAR(db.restoring(2, 2) / (1025.0 * 9.81 * 282.05), 1.0, 5e-3);
  EXPECT_NEAR(db.reference_point_m.x(), 15.56, 1e-9);
  EXPECT_NEAR(db.reference_point_m.z(), 2.79, 1e-9);
}
