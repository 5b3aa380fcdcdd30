// A step of the Crane and of the compensation components allocates no heap memory once initialized. Counts calls of
// the global operator new (tests/common/allocation_counter) in an executable of its own.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "crane_harness.hpp"
#include "marops/models/crane/compensation.hpp"

namespace mc = marops::models::crane;
using crane_test::Harness;

TEST(CraneAllocation, StepsDoNotAllocate) {
  Harness crane(crane_test::make_crane());
  Harness tip_set_point(std::make_unique<mc::TipSetPoint>());
  Harness tip_controller(std::make_unique<mc::TipController>());
  Harness ahc(std::make_unique<mc::AHCController>());
  tip_set_point.set("washout_time_constant", 30.0);
  tip_set_point.set("cmd", 1.0);
  ahc.set("cmd", 1.0);
  crane.initialize();
  tip_set_point.initialize();
  tip_controller.initialize();
  ahc.initialize();
  // Value references resolved before counting (building the names would allocate in the test itself).
  const marops::value_ref slew = crane.var("craneSetPoint1[1]").reference;
  const marops::value_ref winch = crane.var("winchSetPoint").reference;
  const marops::value_ref roll_rate = crane.var("shipMotionRollSpeed").reference;
  const marops::value_ref bad = crane.var("craneSetPoint2[2]").reference;
  const marops::value_ref roll_rate_tsp = tip_set_point.var("shipMotionRollSpeed").reference;
  const double values[4] = {0.05, 0.3, 0.02, std::numeric_limits<double>::quiet_NaN()};
  for (int i = 0; i < 10; ++i) crane.step();
  const long before = marops::testing::heap_allocations();
  crane.component().set_real(&slew, 1, &values[0]);
  crane.component().set_real(&winch, 1, &values[1]);
  crane.component().set_real(&roll_rate, 1, &values[2]);
  tip_set_point.component().set_real(&roll_rate_tsp, 1, &values[2]);
  for (int i = 0; i < 500; ++i) {
    crane.step();
    tip_set_point.step();
    tip_controller.step();
    ahc.step();
  }
  crane.component().set_real(&bad, 1, &values[3]);  // a rejected set-point
  for (int i = 0; i < 100; ++i) crane.step();
  EXPECT_EQ(marops::testing::heap_allocations() - before, 0);
  EXPECT_GT(crane.get("rejectedSetPoints"), 0.0);
}
