// Strip theory: long-wave limits, symmetry, reciprocity and Kramers-Kronig consistency.
#include <gtest/gtest.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <iostream>

#include "marops/core/error.hpp"
#include "marops/models/hydro/lewis.hpp"
#include "marops/models/hydro/strip_theory.hpp"

namespace hydro = marops::models::hydro;
using cd = std::complex<double>;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kRho = 1025.0;
constexpr double kG = 9.81;
enum { kSurge, kSway, kHeave, kRoll, kPitch, kYaw };

std::vector<Eigen::Vector2d> box_section(double b, double T) { return {{0.0, -T}, {b, -T}, {b, 0.0}}; }

// A ship-like hull: Lewis sections with half-beam b0 (1 - (2x/L)^2)^0.5 over a fore-aft asymmetric draft, 21 stations.
std::vector<hydro::Station> ship_hull(int stations) {
  std::vector<hydro::Station> out;
  const double L = 30.0, b0 = 4.8, T0 = 2.6;
  for (int k = 0; k < stations; ++k) {
    const double x = -0.5 * L + L * k / (stations - 1);
    const double s = 2.0 * x / L;
    const double b = b0 * std::sqrt(std::max(0.05, 1.0 - s * s));
    const double T = T0 * (1.0 - 0.15 * s);
    const double sigma = 0.75 + 0.15 * (1.0 - s * s);
    out.push_back({x, hydro::lewis_contour(hydro::lewis_section(b, T, sigma * 2 * b * T), 16).points()});
  }
  return out;
}

// Strip sums by the same trapezoidal rule as the library.
struct StripSums {
  double waterplane = 0, volume = 0, first = 0, second = 0, roll = 0, moment = 0;
};
StripSums strip_sums(const std::vector<hydro::Station>& st) {
  StripSums s;
  for (std::size_t k = 0; k < st.size(); ++k) {
    double w = 0;
    if (k > 0) w += 0.5 * (st[k].x - st[k - 1].x);
    if (k + 1 < st.size()) w += 0.5 * (st[k + 1].x - st[k].x);
    const hydro::SectionContour c(st[k].contour);
    const double b = c.half_beam(), x = st[k].x;
    s.waterplane += w * 2 * b;
    s.volume += w * c.area();
    s.first += w * 2 * b * x;
    s.second += w * 2 * b * x * x;
    s.moment += w * c.area() * x;
    s.roll += w * (2.0 * b * b * b / 3.0 + c.area() * c.centroid_z());
  }
  return s;
}
}  // namespace

TEST(StripTheory, LongWaveLimitsOfTheExcitation) {
  // omega = 0.1 rad/s (wavelength 6 km on a 30 m hull): heave force -> rho g A_wp, pitch moment -> rho g I_L times the
  // wave slope i k cos(beta) (plus -rho g S_x, S_x = int 2 b x dx, the heave force's moment rho g k int x A dx and
  // the diffraction's -omega^2 A53 of an asymmetric hull: what pitches a hull in long beam waves),
  // roll moment -> the buoyancy roll stiffness rho g int (2 b^3 / 3 + A z_B) dx times the slope -i k sin(beta) plus the
  // sway-roll inertia i omega^2 sin(beta) A24, sway force -> (rho V + A22) times the water's acceleration
  // i omega^2 sin(beta). The neglected terms are of relative order k T and k a33 / (rho 2 b) (about 1 % here), so 3 %.
  const auto stations = ship_hull(21);
  const StripSums s = strip_sums(stations);
  hydro::StripTheoryInput in;
  in.stations = stations;
  const double omega = 0.1, k = omega * omega / kG;
  in.omegas = {omega};
  in.headings = {kPi, 0.5 * kPi, 0.25 * kPi};
  const auto r = hydro::strip_theory(in);
  for (std::size_t h = 0; h < in.headings.size(); ++h) {
    const double beta = in.headings[h];
    const hydro::Vector6cd X = r.excitation(0, h);
    EXPECT_NEAR(X(kHeave).real() / (kRho * kG * s.waterplane), 1.0, 0.03) << beta;
    // f3(x) -> rho g (2 b - k A) - omega^2 (a33 - i b33 / omega) per unit length, times e^{-i k x cos(beta)}.
    const cd pitch = kRho * kG * (-s.first + k * s.moment + cd(0, k * std::cos(beta)) * s.second) -
                     omega * omega * cd(r.added_mass[0](kPitch, kHeave), -r.damping[0](kPitch, kHeave) / omega);
    EXPECT_LT(std::abs(X(kPitch) - pitch), 0.03 * std::abs(pitch)) << beta << " " << X(kPitch) << " " << pitch;
    if (std::abs(std::sin(beta)) > 0.5) {
      const cd roll_fk = cd(0, -k * std::sin(beta)) * kRho * kG * s.roll;
      EXPECT_LT(std::abs(r.froude_krylov[0][h](kRoll) - roll_fk), 0.03 * std::abs(roll_fk)) << beta;
      const cd roll = roll_fk + cd(0, omega * omega * std::sin(beta)) * r.added_mass[0](kRoll, kSway);
      EXPECT_LT(std::abs(X(kRoll) - roll), 0.03 * std::abs(roll)) << beta << " " << X(kRoll) << " " << roll;
      const cd sway = cd(0, omega * omega * std::sin(beta)) * (kRho * s.volume + r.added_mass[0](kSway, kSway));
      EXPECT_LT(std::abs(X(kSway) - sway), 0.03 * std::abs(sway)) << beta << " " << X(kSway) << " " << sway;
    }
  }
}

TEST(StripTheory, SymmetryReciprocityAndSigns) {
  const auto stations = ship_hull(11);
  hydro::StripTheoryInput in;
  in.stations = stations;
  in.omegas = {0.5, 1.0, 1.6};
  in.headings = {0.0, kPi, 0.25 * kPi, 1.75 * kPi, 0.5 * kPi, 1.5 * kPi};
  const auto r = hydro::strip_theory(in);
  for (std::size_t i = 0; i < in.omegas.size(); ++i) {
    const auto& A = r.added_mass[i];
    const auto& B = r.damping[i];
    // Port/starboard symmetry: no coupling between (heave, pitch) and (sway, roll, yaw); surge is left out.
    for (int p : {kHeave, kPitch}) {
      for (int q : {kSway, kRoll, kYaw}) {
        EXPECT_EQ(A(p, q), 0.0);
        EXPECT_EQ(A(q, p), 0.0);
        EXPECT_EQ(B(p, q), 0.0);
      }
    }
    // Zero speed: A and B symmetric. Only A24 / A42 come from two different 2-D integrals, equal to about 1 % of
    // sqrt(A22 A44) at 16 panels (first-order convergence, see the section tests).
    for (int p = 1; p < 6; ++p) {
      for (int q = 1; q < 6; ++q) {
        EXPECT_NEAR(A(p, q), A(q, p), 0.015 * std::sqrt(A(p, p) * A(q, q))) << p << q;
        EXPECT_NEAR(B(p, q), B(q, p), 0.015 * std::sqrt(B(p, p) * B(q, q)) + 1e-9) << p << q;
      }
      EXPECT_GE(B(p, p), 0.0);
      EXPECT_GT(A(p, p), 0.0);
    }
    // Head and following seas excite no sway, roll or yaw.
    for (std::size_t h : {0u, 1u}) {
      const auto X = r.excitation(i, h);
      for (int q : {kSway, kRoll, kYaw}) EXPECT_LT(std::abs(X(q)), 1e-9 * std::abs(X(kHeave))) << h;
    }
    // Mirror headings beta and -beta: heave and pitch equal, sway, roll and yaw opposite.
    for (const auto& [a, b] : {std::pair<std::size_t, std::size_t>{2, 3}, {4, 5}}) {
      const auto Xa = r.excitation(i, a), Xb = r.excitation(i, b);
      for (int q : {kHeave, kPitch}) EXPECT_LT(std::abs(Xa(q) - Xb(q)), 1e-9 * std::abs(Xa(kHeave)));
      for (int q : {kSway, kRoll, kYaw}) EXPECT_LT(std::abs(Xa(q) + Xb(q)), 1e-9 * std::abs(Xa(kHeave)));
    }
  }
  EXPECT_THROW(hydro::strip_theory([] {
                 hydro::StripTheoryInput bad;
                 bad.stations = {{1.0, box_section(1, 1)}, {0.0, box_section(1, 1)}};
                 bad.omegas = {1.0};
                 return bad;
               }()),
               marops::Error);
  // A bad contour is reported with its station.
  hydro::StripTheoryInput bad;
  bad.stations = {{0.0, box_section(1, 1)}, {2.0, {{0.0, -1.0}, {0.0, -0.5}, {1.0, 0.0}}}};
  bad.omegas = {1.0};
  try {
    hydro::strip_theory(bad);
    ADD_FAILURE() << "no error for a contour along the centreline";
  } catch (const marops::Error& e) {
    EXPECT_NE(std::string(e.what()).find("station 1 (x = 2.0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("centreline"), std::string::npos) << e.what();
  }
}

TEST(StripTheory, KramersKronigConsistencyOfAddedMassAndDamping) {
  // A_ij(w) - A_ij(inf) = (2 / pi) PV int_0^inf B_ij(v) / (v^2 - w^2) dv (causality of the radiation kernel). On a
  // box hull (two identical rectangular end stations, b = 2 m, T = 1 m, L = 10 m): B on 0..10 rad/s in steps of
  // 0.02, the pole removed by subtracting B(w), the tail beyond 10 rad/s from a power law fitted to B on 5..10 rad/s.
  // A(inf) from the omega -> inf sections. Tolerance 2 % of A(w) (measured: 1.2 % at worst): the quadrature, the tail
  // model, the panel method's error at high frequencies (16 panels, wavelength 0.6 m at 10 rad/s).
  hydro::StripTheoryInput in;
  in.stations = {{-5.0, box_section(2.0, 1.0)}, {5.0, box_section(2.0, 1.0)}};
  in.panels_per_section = 16;
  const double dv = 0.02;
  for (int k = 1; k <= 500; ++k) in.omegas.push_back(k * dv);
  const auto r = hydro::strip_theory(in);
  double worst = 0.0;
  for (double w : {0.6, 1.0, 1.6, 2.4}) {
    for (int p : {kSway, kHeave, kRoll}) {
      // Interpolate B(w) linearly on the grid.
      auto B = [&](std::size_t i) { return r.damping[i](p, p); };
      const double idx = w / dv - 1.0;
      const auto i0 = static_cast<std::size_t>(idx);
      const double Bw = B(i0) + (idx - i0) * (B(i0 + 1) - B(i0));
      // Trapezoidal rule from v = 0, where B = 0 (2-D damping vanishes with the frequency).
      double sum = 0.5 * dv * (0.0 - Bw) / (0.0 - w * w);
      for (std::size_t i = 0; i < in.omegas.size(); ++i) {
        const double v = in.omegas[i];
        const double wt = i + 1 == in.omegas.size() ? 0.5 * dv : dv;
        if (std::abs(v - w) < 1e-12) continue;
        sum += wt * (B(i) - Bw) / (v * v - w * w);
      }
      const std::size_t last = in.omegas.size() - 1;
      const double vmax = in.omegas.back();
      sum += Bw * std::log((vmax - w) / (vmax + w)) / (2.0 * w);  // PV int_0^vmax dv / (v^2 - w^2)
      // Tail: B ~ B(vmax) (vmax / v)^n with n from the last half of the grid; int_vmax^inf B / v^2 dv.
      const double n = std::max(1.0, -std::log(B(last) / B(last / 2)) / std::log(vmax / in.omegas[last / 2]));
      sum += B(last) / (vmax * (n + 1.0));
      const double a_kk = r.added_mass_infinite(p, p) + 2.0 / kPi * sum;
      // The direct value at w (on the grid).
      hydro::StripTheoryInput one = in;
      one.omegas = {w};
      const double a_direct = hydro::strip_theory(one).added_mass[0](p, p);
      EXPECT_NEAR(a_kk / a_direct, 1.0, 0.02) << "dof " << p << " omega " << w << " KK " << a_kk << " direct "
                                               << a_direct;
      worst = std::max(worst, std::abs(a_kk / a_direct - 1.0));
    }
  }
  std::cout << "Kramers-Kronig: worst relative difference " << worst << "\n";
}

TEST(StripTheory, TimingOfATypicalDatabase) {
  // Not asserted: prints the time of 40 frequencies x 20 stations x 36 headings (24 panels per section).
  hydro::StripTheoryInput in;
  in.stations = ship_hull(20);
  for (int k = 0; k < 40; ++k) in.omegas.push_back(0.2 + 2.8 * k / 39.0);
  for (int h = 0; h < 36; ++h) in.headings.push_back(h * kPi / 18.0);
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  const auto r = hydro::strip_theory(in);
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "strip theory: 40 frequencies x 20 stations x 36 headings in " << seconds << " s wall, " << cpu
            << " s CPU\n";
  EXPECT_EQ(r.added_mass.size(), 40u);
}
