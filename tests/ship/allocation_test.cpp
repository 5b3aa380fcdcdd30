// Once initialized, a step of the ship chain allocates no heap memory (counted by tests/common/allocation_counter).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "allocation_counter.hpp"
#include "marops/config/scenario.hpp"
#include "marops/models/register.hpp"

namespace {

TEST(ShipAllocation, GunnerusDpStepsAllocateNothing) {
  if (!marops::models::builtin_registry().contains("VesselModel")) GTEST_SKIP() << "the vessel area is not built";
  marops::ScenarioOverrides overrides;
  overrides.duration_s = 100.0;
  // DP on from the start so that every branch of the chain (allocation, saturation checks, drives, power) runs.
  overrides.sets = {{"dpController.enable", "true"}, {"allocator.enable", "true"},
                    {"vesselModel.initial_north_position", "5"}, {"powerPlant.genset_count", "2"}};
  marops::Scenario s = marops::load_scenario(std::string(MAROPS_SOURCE_DIR) + "/scenarios/gunnerus_dp.json",
                                             marops::models::builtin_registry(), overrides);
  s.execution->initialize();
  for (int i = 0; i < 10; ++i) s.execution->step();
  const long before = marops::testing::heap_allocations();
  for (int i = 0; i < 3000; ++i) s.execution->step();  // 30 s: the azimuths turn, the drives spin up
  const long after = marops::testing::heap_allocations();
  EXPECT_EQ(after - before, 0) << "allocations in 3000 steps";
  EXPECT_GT(std::fabs(s.execution->get_real(s.execution->system().resolve("allocator.azimuth0.force"))), 0.0);
}

}  // namespace
