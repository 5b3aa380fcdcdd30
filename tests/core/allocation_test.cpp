// Once initialized, a step allocates no heap memory (counted by tests/common/allocation_counter).
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "allocation_counter.hpp"
#include "marops/config/scenario.hpp"
#include "marops/models/register.hpp"

namespace marops {

TEST(Allocation, StepLoopAllocatesNothingOnceInitialized) {
  Scenario s = load_scenario(std::string(MAROPS_SOURCE_DIR) + "/scenarios/examples/mass_spring_damper.json",
                             models::builtin_registry());
  const std::string csv = (std::filesystem::temp_directory_path() / "marops_alloc_test.csv").string();
  s.execution->add_observer(std::make_shared<CsvRecorder>(csv, s.record_patterns, 1));
  s.execution->add_observer(std::make_shared<LastValueObserver>(std::vector<std::string>{"msd.*"}));
  s.execution->initialize();
  for (int i = 0; i < 10; ++i) s.execution->step();  // warm-up (stream buffers)
  const long before = testing::heap_allocations();
  for (int i = 0; i < 5000; ++i) s.execution->step();
  const long after = testing::heap_allocations();
  EXPECT_EQ(after - before, 0) << "allocations in 5000 steps";
  // `marops run --profile` reads the clock around each part of the step and still allocates nothing.
  s.execution->enable_profile();
  const long before_profiled = testing::heap_allocations();
  for (int i = 0; i < 5000; ++i) s.execution->step();
  const long after_profiled = testing::heap_allocations();
  EXPECT_EQ(after_profiled - before_profiled, 0) << "allocations in 5000 profiled steps";
  EXPECT_EQ(s.execution->profile().steps, 5000);
  // The counter itself works: a heap allocation is seen.
  auto probe = std::make_unique<double>(1.0);
  EXPECT_GT(testing::heap_allocations(), after_profiled);
}

}  // namespace marops
