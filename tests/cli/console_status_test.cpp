// The keyboard console's live status line (server/apps/console.cpp format_status_line), as a pure function.
#include <gtest/gtest.h>

#include <cmath>

#include "console.hpp"

namespace {

using marops::app::ConsoleStatus;
using marops::app::format_status_line;

}  // namespace

TEST(ConsoleStatusLine, ShowsSetPointsJointsRoundTripAlarmsAndRefusals) {
  ConsoleStatus s;
  s.setpoint_names = {"craneSetPoint1[1]", "winchSetPoint"};
  s.setpoints = {0.25, std::nan("")};
  s.joints = {0.5 * 3.14159265358979323846, 1.25, 0.5, 2.0};  // slew pi/2 rad = 90 deg
  s.round_trip_s = 0.0048;
  EXPECT_EQ(format_status_line(s),
            "set-points craneSetPoint1[1] 0.250 winchSetPoint - | slew 90.0 deg cl1 1.250 m cl2 0.500 m cl3 2.000 m"
            " | rt 4.8 ms | alarms none");
  s.alarms = {"roll_limit", "overload"};
  s.refused = "setpoint: /values/crane.craneSetPoint1[1]: out of range";
  EXPECT_EQ(format_status_line(s).substr(format_status_line(s).find(" | alarms")),
            " | alarms roll_limit,overload | refused: setpoint: /values/crane.craneSetPoint1[1]: out of range");
}

TEST(ConsoleStatusLine, BeforeAnyTelemetry) {
  ConsoleStatus s;
  s.setpoint_names = {"push.offset"};
  s.setpoints = {std::nan("")};
  EXPECT_EQ(format_status_line(s), "set-points push.offset - | rt - | alarms none");
}
