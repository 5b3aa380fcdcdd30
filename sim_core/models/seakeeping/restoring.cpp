#include "marops/models/seakeeping/restoring.hpp"

namespace marops::models::seakeeping {

Matrix6d restoring_matrix(const Hydrostatics& h, double kg_m, double x_ref_m, double rho, double g) {
  const double rg = rho * g, d = h.lcf_m - x_ref_m;
  Matrix6d c = Matrix6d::Zero();
  c(2, 2) = rg * h.waterplane_area_m2;
  c(2, 4) = c(4, 2) = -rg * h.waterplane_area_m2 * d;
  c(3, 3) = rg * h.volume_m3 * h.gm_t_m(kg_m);
  c(4, 4) = rg * (h.waterplane_inertia_l_m4 + h.waterplane_area_m2 * d * d) + rg * h.volume_m3 * (h.vcb_m - kg_m);
  return c;
}

}  // namespace marops::models::seakeeping
