// Once initialized, a step of the ship chain allocates no heap memory. Counts every operator new in this executable
// (the same replacement as tests/core/allocation_test.cpp; malloc/free pairing throughout).
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include "marops/core/scenario.hpp"
#include "marops/models/register.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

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
  const long before = g_allocations.load();
  for (int i = 0; i < 3000; ++i) s.execution->step();  // 30 s: the azimuths turn, the drives spin up
  const long after = g_allocations.load();
  EXPECT_EQ(after - before, 0) << "allocations in 3000 steps";
  EXPECT_GT(std::fabs(s.execution->get_real(s.execution->system().resolve("allocator.azimuth0.force"))), 0.0);
}

}  // namespace
