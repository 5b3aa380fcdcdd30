#include "marops/models/vessel/vessel_model.hpp"

#include <cmath>

#include "marops/core/math/constants.hpp"

// Wind load (Blendermann coefficients) from the relative wind.
namespace marops::models {

using math::pi;

void VesselModel::compute_wind(double t, const double* x, double* tau) const {
  for (int d = 0; d < 6; ++d) tau[d] = 0.0;
  double wn, we;
  environment_.wind_ned(t, wn, we);
  const double psi = x[5];
  // Air velocity relative to the ship, body axes (horizontal plane).
  const double u_rw = wn * std::cos(psi) + we * std::sin(psi) - x[6];
  const double v_rw = -wn * std::sin(psi) + we * std::cos(psi) - x[7];
  const double v2 = u_rw * u_rw + v_rw * v_rw;
  if (v2 == 0.0) return;
  // Angle the relative wind comes from, relative to the bow, clockwise: 0 head wind, pi/2 from starboard.
  const double gamma = std::atan2(-v_rw, -u_rw);
  const double q = 0.5 * air_density_ * v2;
  const double cd_l_af = std::fabs(gamma) <= 0.5 * pi ? wind_cd_head_ : wind_cd_stern_;
  const double cd_l = cd_l_af * frontal_area_ / lateral_area_;
  const double s2g = std::sin(2.0 * gamma);
  const double den = 1.0 - 0.5 * wind_delta_ * (1.0 - cd_l / wind_cd_transverse_) * s2g * s2g;
  const double cx = cd_l_af * std::cos(gamma) / den;
  const double cy = wind_cd_transverse_ * std::sin(gamma) / den;
  tau[0] = -q * cx * frontal_area_;
  tau[1] = -q * cy * lateral_area_;
  // Roll: the side force acts kappa s_H above the waterline; the waterline is (draught - KG) below the CG.
  tau[3] = (wind_kappa_ * wind_centre_height_ + hull_.draught - hull_.vcg_rel_bl) * tau[1];
  // Yaw: centre of pressure at s_L - 0.18 (|gamma| - pi/2) Loa forward of midship (Blendermann), lever from the CG.
  const double x_cp = wind_centre_x_ - 0.18 * (std::fabs(gamma) - 0.5 * pi) * loa_ + 0.5 * hull_.lpp - hull_.lcg_rel_ap;
  tau[5] = x_cp * tau[1];
}

}  // namespace marops::models
