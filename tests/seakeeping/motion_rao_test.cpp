// Frequency-domain motions: a 1-DOF oscillator against its closed form, the long-wave heave limit, the rigid-body mass
// matrix against the parallel-axis theorem.
#include "marops/models/seakeeping/motion_rao.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace marops::models::seakeeping;

TEST(MotionRao, OneDofMatchesClosedForm) {
  // Heave only (the other DOFs decoupled oscillators with resonance at sqrt(10) rad/s, off the test frequencies): x = F
  // / (C - w^2 (M + A) + i w B).
  const double m = 5.7e5, a = 1.2e6, b = 3.1e5, c = 2.836e6;
  const std::complex<double> f(1.4e6, -3.0e5);
  Matrix6d M = Matrix6d::Identity(), A = Matrix6d::Zero(), B = Matrix6d::Zero(), C = 10.0 * Matrix6d::Identity();
  M(2, 2) = m;
  A(2, 2) = a;
  B(2, 2) = b;
  C(2, 2) = c;
  Vector6cd F = Vector6cd::Zero();
  F[2] = f;
  for (double w : {0.3, 1.0, std::sqrt(c / (m + a)), 2.5}) {
    const auto x = solve_motion(w, M, A, B, C, F);
    const std::complex<double> expected = f / std::complex<double>(c - w * w * (m + a), w * b);
    EXPECT_LT(std::abs(x[2] - expected), 1e-12 * std::abs(expected)) << "w = " << w;
    for (int k : {0, 1, 3, 4, 5}) EXPECT_EQ(std::abs(x[k]), 0.0);
  }
}

TEST(MotionRao, LongWaveHeaveFollowsTheSurface) {
  // A database with consistent long-wave terms: C33 = rho g Awp, Froude-Krylov F3 = -rho g Awp (z down) and added mass
  // and damping that stay bounded. The heave RAO tends to -1 (|x3| -> 1) with an error of order w^2 (M + A) / C.
  HydroDatabase db;
  const double rho = 1025, g = 9.81, awp = 282.0, m = 574128.0;
  db.frequencies_rad_s = {0.01, 0.02, 0.05, 0.1, 0.2};
  db.headings_rad = {0.0, 1.5707963267948966};
  db.restoring(2, 2) = rho * g * awp;
  for (double w : db.frequencies_rad_s) {
    Matrix6d a = Matrix6d::Zero(), b = Matrix6d::Zero();
    a(2, 2) = 1.18e6;
    b(2, 2) = 2.0e5 * w;  // radiation damping vanishes in long waves
    db.added_mass.push_back(a);
    db.damping.push_back(b);
    (void)w;
  }
  for (std::size_t k = 0; k < db.frequency_count() * db.heading_count(); ++k) {
    Vector6cd f = Vector6cd::Zero();
    f[2] = -rho * g * awp;
    db.excitation.push_back(f);
  }
  Matrix6d M = Matrix6d::Identity() * m;
  // No restoring in surge, sway, yaw: give those DOFs a small stiffness so the 6x6 system stays regular.
  db.restoring(0, 0) = db.restoring(1, 1) = db.restoring(5, 5) = 1.0;
  db.restoring(3, 3) = db.restoring(4, 4) = 1.0;
  const auto x = motion_raos(db, M, Matrix6d::Zero());
  for (std::size_t f = 0; f < db.frequency_count(); ++f) {
    const double w = db.frequencies_rad_s[f];
    const double bound = 2.0 * w * w * (m + 1.18e6) / (rho * g * awp);  // first-order term, with margin 2
    for (std::size_t h = 0; h < db.heading_count(); ++h)
      EXPECT_LT(std::abs(x[db.at(h, f)][2] + 1.0), bound) << "w = " << w;
  }
  EXPECT_LT(std::abs(x[db.at(0, 0)][2] + 1.0), 1e-3);
}

TEST(MotionRao, RigidBodyMassMatrixParallelAxis) {
  const double m = 1000.0;
  const Eigen::Vector3d r(2.0, 0.0, -1.0);
  const Eigen::Matrix3d ig = Eigen::Vector3d(3e3, 5e3, 6e3).asDiagonal();
  const auto M = rigid_body_mass_matrix(m, r, ig);
  // I_o = I_g + m (|r|^2 I - r r^T); coupling m S(r).
  const Eigen::Matrix3d io = ig + m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  EXPECT_LT((M.bottomRightCorner<3, 3>() - io).norm(), 1e-9);
  EXPECT_DOUBLE_EQ(M(0, 4), m * r.z());   // -m S(r): (0,4) = m r_z
  EXPECT_DOUBLE_EQ(M(2, 4), -m * r.x());  // (2,4) = -m r_x
  EXPECT_LT((M - M.transpose()).norm(), 1e-9);
}
