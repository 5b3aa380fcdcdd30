#include "marops/models/dp/waypoint_provider.hpp"

#include <cmath>

#include "marops/core/math/angles.hpp"
#include "marops/core/math/constants.hpp"

namespace marops::models {

using math::wrap_to_pi;

WaypointProvider::WaypointProvider() : NativeComponent("WaypointProvider", "DP set-point: station keeping or waypoints") {
  parameter("mode", &mode_, 0, "0 station keeping at targetWP, 1 waypoint list").range(0, 1);
  parameter("waypoint_count", &waypoint_count_, 0, "number of waypoints (mode 1)").range(0, max_waypoints);
  real_array("waypoint.north", wp_north_.data(), max_waypoints, Causality::parameter, "m", "waypoint north");
  real_array("waypoint.east", wp_east_.data(), max_waypoints, Causality::parameter, "m", "waypoint east");
  real_array("waypoint.yaw", wp_yaw_.data(), max_waypoints, Causality::parameter, "rad", "waypoint heading");
  parameter("acceptance_radius", &acceptance_radius_m_, 1.0, "m", "waypoint reached within").min(1e-3);
  parameter("acceptance_heading", &acceptance_heading_rad_, 0.035, "rad", "heading reached within").min(1e-6);
  parameter("hold_time", &hold_time_s_, 10.0, "s", "time inside before the next waypoint").min(0.0);

  // Station keeping, not transit: a target within 100 km of the origin of the NED frame.
  real("targetWP.north", &target_[0], Causality::input, "m", "station-keeping target north").range(-1.0e5, 1.0e5);
  real("targetWP.east", &target_[1], Causality::input, "m", "station-keeping target east").range(-1.0e5, 1.0e5);
  real("targetWP.yaw", &target_[2], Causality::input, "rad", "station-keeping target heading")
      .range(-math::two_pi, math::two_pi);
  real_vector({"vessel.north", "vessel.east", "vessel.yaw"}, vessel_.data(), Causality::input, {"m", "m", "rad"},
              "vessel position and heading (waypoint acceptance)");

  real("ref.north", &ref_north_, Causality::output, "m", "set-point north").depends_on({"targetWP.north"});
  real("ref.east", &ref_east_, Causality::output, "m", "set-point east").depends_on({"targetWP.east"});
  real("ref.psi", &ref_psi_, Causality::output, "rad", "set-point heading").depends_on({"targetWP.yaw"});
  integer("active_waypoint", &active_, Causality::output, "current waypoint (1-based), 0 in mode 0");

  state("time_inside", &time_inside_s_);
}

void WaypointProvider::on_initialize() {
  if (mode_ == 1 && waypoint_count_ < 1) fail_parameter("mode", "is 1 (waypoints) but waypoint_count is 0");
  active_ = mode_ == 1 ? 1 : 0;
  time_inside_s_ = 0.0;
  update_outputs();
}

void WaypointProvider::update_outputs() {
  if (mode_ == 0) {
    ref_north_ = target_[0];
    ref_east_ = target_[1];
    ref_psi_ = target_[2];
    return;
  }
  const auto k = static_cast<std::size_t>(active_ - 1);
  ref_north_ = wp_north_[k];
  ref_east_ = wp_east_[k];
  ref_psi_ = wp_yaw_[k];
}

void WaypointProvider::on_step(time_ns, time_ns dt) {
  if (mode_ == 1) {
    const auto k = static_cast<std::size_t>(active_ - 1);
    const double distance = std::hypot(vessel_[0] - wp_north_[k], vessel_[1] - wp_east_[k]);
    const double heading_error = std::fabs(wrap_to_pi(vessel_[2] - wp_yaw_[k]));
    if (distance <= acceptance_radius_m_ && heading_error <= acceptance_heading_rad_) {
      time_inside_s_ += to_seconds(dt);
    } else {
      time_inside_s_ = 0.0;
    }
    if (time_inside_s_ >= hold_time_s_ && active_ < waypoint_count_) {
      ++active_;
      time_inside_s_ = 0.0;
    }
  }
  update_outputs();
}

}  // namespace marops::models
