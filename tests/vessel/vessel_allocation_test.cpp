// A step allocates no heap memory once initialized, also across sea-state changes (ramps) and wind/current changes
// (counted by tests/common/allocation_counter).
#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "vessel_harness.hpp"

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
  const long before = marops::testing::heap_allocations();
  h.run(5.0);
  h.set("wave_height", 2.0);  // amplitude ramp
  h.run(5.0);
  h.set("wave_direction", 1.0);  // cross-fade (waits for the first ramp)
  h.set("wave_spectrum", 3);     // regular
  h.set("global_cur_vel", 0.3);
  h.model->set_real(&wind_ref, 1, &wind);
  h.run(20.0);
  EXPECT_EQ(marops::testing::heap_allocations() - before, 0);
}

TEST(VesselAllocation, StepsWithTheHydroDatabaseDoNotAllocate) {
  // Cummins' equation: the fluid-memory states, the precomputed (M_RB + A(inf))^-1 and the database's tables.
  Harness h(1, MAROPS_SOURCE_DIR "/scenarios");
  h.set_text("hydro_database", "data/gunnerus_hydro.txt");
  h.set("wave_spectrum", 1);
  h.set("wave_height", 1.0);
  h.initialize();
  h.run(1.0);
  const auto dir_ref = h.variable("wave_direction").reference;
  const double direction = 1.0;
  const long before = marops::testing::heap_allocations();
  h.run(5.0);
  h.model->set_real(&dir_ref, 1, &direction);  // cross-fade and coefficient refresh at the new heading
  h.run(15.0);
  EXPECT_EQ(marops::testing::heap_allocations() - before, 0);
}

TEST(VesselAllocation, StepsWithTwoWaveSystemsDoNotAllocate) {
  // System 2 on equal-energy bins: its edges are recomputed in place when its Tp changes; system 3 switches on from
  // off during the run (its components were reserved at initialize).
  Harness h;
  h.set("wave_spectrum", 1);
  h.set("wave_height", 1.0);
  h.set("wave_spreading", 1);
  h.set("wave2_height", 0.5);
  h.set("wave2_direction", 1.4);
  h.set("wave2_discretisation", 1);
  h.set("wave2_spreading", 2);
  h.initialize();
  h.run(1.0);
  const auto tp2_ref = h.variable("wave2_peak_period").reference;
  const auto hs3_ref = h.variable("wave3_height").reference;
  const double tp2 = 7.0, hs3 = 0.3;
  const long before = marops::testing::heap_allocations();
  h.run(5.0);
  h.model->set_real(&tp2_ref, 1, &tp2);  // system 2 cross-fades (its equal-energy edges move), system 1 stays
  h.run(15.0);
  h.model->set_real(&hs3_ref, 1, &hs3);  // system 3 from off
  h.run(15.0);
  EXPECT_EQ(marops::testing::heap_allocations() - before, 0);
}
