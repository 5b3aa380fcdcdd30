#pragma once
// WaypointProvider: the DP set-point.
//   mode 0 (station keeping): ref = targetWP.{north,east,yaw} (inputs an operator may move).
//   mode 1 (waypoints): ref = waypoint.{north,east,yaw}[k], k = 1..waypoint_count (parameters); k advances when the
//     vessel (inputs vessel.{north,east,yaw}) has been within acceptance_radius and acceptance_heading of waypoint k
//     for hold_time seconds; the last waypoint is kept.
// Outputs ref.north, ref.east, ref.psi (m, m, rad) and active_waypoint (1-based; 0 in mode 0).
#include <array>

#include "marops/core/native_component.hpp"

namespace marops::models {

class WaypointProvider : public NativeComponent {
 public:
  static constexpr int max_waypoints = 16;
  WaypointProvider();

 protected:
  void on_initialize() override;
  void on_step(time_ns t, time_ns dt) override;

 private:
  void update_outputs();

  // Parameters: each one's name, default, unit and range stand in its declaration row in waypoint_provider.cpp.
  std::int64_t mode_;
  std::int64_t waypoint_count_;
  std::array<double, max_waypoints> wp_north_{}, wp_east_{}, wp_yaw_{};
  double acceptance_radius_m_;
  double acceptance_heading_rad_;
  double hold_time_s_;

  std::array<double, 3> target_{};  // north, east, heading
  std::array<double, 3> vessel_{};

  double ref_north_ = 0.0, ref_east_ = 0.0, ref_psi_ = 0.0;
  std::int64_t active_ = 0;
  double time_inside_s_ = 0.0;
};

}  // namespace marops::models
