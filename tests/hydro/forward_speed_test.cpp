// Strip theory at forward speed (Salvesen, Tuck & Faltinsen 1970; docs/models/hydrodynamics.md, "Forward speed"):
// the zero-speed limit, the Timman-Newman relations, the heave-pitch and sway-yaw-roll speed terms by hand, the
// encounter frequency, the diffraction moment arm assembled by hand from the sections, and two physical consequences
// (no energy gained from the speed terms; the head-sea heave resonance moves to longer waves).
#include "marops/models/seakeeping/forward_speed.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>

#include "marops/models/hydro/hull_database.hpp"
#include "marops/models/hydro/strip_theory.hpp"
#include "marops/models/seakeeping/hull_offsets.hpp"
#include "marops/models/seakeeping/hydro_database_io.hpp"

namespace hydro = marops::models::hydro;
namespace sk = marops::models::seakeeping;
using cd = std::complex<double>;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;
enum { kSurge, kSway, kHeave, kRoll, kPitch, kYaw };

// A wall-sided box 30 x 8 x 2 m (stations every 2 m), KG 1 m above the waterline, as in hull_database_test.cpp.
hydro::HullDatabaseSettings box_settings(double speed) {
  hydro::HullDatabaseSettings s;
  for (int i = 0; i <= 15; ++i) s.hull.stations_m.push_back(2.0 * i);
  for (int w = 0; w <= 4; ++w) s.hull.waterlines_m.push_back(1.0 * w);
  s.hull.half_breadth_m.assign(5, std::vector<double>(16, 4.0));
  s.hull_bytes = sk::format_hull_offsets_csv(s.hull);
  s.draught_m = 2.0;
  s.kg_m = 3.0;
  s.frequencies_rad_s = {0.5, 0.8, 1.4};
  s.headings_rad = {0.0, 0.5 * kPi, 2.5, kPi, 5.0 * kPi / 3.0};
  s.panels_per_section = 16;
  s.forward_speed_m_s = speed;
  return s;
}

double largest(const sk::Matrix6d& m) { return m.cwiseAbs().maxCoeff(); }
}  // namespace

TEST(ForwardSpeed, ZeroSpeedIsTheZeroSpeedDatabaseExactly) {
  // U = 0 is the computation of before: the same content hash (the hash text has no speed line) and bit-identical
  // numbers; and U -> 0 approaches it continuously.
  hydro::HullDatabaseSettings plain = box_settings(0.0);
  const sk::HydroDatabase a = hydro::compute_hull_database(plain);
  EXPECT_EQ(hydro::canonical_settings_text(plain).find("forward_speed"), std::string::npos);
  EXPECT_EQ(sk::format_hydro_database(a).find("forward_speed"), std::string::npos);
  EXPECT_EQ(a.forward_speed_m_s, 0.0);
  const sk::RadiationCoefficients same = sk::with_forward_speed(a.added_mass[1], a.damping[1], 0.0, 0.8);
  EXPECT_EQ(same.added_mass, a.added_mass[1]);
  EXPECT_EQ(same.damping, a.damping[1]);

  // U = 1e-9 m/s: the speed terms are O(U / w) relative (1e-9) and the encounter frequency moves by k U (1e-10);
  // 1e-7 relative leaves room for the sections being solved at a frequency 1e-10 away.
  const sk::HydroDatabase b = hydro::compute_hull_database(box_settings(1e-9));
  EXPECT_NE(a.content_hash, b.content_hash);
  for (std::size_t f = 0; f < a.frequency_count(); ++f) {
    EXPECT_LT(largest(b.added_mass[f] - a.added_mass[f]), 1e-7 * largest(a.added_mass[f]));
    EXPECT_LT(largest(b.damping[f] - a.damping[f]), 1e-7 * largest(a.damping[f]));
  }
  for (std::size_t k = 0; k < a.excitation.size(); ++k) {
    EXPECT_LT((b.excitation[k] - a.excitation[k]).norm(), 1e-7 * a.excitation[k].norm()) << k;
  }
}

TEST(ForwardSpeed, TimmanNewmanRelations) {
  // A_ij(U) = A_ji(-U), B_ij(U) = B_ji(-U) (Timman & Newman 1962): the zero-speed sums are the same at +-U and
  // symmetric, so the relations hold to rounding (1e-12 of the largest entry).
  const sk::HydroDatabase plus = hydro::compute_hull_database(box_settings(3.0));
  const sk::HydroDatabase minus = hydro::compute_hull_database(box_settings(-3.0));
  for (std::size_t f = 0; f < plus.frequency_count(); ++f) {
    EXPECT_LT(largest(plus.added_mass[f] - minus.added_mass[f].transpose()), 1e-12 * largest(plus.added_mass[f]));
    EXPECT_LT(largest(plus.damping[f] - minus.damping[f].transpose()), 1e-12 * largest(plus.damping[f]));
    // The speed makes the couplings unsymmetric: A35 != A53, B35 != B53 (by 2 U / w^2 B33 and 2 U A33).
    EXPECT_GT(std::fabs(plus.added_mass[f](kHeave, kPitch) - plus.added_mass[f](kPitch, kHeave)),
              1e-3 * std::fabs(plus.added_mass[f](kHeave, kHeave)));
    EXPECT_GT(std::fabs(plus.damping[f](kHeave, kPitch) - plus.damping[f](kPitch, kHeave)),
              1e-2 * std::fabs(plus.damping[f](kHeave, kHeave)));
  }
}

TEST(ForwardSpeed, HeavePitchAndSwayYawTermsByHand) {
  // STF's formulas written out element by element (the library uses the matrix form with E) from the zero-speed
  // database at w = 0.8 rad/s, U = 2.5 m/s, in the database's body axes (the formulas are the same there: every term
  // pairs indices of equal sign parity). Tolerance: rounding, 1e-12 of the largest entry.
  const double u = 2.5;
  const std::size_t f = 1;
  const double w = 0.8, w2 = w * w;
  const sk::HydroDatabase zero = hydro::compute_hull_database(box_settings(0.0));
  const sk::HydroDatabase moving = hydro::compute_hull_database(box_settings(u));
  const sk::Matrix6d& a0 = zero.added_mass[f];
  const sk::Matrix6d& b0 = zero.damping[f];
  sk::Matrix6d a = a0, b = b0;
  a(kHeave, kPitch) = a0(kHeave, kPitch) - u / w2 * b0(kHeave, kHeave);
  a(kPitch, kHeave) = a0(kPitch, kHeave) + u / w2 * b0(kHeave, kHeave);
  b(kHeave, kPitch) = b0(kHeave, kPitch) + u * a0(kHeave, kHeave);
  b(kPitch, kHeave) = b0(kPitch, kHeave) - u * a0(kHeave, kHeave);
  a(kPitch, kPitch) = a0(kPitch, kPitch) + u * u / w2 * a0(kHeave, kHeave);
  b(kPitch, kPitch) = b0(kPitch, kPitch) + u * u / w2 * b0(kHeave, kHeave);
  a(kSway, kYaw) = a0(kSway, kYaw) + u / w2 * b0(kSway, kSway);
  a(kYaw, kSway) = a0(kYaw, kSway) - u / w2 * b0(kSway, kSway);
  b(kSway, kYaw) = b0(kSway, kYaw) - u * a0(kSway, kSway);
  b(kYaw, kSway) = b0(kYaw, kSway) + u * a0(kSway, kSway);
  a(kYaw, kYaw) = a0(kYaw, kYaw) + u * u / w2 * a0(kSway, kSway);
  b(kYaw, kYaw) = b0(kYaw, kYaw) + u * u / w2 * b0(kSway, kSway);
  a(kRoll, kYaw) = a0(kRoll, kYaw) + u / w2 * b0(kRoll, kSway);
  a(kYaw, kRoll) = a0(kYaw, kRoll) - u / w2 * b0(kSway, kRoll);
  b(kRoll, kYaw) = b0(kRoll, kYaw) - u * a0(kRoll, kSway);
  b(kYaw, kRoll) = b0(kYaw, kRoll) + u * a0(kSway, kRoll);
  EXPECT_LT(largest(moving.added_mass[f] - a), 1e-12 * largest(a));
  EXPECT_LT(largest(moving.damping[f] - b), 1e-12 * largest(b));
  // A(inf) has no speed terms (they vanish like 1 / w^2 or carry B(w) -> 0).
  EXPECT_EQ(*moving.added_mass_infinite, *zero.added_mass_infinite);
  // Pitch damping grows like U^2 (STF): B55(2U) - B55(0) = 4 (B55(U) - B55(0)).
  const sk::RadiationCoefficients twice = sk::with_forward_speed(a0, b0, 2.0 * u, w);
  EXPECT_NEAR(twice.damping(kPitch, kPitch) - b0(kPitch, kPitch), 4.0 * (b(kPitch, kPitch) - b0(kPitch, kPitch)),
              1e-12 * b(kPitch, kPitch));
}

TEST(ForwardSpeed, EncounterFrequency) {
  // w_e = w - (w^2 / g) U cos(heading), heading = propagation relative to the bow (0 following, pi head seas).
  const double w = 0.8, u = 5.0, k = w * w / kG;
  EXPECT_NEAR(sk::encounter_frequency(w, kPi, u, kG), w + k * u, 1e-15);  // head seas: higher
  EXPECT_GT(sk::encounter_frequency(w, kPi, u, kG), w);
  EXPECT_LT(sk::encounter_frequency(w, 0.0, u, kG), w);  // following seas: lower
  EXPECT_NEAR(sk::encounter_frequency(w, 0.5 * kPi, u, kG), w, 1e-15);  // beam seas: the same
  EXPECT_LT(sk::encounter_frequency(2.0, 0.0, u, kG), 0.0);  // overtaking short following waves
  // Strip theory's beta (anticlockwise, the same cosine) and its lower bound of |w_e|.
  hydro::StripTheoryInput in;
  for (int i = 0; i <= 4; ++i) in.stations.push_back({-8.0 + 4.0 * i, {{0.0, -2.0}, {4.0, -2.0}, {4.0, 0.0}}});
  in.omegas = {w, 1.95};
  in.headings = {0.0, kPi};
  in.speed_m_s = u;
  const hydro::StripTheoryResult r = hydro::strip_theory(in);
  EXPECT_NEAR(r.encounter_frequency[0][1], w + k * u, 1e-15);
  EXPECT_NEAR(r.encounter_frequency[0][0], w - k * u, 1e-15);
  EXPECT_EQ(r.encounter_frequency[1][0], in.min_encounter_frequency_rad_s);  // 1.95 - 0.3876 * 5 = 0.012
}

TEST(ForwardSpeed, DiffractionMomentArmAssembledByHand) {
  // X_j^D = sum_k w_k e^{-i k x_k cos beta} f_j^D(x_k), X5^D = -sum (x_k + U / (i w_e)) ..., X6^D = +sum (x_k +
  // U / (i w_e)) ... with each section's f^D from its potentials at w_e (conjugated for w_e < 0); Froude-Krylov
  // unchanged by the speed. Same operations in another order: 1e-12 relative.
  const double u = 4.0, w = 1.1;
  hydro::StripTheoryInput in;
  const std::vector<Eigen::Vector2d> box = {{0.0, -2.0}, {4.0, -2.0}, {4.0, 0.0}};
  const std::vector<Eigen::Vector2d> vee = {{0.0, -1.5}, {3.0, 0.0}};
  in.stations = {{-9.0, vee}, {-3.0, box}, {4.0, box}, {9.0, vee}};
  in.omegas = {w};
  in.headings = {0.4, 2.5};  // w_e = 1.1 - 0.1233 * 4 * cos 0.4 = 0.646 (following-ish) and 1.1 + 0.395
  in.panels_per_section = 12;
  const hydro::StripTheoryResult zero = hydro::strip_theory(in);
  in.speed_m_s = u;
  const hydro::StripTheoryResult moving = hydro::strip_theory(in);
  const double k = w * w / kG;
  const std::vector<double> weight = {3.0, 6.5, 6.0, 2.5};
  for (std::size_t h = 0; h < in.headings.size(); ++h) {
    const double beta = in.headings[h];
    const double we = w - k * u * std::cos(beta);
    EXPECT_NEAR(moving.encounter_frequency[0][h], we, 1e-14);
    Eigen::Matrix<cd, 6, 1> diff = Eigen::Matrix<cd, 6, 1>::Zero();
    for (std::size_t s = 0; s < in.stations.size(); ++s) {
      hydro::SectionContour contour(in.stations[s].contour);
      contour = contour.refined(12);
      const hydro::SectionBem bem(contour, in.rho, in.g);
      const hydro::RadiationSolution rad = bem.solve(std::fabs(we));
      const hydro::SectionExcitation f = bem.excitation(rad, w, std::sin(beta));
      const double x = in.stations[s].x;
      const cd phase = std::exp(cd(0.0, -k * x * std::cos(beta))) * weight[s];
      const cd arm = x + u / cd(0.0, we);
      diff(kSway) += phase * f.diffraction(hydro::kSway);
      diff(kHeave) += phase * f.diffraction(hydro::kHeave);
      diff(kRoll) += phase * f.diffraction(hydro::kRoll);
      diff(kPitch) += -arm * phase * f.diffraction(hydro::kHeave);
      diff(kYaw) += arm * phase * f.diffraction(hydro::kSway);
    }
    EXPECT_LT((moving.diffraction[0][h] - diff).norm(), 1e-12 * diff.norm()) << h;
    EXPECT_LT((moving.froude_krylov[0][h] - zero.froude_krylov[0][h]).norm(), 1e-12 * zero.froude_krylov[0][h].norm());
    // The speed changes the diffraction pitch moment by more than 10 % here (an effect, not rounding).
    EXPECT_GT(std::abs(moving.diffraction[0][h](kPitch) - zero.diffraction[0][h](kPitch)),
              0.1 * std::abs(zero.diffraction[0][h](kPitch)));
  }
}

TEST(ForwardSpeed, NegativeEncounterFrequencyIsTheConjugateProblem) {
  // A hull overtaking the waves sees e^{i w_e t} with w_e < 0: the sections' potentials are the conjugates of those
  // at |w_e|, so their added mass and damping are those at |w_e| and a real motion stays real. The database's RAO
  // then solves at the signed w_e. Check: the strip-theory sums at w_e < 0 equal those at +|w_e| (1e-12).
  hydro::StripTheoryInput in;
  for (int i = 0; i <= 4; ++i) in.stations.push_back({-8.0 + 4.0 * i, {{0.0, -2.0}, {4.0, -2.0}, {4.0, 0.0}}});
  in.omegas = {1.8};
  in.headings = {0.0};
  in.speed_m_s = 7.0;  // w_e = 1.8 - 0.3303 * 7 = -0.512
  const hydro::StripTheoryResult r = hydro::strip_theory(in);
  const double we = r.encounter_frequency[0][0];
  ASSERT_LT(we, 0.0);
  in.speed_m_s = 0.0;
  in.omegas = {-we};
  const hydro::StripTheoryResult at_abs = hydro::strip_theory(in);
  EXPECT_LT(largest(r.encounter_added_mass[0][0] - at_abs.added_mass[0]), 1e-12 * largest(at_abs.added_mass[0]));
  EXPECT_LT(largest(r.encounter_damping[0][0] - at_abs.damping[0]), 1e-12 * largest(at_abs.damping[0]));
}

TEST(ForwardSpeed, SpeedTermsDoNoWorkAndAHeadSeaResonanceAppears) {
  // (1) The speed adds to B an antisymmetric part U (A0 E - E^T A0) (A0 symmetric) and the symmetric part
  // (U^2 / w^2) E^T B0 E = diag(..., B0_33, B0_22) (U / w)^2 in pitch and yaw, positive semi-definite: the speed terms
  // take no energy from the flow into the hull. Checked as sym(B(U)) - B0 >= 0 (-1e-12 of the largest entry: rounding).
  hydro::HullDatabaseSettings s = box_settings(3.0);
  const double fn = 3.0 / std::sqrt(kG * 30.0);  // Froude number 0.17
  EXPECT_NEAR(fn, 0.175, 1e-3);
  s.frequencies_rad_s = hydro::HullDatabaseSettings::linear_frequencies(41, 0.6, 2.6);
  s.headings_rad = {0.0, kPi};
  s.radii_of_gyration_m = Eigen::Vector3d(3.0, 7.5, 7.5);
  const sk::HydroDatabase moving = hydro::compute_hull_database(s);
  s.forward_speed_m_s = 0.0;
  const sk::HydroDatabase zero = hydro::compute_hull_database(s);
  for (std::size_t f = 0; f < zero.frequency_count(); ++f) {
    const sk::Matrix6d& b = moving.damping[f];
    const Eigen::SelfAdjointEigenSolver<sk::Matrix6d> eig(0.5 * (b + b.transpose()) - zero.damping[f]);
    EXPECT_GE(eig.eigenvalues().minCoeff(), -1e-12 * largest(b));
  }
  // (2) Head seas (STF's and Journee's observation for ships at Fn 0.2-0.3): at speed the hull meets the waves at
  // w_e = w + k U, so the heave resonance (an encounter frequency) falls in longer waves, where the excitation is
  // still large, and heave and pitch show a resonant peak above their long-wave values; at rest this heavily damped
  // box's RAOs only fall off. The peak's encounter frequency lies within 10 % of the undamped heave natural frequency
  // w_n (C33 = w_n^2 (m + A33(w_n)), from the zero-speed database; the pitch coupling and damping shift it somewhat);
  // the cancellation of the heave excitation near k L = 2 pi, a property of the wave, stays at the same wave
  // frequency (within 0.1 rad/s, the grid's two steps).
  const double mass = 1025.0 * 30.0 * 8.0 * 2.0;
  double wn = 0.0;
  for (std::size_t f = 1; f < zero.frequency_count() && wn == 0.0; ++f) {
    const auto z = [&](std::size_t i) {
      const double w = zero.frequencies_rad_s[i];
      return zero.restoring(kHeave, kHeave) - w * w * (mass + zero.added_mass[i](kHeave, kHeave));
    };
    if (z(f - 1) > 0.0 && z(f) <= 0.0) {
      const double u = z(f - 1) / (z(f - 1) - z(f));
      wn = zero.frequencies_rad_s[f - 1] + u * (zero.frequencies_rad_s[f] - zero.frequencies_rad_s[f - 1]);
    }
  }
  ASSERT_GT(wn, 0.0);
  const auto rao = [](const sk::HydroDatabase& db, std::size_t f, int dof) {
    const double w = db.frequencies_rad_s[f], slope = dof == kPitch ? w * w / kG : 1.0;
    return std::abs(db.motion_rao[db.at(1, f)](dof)) / slope;
  };
  std::size_t peak = 0, dip0 = 0, dipu = 0;
  for (std::size_t f = 0; f < zero.frequency_count(); ++f) {
    if (rao(moving, f, kHeave) > rao(moving, peak, kHeave)) peak = f;
    const double w = zero.frequencies_rad_s[f];
    if (w > 1.2 && w < 1.8) {
      if (dip0 == 0 || rao(zero, f, kHeave) < rao(zero, dip0, kHeave)) dip0 = f;
      if (dipu == 0 || rao(moving, f, kHeave) < rao(moving, dipu, kHeave)) dipu = f;
    }
    if (w < 1.4) {  // at rest no peak before the first cancellation: falling all the way
      EXPECT_LT(rao(zero, f + 1, kHeave), rao(zero, f, kHeave)) << "zero speed, w " << w;
    }
  }
  const double wp = moving.frequencies_rad_s[peak];
  const double we = sk::encounter_frequency(wp, kPi, 3.0, kG);
  std::printf("head seas at 3 m/s: heave peak %.3f at w %.2f rad/s (w_e %.3f; w_n %.3f), pitch/k there %.3f (at rest "
              "%.3f, %.3f); heave minimum at w %.2f (rest %.2f)\n",
              rao(moving, peak, kHeave), wp, we, wn, rao(moving, peak, kPitch), rao(zero, peak, kHeave),
              rao(zero, peak, kPitch), moving.frequencies_rad_s[dipu], zero.frequencies_rad_s[dip0]);
  EXPECT_GT(rao(moving, peak, kHeave), 1.05);
  EXPECT_GT(rao(moving, peak, kPitch), 1.05);
  EXPECT_LT(rao(zero, peak, kHeave), 0.9);
  EXPECT_NEAR(we, wn, 0.1 * wn);
  EXPECT_NEAR(moving.frequencies_rad_s[dipu], zero.frequencies_rad_s[dip0], 0.1 + 1e-9);
  // Long waves still ride the surface: |heave RAO| at 0.6 rad/s within 5 % of 1 at speed and at rest.
  EXPECT_NEAR(std::abs(moving.motion_rao[moving.at(1, 0)](kHeave)), 1.0, 0.05);
  EXPECT_NEAR(std::abs(zero.motion_rao[zero.at(1, 0)](kHeave)), 1.0, 0.05);
}
