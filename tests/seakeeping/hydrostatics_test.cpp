// Hydrostatics against closed form (box, V-section prism, parabolic waterplane), the Gunnerus table raw and scaled to
// the documented hydrostatics, and the station contours used by strip theory.
#include "marops/models/seakeeping/hydrostatics.hpp"
#include "marops/models/seakeeping/restoring.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "marops/core/error.hpp"
#include "marops/models/seakeeping/hull_scaling.hpp"
#include "marops/models/seakeeping/hull_sections.hpp"

using namespace marops::models::seakeeping;

namespace {

// A table from a half-breadth function on uniform stations and waterlines.
template <typename F>
HullOffsets table(double length, int stations, double depth, int waterlines, F y) {
  HullOffsets h;
  for (int i = 0; i < stations; ++i) h.stations_m.push_back(length * i / (stations - 1));
  for (int j = 0; j < waterlines; ++j) h.waterlines_m.push_back(depth * j / (waterlines - 1));
  for (double z : h.waterlines_m) {
    std::vector<double> row;
    for (double x : h.stations_m) row.push_back(y(x, z));
    h.half_breadth_m.push_back(row);
  }
  return h;
}

const std::string gunnerus_path = std::string(MAROPS_SOURCE_DIR) + "/scenarios/data/gunnerus_hull_offsets.csv";

// Documented R/V Gunnerus hydrostatics (scenarios/parameters/gunnerus_vessel.json, VERES model GunnerusL35).
RestoringParameters gunnerus_parameters(double ap_from_aft_end_m) {
  RestoringParameters p;
  p.draught_m = 2.786;
  p.volume_m3 = 560.12;
  p.restoring_heave_n_per_m = 2.836e6;
  p.restoring_heave_pitch_n = 4.217e6;
  p.lcg_rel_ap_m = 15.56;  // 1.39 m aft of midship on Lpp 33.9 m
  p.ap_from_aft_end_m = ap_from_aft_end_m;
  return p;
}

}  // namespace

TEST(Hydrostatics, BoxMatchesClosedForm) {
  // L x B x D box at a draught between waterlines: every integrand is linear, so the result is exact to rounding.
  const double L = 30.0, B = 8.0, T = 2.3;
  const auto box = table(L, 7, 5.0, 6, [&](double, double) { return B / 2; });
  const auto h = compute_hydrostatics(box, T);
  EXPECT_NEAR(h.volume_m3, L * B * T, 1e-10);
  EXPECT_NEAR(h.waterplane_area_m2, L * B, 1e-10);
  EXPECT_NEAR(h.lcb_m, L / 2, 1e-12);
  EXPECT_NEAR(h.lcf_m, L / 2, 1e-12);
  EXPECT_NEAR(h.vcb_m, T / 2, 1e-12);
  EXPECT_NEAR(h.bm_t_m, B * B / (12 * T), 1e-12);
  EXPECT_NEAR(h.bm_l_m, L * L / (12 * T), 1e-10);
  EXPECT_NEAR(h.gm_t_m(3.0), T / 2 + B * B / (12 * T) - 3.0, 1e-12);
}

TEST(Hydrostatics, VSectionPrismMatchesClosedForm) {
  // Wedge sections y = k z (linear in z: exact between waterlines), constant along x (exact trapezoid in x).
  const double L = 20.0, k = 1.5, T = 1.7;
  const auto wedge = table(L, 5, 3.0, 4, [&](double, double z) { return k * z; });
  const auto h = compute_hydrostatics(wedge, T);
  const double b = k * T;                      // waterline half-breadth
  EXPECT_NEAR(h.volume_m3, L * b * T, 1e-10);  // triangle 2 * (b T / 2) per metre
  EXPECT_NEAR(h.waterplane_area_m2, 2 * b * L, 1e-10);
  EXPECT_NEAR(h.vcb_m, 2 * T / 3, 1e-12);
  EXPECT_NEAR(h.bm_t_m, (2.0 / 3.0) * b * b * b * L / (L * b * T), 1e-12);
  EXPECT_NEAR(h.lcb_m, L / 2, 1e-12);
}

TEST(Hydrostatics, ParabolicWaterplaneConvergesToClosedForm) {
  // Wall-sided hull with a parabolic waterline y = (B/2)(1 - s^2), s = 2x/L - 1. Closed form: A = (2/3) L B,
  // V = A T, I_T = (2/3)(B/2)^3 (16/35) L, I_L = B L^3 / 30 (about midship = the centre of flotation by symmetry).
  // The table is the chord polygon of the parabola, so the error is second order: for A it is exactly the trapezoid
  // error -2 L h^2 y'' / 12 = (2/3) L B (h/L)^2 * 2 ... relative 2 (h/L)^2 = 1.25e-5 at h = L/400 (asserted at 2e-5);
  // I_T and I_L carry errors of the same order (asserted at 1e-4).
  const double L = 40.0, B = 10.0, T = 2.0;
  const auto y = [&](double x, double) {
    const double s = 2 * x / L - 1;
    return B / 2 * (1 - s * s);
  };
  const auto h = compute_hydrostatics(table(L, 401, 4.0, 3, y), T);
  const double A = 2.0 / 3.0 * L * B;
  EXPECT_NEAR(h.waterplane_area_m2 / A, 1.0, 2e-5);
  EXPECT_NEAR(h.volume_m3 / (A * T), 1.0, 2e-5);
  EXPECT_NEAR(h.lcf_m, L / 2, 1e-9);
  EXPECT_NEAR(h.vcb_m, T / 2, 1e-12);
  EXPECT_NEAR(h.waterplane_inertia_t_m4 / (2.0 / 3.0 * std::pow(B / 2, 3) * 16.0 / 35.0 * L), 1.0, 1e-4);
  EXPECT_NEAR(h.waterplane_inertia_l_m4 / (B * L * L * L / 30.0), 1.0, 1e-4);
  // Halving the spacing reduces the area error by 4 (second order).
  const double e1 = compute_hydrostatics(table(L, 21, 4.0, 3, y), T).waterplane_area_m2 - A;
  const double e2 = compute_hydrostatics(table(L, 41, 4.0, 3, y), T).waterplane_area_m2 - A;
  EXPECT_NEAR(e1 / e2, 4.0, 1e-9);
}

TEST(Hydrostatics, DraughtOutsideTheTableIsAConfigError) {
  const auto box = table(10.0, 3, 2.0, 3, [](double, double) { return 1.0; });
  EXPECT_THROW(compute_hydrostatics(box, 2.5), marops::Error);
  EXPECT_THROW(compute_hydrostatics(box, 0.0), marops::Error);
  auto open = box;
  open.half_breadth_m[2][1] = std::nan("");  // station 1 ends at z = 1 with breadth: a draught of 1.5 m floods it
  try {
    compute_hydrostatics(open, 1.5);
    FAIL();
  } catch (const marops::Error& e) {
    EXPECT_NE(std::string(e.what()).find("immerses the top of station x = 5 m"), std::string::npos) << e.what();
  }
}

TEST(Hydrostatics, StationContoursCloseTheSectionAreas) {
  const double L = 20.0, k = 1.5, T = 1.7;
  const auto wedge = table(L, 5, 3.0, 4, [&](double, double z) { return k * z; });
  const auto stations = station_contours(wedge, T);
  ASSERT_EQ(stations.size(), 5u);
  const auto& c = stations[2].contour;
  EXPECT_DOUBLE_EQ(c.front().x(), 0.0);
  EXPECT_DOUBLE_EQ(c.front().y(), -T);  // keel at the baseline, T below the waterline
  EXPECT_DOUBLE_EQ(c.back().y(), 0.0);
  EXPECT_NEAR(c.back().x(), k * T, 1e-12);
  EXPECT_NEAR(section_area_m2(stations[2]), k * T * T, 1e-12);
}

TEST(Hydrostatics, GunnerusRawAndScaled) {
  HullOffsets hull;
  try {
    hull = read_hull_offsets_csv(gunnerus_path);
  } catch (const marops::Error& e) {
    GTEST_SKIP() << e.what();
  }
  const double T = 2.786, rho = 1025.0, g = 9.81, kg = 2.79, lpp = 33.9;
  const auto raw = compute_hydrostatics(hull, T);
  // The aft perpendicular: Lpp aft of the forward end of the design waterline (the forward perpendicular).
  const double ap = raw.waterline_fwd_m - lpp;
  const auto targets = targets_from_restoring(gunnerus_parameters(ap));
  const auto fit = scale_hull_to_targets(hull, targets, ScalingMode::proportional);
  const auto& s = fit.scaled;
  auto print = [&](const char* name, const Hydrostatics& h) {
    std::printf(
        "%-7s V %.2f m3  Awp %.2f m2  LCB %.3f  LCF %.3f  KB %.3f m (from aft end / baseline)  BMt %.3f  BMl %.2f"
        "  GMt %.3f  GMl %.2f m (KG %.2f)  C33 %.4g N/m  C35 %.4g N  C44 %.4g  C55 %.4g\n",
        name, h.volume_m3, h.waterplane_area_m2, h.lcb_m, h.lcf_m, h.vcb_m, h.bm_t_m, h.bm_l_m, h.gm_t_m(kg),
        h.gm_l_m(kg), kg, rho * g * h.waterplane_area_m2, -rho * g * h.waterplane_area_m2 * (h.lcf_m - targets.lcb_m),
        rho * g * h.volume_m3 * h.gm_t_m(kg), rho * g * h.volume_m3 * h.gm_l_m(kg));
  };
  std::printf("waterline %.3f to %.3f m from the aft end; AP at %.3f m; targets V %.2f Awp %.2f LCB %.3f LCF %.3f\n",
              raw.waterline_aft_m, raw.waterline_fwd_m, ap, targets.volume_m3, targets.waterplane_area_m2,
              targets.lcb_m, targets.lcf_m);
  print("raw", raw);
  print("scaled", s);
  const auto c = restoring_matrix(s, kg, targets.lcb_m, rho, g);
  std::printf("scaled restoring about the CG: C33 %.4g C35 %.4g C44 %.4g C55 %.4g (free trim %.4g)\n", c(2, 2),
              c(2, 4), c(3, 3), c(4, 4), c(4, 4) - c(2, 4) * c(2, 4) / c(2, 2));
  EXPECT_NEAR(c(2, 4) / 4.217e6, 1.0, 0.005);
  std::printf("scaling a0 %.4f a1 %.4f b0 %.4f b1 %.4f; y'/y in [%.3f, %.3f]\n", fit.coefficients[0],
              fit.coefficients[1], fit.coefficients[2], fit.coefficients[3], fit.min_factor, fit.max_factor);
  // The README's figures for the raw table (about 485 m3, 270 m2, LCB about 16.9 m): within 2 %.
  EXPECT_NEAR(raw.volume_m3 / 485.0, 1.0, 0.02);
  EXPECT_NEAR(raw.waterplane_area_m2 / 270.0, 1.0, 0.02);
  EXPECT_NEAR(raw.lcb_m, 16.9, 0.3);
  // The scaled table matches the targets (the solve is exact; 0.5 % is the acceptance the hull data allows).
  EXPECT_NEAR(s.volume_m3 / targets.volume_m3, 1.0, 0.005);
  EXPECT_NEAR(s.waterplane_area_m2 / targets.waterplane_area_m2, 1.0, 0.005);
  EXPECT_NEAR(s.waterplane_area_m2 / 282.0, 1.0, 0.005);
  EXPECT_NEAR(s.lcb_m - targets.lcb_m, 0.0, 0.005 * lpp);
  EXPECT_NEAR(s.lcf_m - targets.lcf_m, 0.0, 0.005 * lpp);
  // C35/C33 = -(x_F - x_CG) = 1.49 m in the vessel model's axes.
  EXPECT_NEAR(-(s.lcf_m - targets.lcb_m), 4.217e6 / 2.836e6, 0.005 * lpp);
  // A smooth distortion (measured: y'/y from 0.86 to 1.40, the largest near the keel aft; the waterline changes by
  // a0 + a1 xi = 0.085 + 0.44 xi, i.e. -14 % at the transom to +31 % at the stem). Bounds: 0.8 and 1.5.
  EXPECT_GT(fit.min_factor, 0.8);
  EXPECT_LT(fit.max_factor, 1.5);
  // The stations from the scaled table integrate to the scaled volume (trapezoid over x of the contour areas).
  const auto stations = station_contours(fit.hull, T);
  double volume = 0.0;
  for (std::size_t i = 1; i < stations.size(); ++i)
    volume += 0.5 * (stations[i].x_m - stations[i - 1].x_m) *
              (section_area_m2(stations[i]) + section_area_m2(stations[i - 1]));
  // Stations are only those cutting the waterplane: the ends with zero waterline breadth carry no area here.
  EXPECT_NEAR(volume / s.volume_m3, 1.0, 0.01);
}

TEST(Hydrostatics, RestoringMatrixOfABox) {
  // Box L 30, B 8, T 2.3, KG 3: C33 = rho g L B, C44 = rho g V GM_T, C55 = rho g V GM_L about the centre of flotation;
  // about a point d aft of it C35 = rho g A d and C55 grows by rho g A d^2, leaving the free-trim stiffness unchanged.
  const double L = 30.0, B = 8.0, T = 2.3, kg = 3.0, rho = 1025.0, g = 9.81;
  const auto box = table(L, 7, 5.0, 6, [&](double, double) { return B / 2; });
  const auto h = compute_hydrostatics(box, T);
  const double rg = rho * g, V = L * B * T;
  const auto c0 = restoring_matrix(h, kg, L / 2, rho, g);
  EXPECT_NEAR(c0(2, 2) / (rg * L * B), 1.0, 1e-12);
  EXPECT_NEAR(c0(2, 4), 0.0, 1e-6);
  EXPECT_NEAR(c0(3, 3) / (rg * V * (T / 2 + B * B / (12 * T) - kg)), 1.0, 1e-12);
  EXPECT_NEAR(c0(4, 4) / (rg * V * (T / 2 + L * L / (12 * T) - kg)), 1.0, 1e-12);
  const double d = 4.0;
  const auto c1 = restoring_matrix(h, kg, L / 2 + d, rho, g);  // reference d forward of the LCF
  EXPECT_NEAR(c1(2, 4) / (rg * L * B * d), 1.0, 1e-12);       // LCF aft of the point: C35 > 0
  EXPECT_NEAR((c1(4, 4) - c1(2, 4) * c1(2, 4) / c1(2, 2)) / c0(4, 4), 1.0, 1e-12);
  EXPECT_EQ(c1(3, 4), 0.0);
}
