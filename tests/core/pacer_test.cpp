#include "marops/core/pacer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "marops/core/error.hpp"
#include "marops/core/math/percentile.hpp"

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


// ---- the pacer's logic against a hand-driven clock: no real time passes, so exact figures can be asserted ----
namespace {

using namespace std::chrono_literals;
using TimePoint = PacerClock::time_point;

// now() advances by `tick` per call (so a spin loop ends); sleep_until(t) wakes at t plus the next injected oversleep.
class FakeClock : public PacerClock {
 public:
  TimePoint now() override {
    const TimePoint t = now_;
    now_ += tick;
    return t;
  }
  void sleep_until(TimePoint t) override {
    sleeps.push_back(t);
    const auto over = next_oversleep < oversleeps.size() ? oversleeps[next_oversleep++] : std::chrono::nanoseconds(0);
    now_ = std::max(now_, t) + over;
  }
  void advance(std::chrono::nanoseconds d) { now_ += d; }
  TimePoint epoch() const { return TimePoint(std::chrono::seconds(1000)); }

  std::chrono::nanoseconds tick{0};
  std::vector<std::chrono::nanoseconds> oversleeps;
  std::size_t next_oversleep = 0;
  std::vector<TimePoint> sleeps;

 private:
  TimePoint now_ = TimePoint(std::chrono::seconds(1000));
};

}  // namespace

TEST(PlanWait, SleepsToTheSpinStartThenSpins) {
  const TimePoint due(10ms);
  const auto w = plan_wait(TimePoint(1ms), due, 100us);
  EXPECT_TRUE(w.sleep);
  EXPECT_EQ(w.sleep_until, due - 100us);
  EXPECT_TRUE(w.spin);
}

TEST(PlanWait, WithinTheBudgetOnlySpins) {
  const auto w = plan_wait(TimePoint(10ms - 40us), TimePoint(10ms), 100us);
  EXPECT_FALSE(w.sleep);
  EXPECT_TRUE(w.spin);
}

TEST(PlanWait, NoSpinBudgetSleepsToTheDueTime) {
  const auto w = plan_wait(TimePoint(1ms), TimePoint(10ms), 0us);
  EXPECT_TRUE(w.sleep);
  EXPECT_EQ(w.sleep_until, TimePoint(10ms));
  EXPECT_FALSE(w.spin);
}

TEST(PlanWait, ABoundaryAlreadyDueNeitherSleepsNorSpins) {
  for (const auto now : {TimePoint(10ms), TimePoint(12ms)}) {
    const auto w = plan_wait(now, TimePoint(10ms), 100us);
    EXPECT_FALSE(w.sleep);
    EXPECT_FALSE(w.spin);
  }
}

TEST(RealTimePacer, DueTimesAreAbsoluteFromTheAnchor) {
  FakeClock clock;
  clock.oversleeps = {3ms, 0ms, 0ms};  // the first wake-up is 3 ms late: the next due time does not move
  RealTimePacer pacer(PacerOptions{2.0, 1ms, 0us, &clock});
  pacer.start(0);
  for (int i = 1; i <= 3; ++i) pacer.wait_until(i * from_seconds(0.01));
  ASSERT_EQ(clock.sleeps.size(), 3u);
  // Factor 2: 10 ms simulated is due 5 ms of wall time later.
  EXPECT_EQ(clock.sleeps[0], clock.epoch() + 5ms);
  EXPECT_EQ(clock.sleeps[1], clock.epoch() + 10ms);
  EXPECT_EQ(clock.sleeps[2], clock.epoch() + 15ms);
  const auto s = pacer.statistics();
  EXPECT_EQ(s.paced_steps, 3);
  EXPECT_EQ(s.overruns, 1);  // 3 ms > the 1 ms tolerance
  EXPECT_NEAR(s.lateness_max_s, 3e-3, 1e-12);
}

TEST(RealTimePacer, LatenessPercentilesFollowTheOneDefinition) {
  FakeClock clock;
  // 101 steps late by 0, 10, ..., 1000 us, then one by 2 ms.
  for (int k = 0; k <= 100; ++k) clock.oversleeps.push_back(k * 10us);
  clock.oversleeps.push_back(2ms);
  RealTimePacer pacer(PacerOptions{1.0, 1ms, 0us, &clock});
  pacer.start(0);
  for (int i = 1; i <= 102; ++i) pacer.wait_until(i * from_seconds(0.01));
  std::vector<double> expected;
  for (int k = 0; k <= 100; ++k) expected.push_back(static_cast<float>(k * 10e-6));  // the pacer keeps floats
  expected.push_back(static_cast<float>(2e-3));
  const auto s = pacer.statistics();
  EXPECT_EQ(s.paced_steps, 102);
  EXPECT_DOUBLE_EQ(s.lateness_p50_s, math::percentile(expected, 0.50));
  EXPECT_DOUBLE_EQ(s.lateness_p99_s, math::percentile(expected, 0.99));
  EXPECT_NEAR(s.lateness_max_s, 2e-3, 1e-12);
  EXPECT_EQ(s.overruns, 1);  // 1000 us is not over the 1 ms tolerance, 2 ms is
  EXPECT_EQ(s.spin_s, 0.0);
}

TEST(RealTimePacer, TheSpinAbsorbsAWakeUpLatencyWithinItsBudget) {
  FakeClock clock;
  clock.tick = 1us;                 // each clock read takes 1 us
  clock.oversleeps = {80us, 150us};  // within the 100 us budget, then beyond it
  RealTimePacer pacer(PacerOptions{1.0, 1ms, 100us, &clock});
  pacer.start(0);
  pacer.wait_until(from_seconds(0.01));
  auto s = pacer.statistics();
  EXPECT_EQ(clock.sleeps.at(0), clock.epoch() + 10ms - 100us);  // asleep until the spin starts (anchor read at +0)
  EXPECT_LE(s.lateness_max_s, 2e-6);                           // spun to the due time: late by at most two reads
  EXPECT_GT(s.spin_s, 15e-6);                                   // about the 20 us the sleep left
  EXPECT_LT(s.spin_s, 25e-6);
  const double spun_first = s.spin_s;
  pacer.wait_until(from_seconds(0.02));  // woke 50 us after the due time: nothing to spin
  s = pacer.statistics();
  EXPECT_NEAR(s.lateness_max_s, 50e-6, 3e-6);
  EXPECT_LE(s.spin_s, spun_first + 2e-6);
  EXPECT_LE(s.spin_s, 2 * 100e-6);  // never more than the budget per step
}

TEST(RealTimePacer, ResumeReanchorsWithoutACatchUpBurst) {
  FakeClock clock;
  RealTimePacer pacer(PacerOptions{1.0, 1ms, 0us, &clock});
  pacer.start(0);
  pacer.wait_until(from_seconds(0.01));
  pacer.pause();
  clock.advance(5s);  // paused for 5 s of wall time
  pacer.resume(from_seconds(0.01));
  const auto resumed = clock.sleeps.back() + 5s;
  pacer.wait_until(from_seconds(0.02));
  EXPECT_EQ(clock.sleeps.back(), resumed + 10ms);  // one step after the resume, not in the past
  const auto s = pacer.statistics();
  EXPECT_EQ(s.overruns, 0);
  EXPECT_NEAR(s.total_factor, 1.0, 1e-9);  // the pause is excluded
}

TEST(RealTimePacer, FactorZeroNeverSleeps) {
  FakeClock clock;
  clock.tick = 1us;
  RealTimePacer pacer(PacerOptions{0.0, 1ms, 100us, &clock});
  pacer.start(0);
  for (int i = 1; i <= 100; ++i) pacer.wait_until(i * from_seconds(0.01));
  EXPECT_TRUE(clock.sleeps.empty());
  EXPECT_EQ(pacer.statistics().paced_steps, 0);
  EXPECT_EQ(pacer.statistics().spin_s, 0.0);
}

TEST(RealTimePacer, RefusesASpinBeyondItsBound) {
  EXPECT_THROW(RealTimePacer(PacerOptions{1.0, 1ms, 101us, nullptr}), Error);
  EXPECT_THROW(RealTimePacer(PacerOptions{1.0, 1ms, -1us, nullptr}), Error);
  EXPECT_NO_THROW(RealTimePacer(PacerOptions{1.0, 1ms, max_pacer_spin, nullptr}));
}

}  // namespace marops
