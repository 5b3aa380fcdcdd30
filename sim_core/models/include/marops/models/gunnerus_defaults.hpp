#pragma once
// R/V Gunnerus after the 2019 lengthening: the default values that more than one model takes (the vessel model, the
// DP observer and allocator, the crane and its controllers), so that each stands in one place. The full parameter set
// is scenarios/parameters/gunnerus_vessel.json; docs/models/vessel.md gives the sources.
#include <array>

namespace marops::models::gunnerus_defaults {

inline constexpr double mass_kg = 574128.0;
// Added mass surge, sway, heave (kg) and roll, pitch, yaw (kg m^2); linear damping (N s/m, N m s/rad), same order.
inline constexpr std::array<double, 6> added_mass{4.07e4, 2.03e5, 1.18e6, 1.82e6, 7.99e7, 1.85e7};
inline constexpr std::array<double, 6> linear_damping{2.24e4, 1.11e5, 0.0, 9.40e5, 0.0, 9.75e6};
// Centre of gravity: forward of the aft perpendicular, to starboard of the centreline, above the baseline (m).
inline constexpr std::array<double, 3> cg_m{15.56, 0.0, 2.79};

}  // namespace marops::models::gunnerus_defaults
