#include "marops/models/crane/crane.hpp"

#include <algorithm>

// Load chart: allowed load moment linear in outreach between the short and the full reach, constant outside.
namespace marops::models::crane {

void Crane::update_load_chart(double tension) {
  const double s = std::clamp((outreach_m_ - outreach_short_m_) / (outreach_full_m_ - outreach_short_m_), 0.0, 1.0);
  rated_load_moment_nm_ = rated_moment_short_reach_nm_ + s * (rated_moment_full_reach_nm_ - rated_moment_short_reach_nm_);
  const double reach_for_capacity = std::max(outreach_m_, outreach_short_m_);
  rated_capacity_kg_ = gravity_m_per_s2_ > 0.0 ? rated_load_moment_nm_ / (gravity_m_per_s2_ * reach_for_capacity) : 0.0;
  load_moment_nm_ = tension * outreach_m_;
  utilisation_ = load_moment_nm_ / rated_load_moment_nm_;
  overload_ = utilisation_ > 1.0;
}

}  // namespace marops::models::crane
