#include "marops/models/vessel/vessel_model.hpp"

#include <cmath>

#include "marops/core/math/frames.hpp"

// The additional point forces (body and NED) as forces and moments about the CG.
namespace marops::models {

using math::cross;

void VesselModel::compute_external(const double* eta) {
  for (double& v : external_body_) v = 0.0;
  auto add = [&](const double* f_body, const double* point) {
    const double lever[3] = {point[0] - hull_.lcg_rel_ap, point[1] - tcg_rel_cl_, -(point[2] - hull_.vcg_rel_bl)};
    double m[3];
    cross(lever, f_body, m);
    for (int k = 0; k < 3; ++k) {
      external_body_[k] += f_body[k];
      external_body_[3 + k] += m[k];
    }
  };
  for (const auto& f : body_force_) add(f.force, f.point);
  // NED forces are turned into the heading-aligned level frame (yaw only), consistent with the linear restoring
  // about the level equilibrium: a vertical load on a heeled hull then gives no spurious sway force.
  const double cy = std::cos(eta[5]), sy = std::sin(eta[5]);
  for (const auto& f : ned_force_) {
    const double fb[3] = {cy * f.force[0] + sy * f.force[1], -sy * f.force[0] + cy * f.force[1], f.force[2]};
    add(fb, f.point);
  }
}

}  // namespace marops::models
