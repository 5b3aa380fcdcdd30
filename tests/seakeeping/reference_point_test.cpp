// Moving a database's reference point and completing its headings by symmetry.
#include "marops/models/seakeeping/reference_point.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "database_fixture.hpp"

namespace sk = marops::models::seakeeping;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST(ReferencePoint, MovingThereAndBackIsTheIdentity) {
  const auto db = sk::fixture::sample_database(true);
  const auto moved = sk::move_reference_point(db, Eigen::Vector3d(3.0, -1.0, 5.0));
  const auto back = sk::move_reference_point(moved, db.reference_point_m);
  EXPECT_LT((back.restoring - db.restoring).norm(), 1e-9 * db.restoring.norm());
  EXPECT_LT((back.added_mass[2] - db.added_mass[2]).norm(), 1e-9 * db.added_mass[2].norm());
  EXPECT_LT((back.excitation[5] - db.excitation[5]).norm(), 1e-9 * db.excitation[5].norm());
  EXPECT_LT((back.mean_drift[3] - db.mean_drift[3]).norm(), 1e-9 * db.mean_drift[3].norm());
  EXPECT_TRUE(back.motion_rao.empty());
}

TEST(ReferencePoint, ForwardShiftGivesTheHeaveForcesMomentAndTheWavePhase) {
  // A pure heave force F3 at the old point, seen from a point dx aft of it: pitch moment -dx F3 about the new point
  // (z down, pitch bow up: a downward force forward of the point pitches the bow down), and the excitation's phase
  // refers to the elevation dx further aft: factor exp(-i k dx cos beta).
  auto db = sk::fixture::sample_database(false);
  db.frequencies_rad_s = {0.5};
  db.headings_rad = {kPi};
  db.added_mass = {sk::Matrix6d::Zero()};
  db.damping = {sk::Matrix6d::Zero()};
  sk::Vector6cd x = sk::Vector6cd::Zero();
  x[2] = {1000.0, 0.0};
  db.excitation = {x};
  const double dx = 2.0;
  const auto moved = sk::move_reference_point(db, db.reference_point_m - Eigen::Vector3d(dx, 0.0, 0.0));
  const double k = 0.25 / db.gravity_m_s2;
  const std::complex<double> shift = std::polar(1.0, -k * dx * std::cos(kPi));
  EXPECT_NEAR(std::abs(moved.excitation[0][2] - 1000.0 * shift), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(moved.excitation[0][4] - (-dx) * 1000.0 * shift), 0.0, 1e-9);
}

TEST(ReferencePoint, HeadingsCompletedBySymmetry) {
  auto db = sk::fixture::sample_database(true);
  db.headings_rad = {0.0, 0.5, kPi};
  db.excitation.resize(db.frequency_count() * 3);
  db.mean_drift.resize(db.frequency_count() * 3);
  db.motion_rao.resize(db.frequency_count() * 3);
  const auto full = sk::complete_headings_by_symmetry(db);
  ASSERT_EQ(full.heading_count(), 4u);
  EXPECT_NEAR(full.headings_rad[3], 2 * kPi - 0.5, 1e-15);
  for (std::size_t f = 0; f < db.frequency_count(); ++f) {
    const auto& a = db.excitation[db.at(1, f)];
    const auto& b = full.excitation[full.at(3, f)];
    EXPECT_EQ(b[2], a[2]);
    EXPECT_EQ(b[1], -a[1]);
    EXPECT_EQ(b[3], -a[3]);
    EXPECT_EQ(b[5], -a[5]);
  }
}
