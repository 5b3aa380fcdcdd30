#include "marops/core/pacer.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include "marops/core/execution.hpp"
#include "test_components.hpp"

namespace marops {

TEST(RealTimePacer, TwoSecondsAtFactorOneTakeAtLeastTwoSeconds) {
  auto s = std::make_unique<System>();
  auto g = std::make_unique<testing::Gain>();
  g->setup(testing::context_for("g"));
  s->add_component("g", std::move(g));
  Execution e(std::move(s), from_seconds(0.01));
  e.initialize();
  RealTimePacer pacer(1.0);
  const auto t0 = std::chrono::steady_clock::now();
  e.run_until(from_seconds(2.0), &pacer);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // A lower bound only: the pacer must never run ahead of the wall clock (no upper bound on a shared machine).
  EXPECT_GE(wall, 2.0 - 1e-3);
  const auto stats = pacer.statistics();
  EXPECT_EQ(stats.paced_steps, 200);
  // Loose: factor near 1 unless the machine stalled for most of a second.
  EXPECT_GT(stats.total_factor, 0.5);
  EXPECT_LE(stats.total_factor, 1.0 + 1e-3);
  EXPECT_GE(stats.lateness_max_s, stats.lateness_p99_s);
  EXPECT_GE(stats.lateness_p99_s, stats.lateness_p50_s);
}

TEST(RealTimePacer, FactorZeroDoesNotSleep) {
  RealTimePacer pacer(0.0);
  pacer.start(0);
  for (int i = 1; i <= 1000; ++i) pacer.wait_until(i * from_seconds(1.0));  // 1000 s simulated
  const auto stats = pacer.statistics();
  EXPECT_EQ(stats.paced_steps, 0);
  EXPECT_EQ(stats.overruns, 0);
  EXPECT_GT(stats.total_factor, 10.0);  // 1000 s simulated in far less than 100 s of wall time
}

TEST(RealTimePacer, PauseAndFactorChangeReanchor) {
  RealTimePacer pacer(100.0);  // 100x: 0.5 s simulated takes 5 ms
  pacer.start(0);
  for (int i = 1; i <= 50; ++i) pacer.wait_until(i * from_seconds(0.01));
  pacer.pause();
  // While paused no time passes in the simulation; on resume the anchor moves, so no catch-up burst: the next step
  // is due 0.1 ms after resume, not in the past.
  pacer.resume(from_seconds(0.5));
  pacer.set_target_factor(200.0, from_seconds(0.5));
  for (int i = 51; i <= 100; ++i) pacer.wait_until(i * from_seconds(0.01));
  const auto stats = pacer.statistics();
  EXPECT_EQ(stats.target_factor, 200.0);
  EXPECT_EQ(stats.paced_steps, 100);
  EXPECT_GT(stats.total_factor, 0.0);
}

}  // namespace marops
