#include "marops/models/seakeeping/radiation_state_space.hpp"

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

namespace marops::models::seakeeping {

std::complex<double> RadiationStateSpace::response(double omega_rad_s) const {
  using Mat = Eigen::Matrix<std::complex<double>, Eigen::Dynamic, Eigen::Dynamic>;
  const int n = order();
  Mat m = -a.cast<std::complex<double>>();
  for (int k = 0; k < n; ++k) m(k, k) += std::complex<double>(0.0, omega_rad_s);
  const Eigen::VectorXcd x = m.partialPivLu().solve(b.cast<std::complex<double>>());
  return (c.cast<std::complex<double>>() * x)(0, 0);
}

double RadiationStateSpace::impulse_response(double t_s) const {
  const Eigen::MatrixXd e = (a * t_s).exp();
  return (c * e * b)(0, 0);
}

}  // namespace marops::models::seakeeping
