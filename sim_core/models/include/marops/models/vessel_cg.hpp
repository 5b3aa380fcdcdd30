#pragma once
// The vessel's centre of gravity as the models beside the vessel take it: relative to the aft perpendicular and the
// baseline, x forward, y to starboard, z up (m), through the inputs input_cg_{x_rel_ap,y_rel_cl,z_rel_bl} that the
// scenarios connect to the VesselModel's outputs cg_{x_rel_ap,y_rel_cl,z_rel_bl}. The default value is
// gunnerus_defaults::cg_m (gunnerus_defaults.hpp).
#include <string>
#include <vector>

namespace marops::models {

// The CG inputs' names and description, for NativeComponent::real_vector.
inline const std::vector<std::string>& cg_input_names() {
  static const std::vector<std::string> names{"input_cg_x_rel_ap", "input_cg_y_rel_cl", "input_cg_z_rel_bl"};
  return names;
}
inline constexpr const char* cg_input_description = "vessel CG rel AP/BL (x forward, y starboard, z up)";

}  // namespace marops::models
