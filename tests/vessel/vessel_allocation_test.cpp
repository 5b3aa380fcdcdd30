// A step allocates no heap memory once initialized, also across sea-state changes (ramps) and wind/current changes.
// Counts calls of the global operator new in this test executable (malloc/free pairing throughout; GCC's
// mismatched-new-delete analysis cannot see that pairing through the replacement).
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "vessel_harness.hpp"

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
// The nothrow forms too (std::stable_sort's buffer uses them): every form must pair with free().
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  ++allocations;
  return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  ++allocations;
  return std::malloc(size ? size : 1);
}
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace vessel_test;

TEST(VesselAllocation, StepsDoNotAllocate) {
  Harness h;
  h.set("wave_spectrum", 1);
  h.set("wave_height", 1.0);
  h.set("wind_gust_spectrum", 1);
  h.set("input_global_wind_vel", 5.0);
  h.initialize();
  h.run(1.0);  // warm-up
  // Resolve the value references first: building the names would allocate in the test itself.
  const auto wind_ref = h.variable("input_global_wind_vel").reference;
  const double wind = 8.0;
  const long before = allocations.load();
  h.run(5.0);
  h.set("wave_height", 2.0);  // amplitude ramp
  h.run(5.0);
  h.set("wave_direction", 1.0);  // cross-fade (waits for the first ramp)
  h.set("wave_spectrum", 3);     // regular
  h.set("global_cur_vel", 0.3);
  h.model->set_real(&wind_ref, 1, &wind);
  h.run(20.0);
  EXPECT_EQ(allocations.load() - before, 0);
}
