// The equivalent-box Froude-Krylov force RAO against closed forms, and the committed table against the generator.
//
// Regenerate scenarios/data/gunnerus_force_rao.csv with:
//   MAROPS_WRITE_RAO=1 ./test_vessel --gtest_filter=ForceRao.CommittedTableIsReproducible
#include "marops/models/vessel/force_rao.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "marops/core/error.hpp"

#include "vessel_harness.hpp"

using namespace marops::models;
using vessel_test::pi;

namespace {
const char* const table_path = MAROPS_SOURCE_DIR "/scenarios/data/gunnerus_force_rao.csv";

BoxHull gunnerus() {
  BoxHull h;  // defaults: Gunnerus after 2019
  h.restoring_roll = 1025.0 * 9.81 * 560.12 * 2.304;
  h.restoring_pitch = 1025.0 * 9.81 * 560.12 * 39.015;
  return h;
}
}  // namespace

TEST(ForceRao, LongWaveLimitsEqualTheHydrostatics) {
  // k -> 0: the incident pressure is hydrostatic over a gently sloping surface. Heave -> -rho g A_wp (up for a crest),
  // roll (beam sea) -> i k C44, pitch (following sea) -> -i k C55. At w = 0.01 rad/s (kL = 3e-4) to 1e-4.
  const BoxHull hull = gunnerus();
  const double w = 0.01, k = w * w / 9.81;
  const auto t = box_froude_krylov_rao(hull, {w}, {0.0, 0.5 * pi});
  EXPECT_NEAR(t.re(0, 0, 2) / (-1025.0 * 9.81 * 282.05), 1.0, 1e-4);
  EXPECT_NEAR(t.im(0, 1, 3) / (k * hull.restoring_roll), 1.0, 1e-4);
  EXPECT_NEAR(-t.im(0, 0, 4) / (k * hull.restoring_pitch), 1.0, 1e-4);
}

TEST(ForceRao, HeadSeaHeaveEqualsTheClosedFormSinc) {
  // Head sea on a box: F3 = -rho g B e^{-k T_eq} int e^{-i k x cos beta} dx, |F3| = rho g B L e^{-kT} |sinc(k L / 2)|
  // (Jensen, Mansour and Olsen 2004, Froude-Krylov part). Quadrature error < 1e-10 relative.
  const BoxHull hull = gunnerus();
  const double length = hull.waterplane_area / hull.beam, depth = hull.displaced_volume / hull.waterplane_area;
  for (double w : {0.3, 0.8, 1.5, 2.5}) {
    const double k = w * w / 9.81;
    const auto t = box_froude_krylov_rao(hull, {w}, {pi});
    const double x = 0.5 * k * length;
    const double expected = 1025.0 * 9.81 * hull.beam * length * std::exp(-k * depth) * std::fabs(std::sin(x) / x);
    EXPECT_NEAR(std::hypot(t.re(0, 0, 2), t.im(0, 0, 2)) / expected, 1.0, 1e-9) << w;
    // A symmetric hull in waves along its centreline feels no sway, roll or yaw.
    for (int d : {1, 3, 5}) EXPECT_LT(std::hypot(t.re(0, 0, d), t.im(0, 0, d)), 1e-6 * expected) << d;
  }
}

TEST(ForceRao, PortAndStarboardSeasAreMirrorImages) {
  const auto t = box_froude_krylov_rao(gunnerus(), {0.9}, {0.5 * pi, 1.5 * pi});
  for (int d = 0; d < 6; ++d) {
    EXPECT_NEAR(std::hypot(t.re(0, 0, d), t.im(0, 0, d)), std::hypot(t.re(0, 1, d), t.im(0, 1, d)),
                1e-9 * (1.0 + std::hypot(t.re(0, 0, d), t.im(0, 0, d))));
  }
}

TEST(ForceRao, InterpolationIsLinearInFrequencyAndCubicPeriodicInHeading) {
  ForceRaoTable t;
  t.omegas = {1.0, 2.0};
  t.headings = {0.0, 0.5 * pi, pi, 1.5 * pi};
  t.resize(2, 4);
  for (std::size_t iw = 0; iw < 2; ++iw)
    for (std::size_t ih = 0; ih < 4; ++ih) t.re(iw, ih, 2) = 10.0 * iw + ih;
  double out[12];
  // At omega 1.5 the nodes are 5 + ih. Midway in (0, pi/2): the Hermite cubic through y0 = 5, y1 = 6 with the
  // Catmull-Rom tangents m0 = (6 - 8) / pi (the node before is ih 3, wrapped to -pi/2) and m1 = (7 - 5) / pi gives
  // (y0 + y1) / 2 + (pi/2) (m0 - m1) / 8 = 5.5 - 0.25.
  t.interpolate(1.5, 0.25 * pi, out);
  EXPECT_NEAR(out[4], 5.25, 1e-12);
  t.interpolate(1.5, pi, out);  // at a node: the node's value
  EXPECT_NEAR(out[4], 7.0, 1e-12);
  // Midway in the wrapping interval (3 pi/2, 2 pi): y0 = 3, y1 = 0 (ih 0), m0 = (0 - 2) / pi, m1 = (1 - 3) / pi: 1.5.
  t.interpolate(1.0, 1.75 * pi, out);
  EXPECT_NEAR(out[4], 1.5, 1e-12);
  t.interpolate(1.0, -0.25 * pi, out);  // the same heading, wrapped
  EXPECT_NEAR(out[4], 1.5, 1e-12);
  t.interpolate(5.0, 0.0, out);  // clamped in frequency
  EXPECT_NEAR(out[4], 10.0, 1e-12);
}

TEST(ForceRao, HeadingSlopeCarriesTheInterpolationInsideItsInterval) {
  // The vessel evaluates its wave coefficients at its own heading as value + slope (beta' - beta). Data linear in the
  // heading over the four nodes around the interval are interpolated exactly (Catmull-Rom tangents are then the
  // line's slope), so that is the interpolation at beta' to rounding, and the slope is the line's (here d/dbeta of
  // 10 iw + ih (1 + iw) over pi/2 per heading step, blended in omega).
  ForceRaoTable t;
  t.omegas = {1.0, 2.0};
  t.headings = {0.0, 0.5 * pi, pi, 1.5 * pi};
  t.resize(2, 4);
  for (std::size_t iw = 0; iw < 2; ++iw)
    for (std::size_t ih = 0; ih < 4; ++ih) {
      t.re(iw, ih, 2) = 10.0 * iw + ih * (1.0 + iw);
      t.im(iw, ih, 5) = -3.0 * ih + iw;
    }
  double value[12], slope[12], moved[12];
  const double beta = 0.6 * pi, delta = 0.3;  // both inside (pi/2, pi)
  t.interpolate(1.25, beta, value, slope);
  t.interpolate(1.25, beta + delta, moved);
  for (int k = 0; k < 12; ++k) EXPECT_NEAR(value[k] + slope[k] * delta, moved[k], 1e-12) << k;
  EXPECT_NEAR(slope[4], (0.75 * 1.0 + 0.25 * 2.0) / (0.5 * pi), 1e-12);
  EXPECT_NEAR(slope[11], -3.0 / (0.5 * pi), 1e-12);
  // Midway in the wrapping interval (3 pi/2, 2 pi), omega 1: y0 = 3, y1 = 0, span m0 = span m1 = -1; the cubic's
  // derivative there is (3/2 (y1 - y0) - (span m0 + span m1) / 4) / span = (-4.5 + 0.5) / (pi/2).
  t.interpolate(1.0, 1.75 * pi, value, slope);
  EXPECT_NEAR(slope[4], -4.0 / (0.5 * pi), 1e-12);
  // The slope is the derivative: a central difference of the values agrees to its O(d^2) error.
  double plus[12], minus[12];
  const double d = 1e-5;
  t.interpolate(1.0, 1.6 * pi + d, plus);
  t.interpolate(1.0, 1.6 * pi - d, minus);
  t.interpolate(1.0, 1.6 * pi, value, slope);
  EXPECT_NEAR(slope[4], (plus[4] - minus[4]) / (2.0 * d), 1e-7);
}

TEST(ForceRao, CsvRoundTripAndErrors) {
  const auto t = box_froude_krylov_rao(gunnerus(), {0.5, 1.0}, {0.0, pi});
  const std::string path = ::testing::TempDir() + "marops_rao.csv";
  save_force_rao_csv(t, path, "test");
  const auto back = load_force_rao_csv(path);
  ASSERT_EQ(back.values.size(), t.values.size());
  for (std::size_t i = 0; i < t.values.size(); ++i) EXPECT_NEAR(back.values[i], t.values[i], 1e-9 * (1 + std::fabs(t.values[i])));
  {
    std::ofstream out(path);
    out << "header\n0.5,0,1,2,3,4,5,6,7,8,9,10,11,12\n1.0,0,1,2,3,4,5,6,7,8,9,10,11,12\n0.5,3.14,1,2,3,4,5,6,7,8,9,10,11,12\n";
  }
  try {
    load_force_rao_csv(path);
    FAIL() << "an incomplete grid must be refused";
  } catch (const marops::Error& e) {
    EXPECT_NE(std::string(e.what()).find("not a full grid"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(ForceRao, CommittedTableIsReproducible) {
  // The default Gunnerus table in scenarios/data is what the model builds itself from its default parameters.
  vessel_test::Harness h;
  h.initialize();
  const ForceRaoTable& built = h.model->force_rao();
  if (std::getenv("MAROPS_WRITE_RAO")) {
    save_force_rao_csv(built, table_path,
                       "R/V Gunnerus (after 2019) first-order wave-excitation force RAO, per unit wave amplitude\n"
                       "(N/m, N m/m), body axes at the CG (x fwd, y stbd, z down); beta = propagation direction rel.\n"
                       "to the bow, clockwise (0 following, pi head sea). Froude-Krylov on the equivalent box\n"
                       "(docs/models/vessel.md); generated by tests/vessel/force_rao_test.cpp (MAROPS_WRITE_RAO=1).");
  }
  const ForceRaoTable file = load_force_rao_csv(table_path);
  ASSERT_EQ(file.omegas.size(), built.omegas.size());
  ASSERT_EQ(file.headings.size(), built.headings.size());
  double largest = 0.0;
  for (double v : built.values) largest = std::max(largest, std::fabs(v));
  for (std::size_t i = 0; i < built.values.size(); ++i) {
    ASSERT_NEAR(file.values[i], built.values[i], 1e-8 * largest) << i;  // 10 significant digits in the file
  }
}
