// A step of the Crane and of the compensation components allocates no heap memory once initialized. Counts calls of
// the global operator new in this executable (its own, so the replacement touches no other test).
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "crane_harness.hpp"
#include "marops/models/crane/compensation.hpp"

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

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
  const long before = allocations.load();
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
  EXPECT_EQ(allocations.load() - before, 0);
  EXPECT_GT(crane.get("rejectedSetPoints"), 0.0);
}
