// The hull database pipeline: axis, heading and reference-point conversion from strip theory into the database, the
// long-wave limits in the database's body axes, and the content hash.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "marops/core/error.hpp"
#include "marops/models/hydro/hull_database.hpp"
#include "marops/models/hydro/strip_theory.hpp"
#include "marops/models/seakeeping/hull_sections.hpp"
#include "marops/models/seakeeping/hull_offsets.hpp"

namespace hydro = marops::models::hydro;
namespace sk = marops::models::seakeeping;
using cd = std::complex<double>;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kRho = 1025.0, kG = 9.81;
constexpr double kL = 30.0, kHalfB = 4.0, kT = 2.0;
enum { kSurge, kSway, kHeave, kRoll, kPitch, kYaw };

// A wall-sided box 30 x 8 m, stations every 2 m, waterlines every metre up to 4 m.
hydro::HullDatabaseSettings box_settings() {
  hydro::HullDatabaseSettings s;
  for (int i = 0; i <= 15; ++i) s.hull.stations_m.push_back(2.0 * i);
  for (int w = 0; w <= 4; ++w) s.hull.waterlines_m.push_back(1.0 * w);
  s.hull.half_breadth_m.assign(5, std::vector<double>(16, kHalfB));
  s.hull_bytes = sk::format_hull_offsets_csv(s.hull);
  s.draught_m = kT;
  s.kg_m = 3.0;  // 1 m above the waterline: the shift from the waterline origin to the CG matters
  s.frequencies_rad_s = {0.05, 0.8};
  s.headings_rad = {0.0, 0.5 * kPi, kPi, 1.5 * kPi, 5.0 * kPi / 3.0};
  s.panels_per_section = 16;
  return s;
}
}  // namespace

TEST(HullDatabase, LongWaveHeaveExcitationIsMinusRhoGAwp) {
  const auto s = box_settings();
  const auto db = hydro::compute_hull_database(s);
  const double c33 = kRho * kG * kL * 2.0 * kHalfB;
  EXPECT_NEAR(db.restoring(kHeave, kHeave) / c33, 1.0, 1e-12);
  // z down: a crest at the CG pushes the hull up, F3 -> -rho g A_wp. At w = 0.05 rad/s the corrections are
  // k T = 5e-4 (pressure decay) and w^2 A33 / C33 < 1e-3 (the added-mass part of the diffraction force): 0.5 %.
  for (std::size_t h : {1u, 3u}) {  // beam seas: no phase change along the hull
    const cd f3 = db.excitation[db.at(h, 0)](kHeave);
    EXPECT_NEAR(f3.real() / -c33, 1.0, 5e-3) << "heading " << db.headings_rad[h];
    EXPECT_LT(std::abs(f3.imag()) / c33, 5e-3);
  }
  EXPECT_EQ(db.reference_point_m.z(), 3.0);
  EXPECT_NEAR(db.reference_point_m.x(), 15.0, 1e-12);  // over the centre of buoyancy (ap 0, no lcg)
}

TEST(HullDatabase, BeamSeaFromStarboardPushesToPort) {
  const auto s = box_settings();
  const auto db = hydro::compute_hull_database(s);
  const double w = s.frequencies_rad_s[0];
  const double volume = kL * 2.0 * kHalfB * kT;
  // Heading 270 deg: waves travel to port (-y in body axes). In long waves the sway force is the fluid's horizontal
  // acceleration (w^2 per metre of amplitude, a quarter period ahead of the crest: Re{i w^2 e^{iwt}} with the
  // direction of travel) times the displaced mass plus the sway added mass (G. I. Taylor's long-wave limit):
  // X2 = -i w^2 (rho V + A22). The corrections are O(k T) = 5e-4 and the low-frequency change of A22; 3 %.
  const cd f2 = db.excitation[db.at(3, 0)](kSway);
  const double expected = -w * w * (kRho * volume + db.added_mass[0](kSway, kSway));
  EXPECT_LT(f2.imag(), 0.0);
  EXPECT_NEAR(f2.imag() / expected, 1.0, 0.03);
  EXPECT_LT(std::abs(f2.real()), 0.03 * std::abs(expected));
  // Port/starboard symmetry: from port (90 deg) the force reverses; heave is the same.
  const cd g2 = db.excitation[db.at(1, 0)](kSway);
  EXPECT_NEAR(std::abs(g2 + f2) / std::abs(f2), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(db.excitation[db.at(1, 1)](kHeave) - db.excitation[db.at(3, 1)](kHeave)), 0.0,
              1e-9 * std::abs(db.excitation[db.at(3, 1)](kHeave)));
}

TEST(HullDatabase, ConversionMatchesStripTheoryTermByTerm) {
  // The database is strip theory in WAMIT axes about O = (x_cg, 0, waterline), moved to G = O + (0, 0, zc) and flipped
  // to body axes: X_G(body) = s (X_O with M_G = M_O - r x F), beta = -psi. Check each term against a direct call.
  const auto s = box_settings();
  const auto db = hydro::compute_hull_database(s);
  hydro::StripTheoryInput in;
  for (const auto& st : sk::station_contours(s.hull, kT)) in.stations.push_back({st.x_m - 15.0, st.contour});
  in.omegas = {0.8};
  in.headings = {kPi / 3.0};  // psi = 300 deg: waves travelling forward and to port
  in.panels_per_section = s.panels_per_section;
  const auto r = hydro::strip_theory(in);
  const double zc = s.kg_m - kT;
  const auto xo = r.excitation(0, 0);
  const auto xg = db.excitation[db.at(4, 1)];
  const double tol = 1e-9 * xo.norm();
  EXPECT_NEAR(std::abs(xg(kSway) + xo(kSway)), 0.0, tol);
  EXPECT_NEAR(std::abs(xg(kHeave) + xo(kHeave)), 0.0, tol);
  EXPECT_NEAR(std::abs(xg(kRoll) - (xo(kRoll) + zc * xo(kSway))), 0.0, tol);   // (r x F)_x = -zc F_y
  EXPECT_NEAR(std::abs(xg(kPitch) + (xo(kPitch) - zc * xo(kSurge))), 0.0, tol);  // surge is zero in strip theory
  EXPECT_NEAR(std::abs(xg(kYaw) + xo(kYaw)), 0.0, tol);
  // Added mass: A24 changes sign with y; roll about G: A44_G = A44_O + 2 zc A24_O + zc^2 A22_O (WAMIT axes).
  // The database takes the symmetric part (reciprocity; the panel method's sway-roll terms differ by a few %).
  const hydro::Matrix6d ao = 0.5 * (r.added_mass[0] + r.added_mass[0].transpose());
  const auto& ag = db.added_mass[1];
  const double ta = 1e-9 * ao.norm();
  EXPECT_NEAR(ag(kSway, kSway), ao(kSway, kSway), ta);
  EXPECT_NEAR(ag(kSway, kRoll), -(ao(kSway, kRoll) + zc * ao(kSway, kSway)), ta);
  EXPECT_NEAR(ag(kRoll, kRoll),
              ao(kRoll, kRoll) + zc * 2.0 * ao(kSway, kRoll) + zc * zc * ao(kSway, kSway), ta);

  EXPECT_NEAR(ag(kHeave, kPitch), ao(kHeave, kPitch), ta);
  EXPECT_NEAR((ag - ag.transpose()).norm(), 0.0, ta);
  EXPECT_NEAR((db.damping[1] - db.damping[1].transpose()).norm(), 0.0, 1e-9 * db.damping[1].norm());
}

TEST(HullDatabase, HashFollowsTheInputs) {
  auto s = box_settings();
  const std::string h0 = hydro::hull_database_hash(s);
  EXPECT_EQ(h0.size(), 16u);
  EXPECT_EQ(hydro::hull_database_hash(box_settings()), h0);
  s.progress = [](std::size_t, std::size_t) {};
  EXPECT_EQ(hydro::hull_database_hash(s), h0);  // reporting is not an input
  auto t = box_settings();
  t.draught_m = 2.1;
  EXPECT_NE(hydro::hull_database_hash(t), h0);
  t = box_settings();
  t.hull_bytes += " ";
  EXPECT_NE(hydro::hull_database_hash(t), h0);
  t = box_settings();
  t.frequencies_rad_s.back() = 0.81;
  EXPECT_NE(hydro::hull_database_hash(t), h0);
  t = box_settings();
  t.targets = sk::HydrostaticTargets{kT, 500.0, 250.0, 15.0, 15.0};
  EXPECT_NE(hydro::hull_database_hash(t), h0);
  EXPECT_EQ(hydro::compute_hull_database(box_settings()).content_hash, h0);
}

TEST(HullDatabase, DefaultGrids) {
  const auto w = hydro::HullDatabaseSettings::default_frequencies();
  ASSERT_EQ(w.size(), 40u);
  EXPECT_DOUBLE_EQ(w.front(), 0.2);
  EXPECT_DOUBLE_EQ(w.back(), 3.0);
  const auto h = hydro::HullDatabaseSettings::default_headings();
  ASSERT_EQ(h.size(), 36u);
  EXPECT_NEAR(h[9], 0.5 * kPi, 1e-15);
  EXPECT_THROW(hydro::HullDatabaseSettings::headings_every(0.7), marops::Error);
}
