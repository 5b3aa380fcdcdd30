// WaypointProvider: station keeping passes the operator's target; waypoint mode advances after the hold time.
#include <gtest/gtest.h>

#include "harness.hpp"

using marops::test::Harness;

namespace {

TEST(WaypointProvider, StationKeepingFollowsTheTarget) {
  Harness wp("WaypointProvider");
  wp.initialize();
  wp.set("targetWP.north", 12.0);
  wp.set("targetWP.east", -4.0);
  wp.set("targetWP.yaw", 0.7);
  wp.step(0.01);
  EXPECT_EQ(wp.get("ref.north"), 12.0);
  EXPECT_EQ(wp.get("ref.east"), -4.0);
  EXPECT_EQ(wp.get("ref.psi"), 0.7);
  EXPECT_EQ(wp.get("active_waypoint"), 0.0);
}

TEST(WaypointProvider, WaypointsAdvanceAfterTheHoldTime) {
  Harness wp("WaypointProvider");
  wp.set("mode", 1);
  wp.set("waypoint_count", 2);
  wp.set("waypoint.north[1]", 10.0);
  wp.set("waypoint.north[2]", 20.0);
  wp.set("waypoint.east[2]", 5.0);
  wp.set("hold_time", 2.0);
  wp.initialize();
  EXPECT_EQ(wp.get("ref.north"), 10.0);
  wp.set("vessel.north", 9.5);  // inside the 1 m acceptance radius
  for (int k = 0; k < 199; ++k) wp.step(0.01);
  EXPECT_EQ(wp.get("active_waypoint"), 1.0);  // 1.99 s < 2 s
  wp.step(0.01);
  wp.step(0.01);
  EXPECT_EQ(wp.get("active_waypoint"), 2.0);
  EXPECT_EQ(wp.get("ref.north"), 20.0);
  EXPECT_EQ(wp.get("ref.east"), 5.0);
  wp.set("vessel.north", 20.0);
  wp.set("vessel.east", 5.0);
  for (int k = 0; k < 1000; ++k) wp.step(0.01);
  EXPECT_EQ(wp.get("active_waypoint"), 2.0);  // the last one is kept
}

}  // namespace
