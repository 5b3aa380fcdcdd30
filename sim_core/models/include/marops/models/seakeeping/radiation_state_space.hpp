#pragma once
// Fluid memory (Cummins) as state-space models for a time-domain vessel model (docs/models/hydro_database.md):
//   (M + A(inf)) nu_dot + mu + C eta = tau,   mu_i(t) = sum_j int_0^t K_ij(t - s) nu_j(s) ds,
// and each non-negligible kernel K_ij as  x_dot = A x + B nu_j,  mu_ij = C x  (D = 0: relative degree 1), so that
// mu_i = sum_j mu_ij. Frequency response K_ij(i w) = C (i w I - A)^-1 B = B_ij(w) + i w (A_ij(w) - A_ij(inf)).
#include <Eigen/Core>
#include <complex>
#include <vector>

#include "marops/models/seakeeping/hydro_database.hpp"

namespace marops::models::seakeeping {

struct RadiationStateSpace {
  Eigen::MatrixXd a;     // n x n, all eigenvalues in the open left half-plane
  Eigen::VectorXd b;     // n
  Eigen::RowVectorXd c;  // n

  int order() const { return int(a.rows()); }
  // K(i w) = C (i w I - A)^-1 B.
  std::complex<double> response(double omega_rad_s) const;
  // k(t) = C e^{A t} B, the radiation impulse response (retardation function).
  double impulse_response(double t_s) const;
};

// One fitted DOF pair (row i = force, column j = velocity), with what the fit reports.
struct RadiationKernel {
  int row = 0;
  int col = 0;
  RadiationStateSpace model;
  double added_mass_infinite = 0.0;  // given, or estimated by the fit
  double fit_error = 0.0;            // relative RMS error of K(i w) over the fitted frequencies
  double min_real_part = 0.0;        // min Re K(i w) over a dense grid (>= 0 for a passive diagonal kernel)
  bool passive = true;               // min_real_part >= -1e-6 max|B|
};

// The fluid memory of a whole database: A(inf) (given or estimated) and the fitted kernels.
struct RadiationModel {
  Matrix6d added_mass_infinite = Matrix6d::Zero();
  std::vector<RadiationKernel> kernels;
  int state_count() const {
    int n = 0;
    for (const auto& k : kernels) n += k.model.order();
    return n;
  }
};

}  // namespace marops::models::seakeeping
