// Once initialized, a step allocates no heap memory. Counts every operator new in this test executable.
// GCC 12 flags free() in a replaced operator delete as mismatched; the pairing here is malloc/free throughout.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <new>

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

namespace marops {

TEST(Allocation, StepLoopAllocatesNothingOnceInitialized) {
  Scenario s = load_scenario(std::string(MAROPS_SOURCE_DIR) + "/scenarios/examples/mass_spring_damper.json",
                             models::builtin_registry());
  const std::string csv = (std::filesystem::temp_directory_path() / "marops_alloc_test.csv").string();
  s.execution->add_observer(std::make_shared<CsvRecorder>(csv, s.record_patterns, 1));
  s.execution->add_observer(std::make_shared<LastValueObserver>(std::vector<std::string>{"msd.*"}));
  s.execution->initialize();
  for (int i = 0; i < 10; ++i) s.execution->step();  // warm-up (stream buffers)
  const long before = g_allocations.load();
  for (int i = 0; i < 5000; ++i) s.execution->step();
  const long after = g_allocations.load();
  EXPECT_EQ(after - before, 0) << "allocations in 5000 steps";
  // The counter itself works: a heap allocation is seen.
  auto probe = std::make_unique<double>(1.0);
  EXPECT_GT(g_allocations.load(), after);
}

}  // namespace marops
