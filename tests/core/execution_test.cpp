#include "marops/core/execution.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "marops/core/error.hpp"
#include "marops/models/reference/signal_generator.hpp"
#include "test_components.hpp"

namespace marops {

using testing::Clock;
using testing::Gain;

namespace {
template <class T>
T& add(System& s, const std::string& name, std::unique_ptr<T> c, int multiple = 1) {
  T& ref = *c;
  ref.setup(testing::context_for(name));
  s.add_component(name, std::move(c), multiple);
  return ref;
}
}  // namespace

TEST(Execution, JacobiTransferDelaysByOneStep) {
  // clock.t -> gain.u: gain samples its input at the start of its step, and that input was transferred at the end of
  // the previous step, so after step k (time k*h) gain.y = clock.t of step k-1 = (k-1)*h.
  auto s = std::make_unique<System>();
  auto& clock = add(*s, "clock", std::make_unique<Clock>());
  auto& gain = add(*s, "gain", std::make_unique<Gain>());
  s->connect({"clock.t", "gain.u", 1, 0, ""});
  Execution e(std::move(s), from_seconds(0.1));
  e.initialize();
  for (int k = 1; k <= 5; ++k) {
    e.step();
    EXPECT_DOUBLE_EQ(clock.t, 0.1 * k);
    EXPECT_DOUBLE_EQ(gain.y, 0.1 * (k - 1));
  }
}

TEST(Execution, ResultsIndependentOfComponentOrder) {
  auto run = [](bool clock_first) {
    auto s = std::make_unique<System>();
    Gain* g;
    if (clock_first) {
      add(*s, "clock", std::make_unique<Clock>());
      g = &add(*s, "gain", std::make_unique<Gain>());
    } else {
      g = &add(*s, "gain", std::make_unique<Gain>());
      add(*s, "clock", std::make_unique<Clock>());
    }
    s->connect({"clock.t", "gain.u", 2.0, 1.0, ""});
    Execution e(std::move(s), from_seconds(0.1));
    e.initialize();
    for (int k = 0; k < 7; ++k) e.step();
    return g->y;
  };
  EXPECT_EQ(run(true), run(false));
  EXPECT_DOUBLE_EQ(run(true), 2.0 * 0.6 + 1.0);  // factor and offset applied
}

TEST(Execution, PerComponentStepMultiples) {
  auto s = std::make_unique<System>();
  auto& fast = add(*s, "fast", std::make_unique<Gain>());
  auto& slow = add(*s, "slow", std::make_unique<Gain>(), 3);
  Execution e(std::move(s), from_seconds(0.01));
  e.initialize();
  for (int k = 0; k < 10; ++k) e.step();
  EXPECT_EQ(fast.steps, 10);
  EXPECT_EQ(slow.steps, 4);  // at steps 0, 3, 6, 9
  EXPECT_EQ(slow.last_dt, from_seconds(0.03));
  EXPECT_EQ(fast.last_dt, from_seconds(0.01));
  EXPECT_EQ(e.time(), from_seconds(0.1));
}

TEST(Execution, EventsFireOnExactStepsOverAMillionSteps) {
  auto s = std::make_unique<System>();
  auto& gain = add(*s, "gain", std::make_unique<Gain>());
  Execution e(std::move(s), from_seconds(0.001));
  // Due at step 999'999 exactly (t = 999.999 s): with double time this would be off by rounding.
  TimedEvent set;
  set.variable = "gain.u";
  set.time = 999'999 * from_seconds(0.001);
  set.value = 7.0;
  e.add_event(set);
  e.initialize();
  for (int k = 0; k < 999'999; ++k) e.step();
  EXPECT_EQ(gain.y, 0.0);  // not yet applied
  e.step();                // the step that starts at the event time sees it
  EXPECT_EQ(gain.y, 7.0);
  EXPECT_EQ(e.step_count(), 1'000'000);
  EXPECT_EQ(e.time(), 1000 * ns_per_second);
}

TEST(Execution, RampInterpolatesLinearlyAtStepBoundaries) {
  auto s = std::make_unique<System>();
  auto& gain = add(*s, "gain", std::make_unique<Gain>());
  Execution e(std::move(s), from_seconds(0.1));
  TimedEvent ramp;
  ramp.kind = TimedEvent::Kind::ramp;
  ramp.variable = "gain.u";
  ramp.time = from_seconds(0.2);
  ramp.duration = from_seconds(0.4);
  ramp.value = 4.0;
  e.add_event(ramp);
  e.initialize();
  std::vector<double> seen;
  for (int k = 0; k < 9; ++k) {
    e.step();
    seen.push_back(gain.y);  // u at the start of step k
  }
  const std::vector<double> expected = {0, 0, 0, 1, 2, 3, 4, 4, 4};
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_DOUBLE_EQ(seen[i], expected[i]) << i;
}

TEST(Execution, EventValidation) {
  auto s = std::make_unique<System>();
  add(*s, "gain", std::make_unique<Gain>());
  Execution e(std::move(s), from_seconds(0.1));
  TimedEvent bad;
  bad.variable = "gain.y";
  bad.origin = "x.json: /events/0";
  try {
    e.add_event(bad);
    FAIL();
  } catch (const Error& err) {
    EXPECT_STREQ(err.what(), "x.json: /events/0: event target 'gain.y' is output, expected an input or a parameter");
  }
  bad.variable = "gain.gain";
  EXPECT_THROW(e.add_event(bad), Error);  // fixed parameter
  bad.variable = "gain.u";
  bad.time = from_seconds(0.15);
  EXPECT_THROW(e.add_event(bad), Error);  // not on a step boundary
}

TEST(Execution, CommandsFromAnotherThreadApplyInOrderAtStepBoundaries) {
  auto s = std::make_unique<System>();
  auto& gain = add(*s, "gain", std::make_unique<Gain>());
  Execution e(std::move(s), from_seconds(0.001));
  const VariableHandle u = e.system().resolve("gain.u");
  std::vector<std::pair<std::int64_t, double>> applied;
  const auto step = [&] {
    e.step();
    for (const auto& c : e.applied_commands()) applied.emplace_back(e.step_count() - 1, c.real_value);
  };
  e.initialize();
  constexpr int n = 2000;
  std::atomic<bool> done{false};
  std::thread producer([&] {
    for (int i = 1; i <= n; ++i) {
      Command c;
      c.variable = "gain.u";
      c.target = u;
      c.real_value = i;
      e.commands().push(c);
      if (i % 100 == 0) std::this_thread::yield();
    }
    done = true;
  });
  while (!done || e.commands().pending() > 0) step();
  producer.join();
  step();
  ASSERT_EQ(applied.size(), static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) EXPECT_EQ(applied[i].second, i + 1.0);
  for (int i = 1; i < n; ++i) EXPECT_LE(applied[i - 1].first, applied[i].first);  // step numbers never go back
  EXPECT_EQ(gain.u, double(n));
}

TEST(Execution, InboxRefusesCommandsOfAnotherGeneration) {
  auto s = std::make_unique<System>();
  auto& gain = add(*s, "gain", std::make_unique<Gain>());
  Execution e(std::move(s), from_seconds(0.001));
  auto inbox = std::make_shared<CommandInbox>();
  inbox->open(7);
  e.use_inbox(inbox);
  e.initialize();
  Command c;
  c.variable = "gain.u";
  c.target = e.system().resolve("gain.u");
  c.real_value = 3.0;
  std::vector<Command> stale{c};
  EXPECT_FALSE(inbox->push(6, stale));  // validated against the previous scenario
  EXPECT_EQ(inbox->pending(), 0u);
  std::vector<Command> current{c};
  EXPECT_TRUE(inbox->push(7, current));
  inbox->push(c);  // untagged: the current generation
  inbox->open(8);  // a new scenario drops what was pending
  e.step();
  EXPECT_TRUE(e.applied_commands().empty());
  EXPECT_EQ(gain.u, 0.0);
  std::vector<Command> next{c};
  EXPECT_TRUE(inbox->push(8, next));
  e.step();
  ASSERT_EQ(e.applied_commands().size(), 1u);
  EXPECT_EQ(gain.u, 3.0);
}

TEST(Execution, ConnectedInputCannotBeSetDirectly) {
  auto s = std::make_unique<System>();
  add(*s, "clock", std::make_unique<Clock>());
  add(*s, "gain", std::make_unique<Gain>());
  s->connect({"clock.t", "gain.u", 1, 0, ""});
  Execution e(std::move(s), from_seconds(0.1));
  e.initialize();
  const VariableHandle u = e.system().resolve("gain.u");
  EXPECT_TRUE(e.is_connected_input(u));
  EXPECT_THROW(e.set_value(u, 1.0), Error);
}

TEST(Execution, ComponentFailureStopsTheRunWithAClearMessage) {
  auto s = std::make_unique<System>();
  add(*s, "faulty", std::make_unique<testing::Faulty>(true));
  Execution e(std::move(s), from_seconds(0.1));
  e.initialize();
  try {
    e.run_until(from_seconds(2.0));
    FAIL();
  } catch (const Error& err) {
    EXPECT_EQ(err.category(), ErrorCategory::model);
    EXPECT_EQ(std::string(err.what()).rfind("'faulty' failed at t = 0.5", 0), 0u) << err.what();
  }
  EXPECT_TRUE(e.failed());
  EXPECT_THROW(e.step(), Error);
}

TEST(Execution, IntegerAndBooleanConnections) {
  auto s = std::make_unique<System>();
  add(*s, "a", std::make_unique<Gain>());
  auto& b = add(*s, "b", std::make_unique<Gain>());
  s->connect({"a.steps", "b.count_in", 1, 0, ""});
  Execution e(std::move(s), from_seconds(0.1));
  e.initialize();
  for (int k = 0; k < 4; ++k) e.step();
  EXPECT_EQ(b.count_in, 4);
}

}  // namespace marops

namespace marops {

// The stepping thread's drain never waits: a drain that finds the lock held takes nothing and is counted, and the
// commands come with a later drain; none is lost or applied twice.
TEST(CommandInbox, TryDrainUnderAConcurrentPusherLosesNothing) {
  CommandInbox inbox;
  inbox.open(1);
  constexpr int pushed = 20000;
  std::thread pusher([&] {
    Command c;
    c.variable = "gain.u";
    for (int i = 0; i < pushed; ++i) {
      c.real_value = i;
      inbox.push(c);
    }
  });
  std::vector<Command> out;
  std::vector<double> received;
  std::int64_t refused = 0;
  while (received.size() < static_cast<std::size_t>(pushed)) {
    if (!inbox.try_drain(out)) {
      ++refused;
      EXPECT_TRUE(out.empty());
    }
    for (const auto& c : out) received.push_back(c.real_value);
  }
  pusher.join();
  EXPECT_EQ(received.size(), static_cast<std::size_t>(pushed));
  for (int i = 0; i < pushed; ++i) ASSERT_EQ(received[static_cast<std::size_t>(i)], i);  // in order, each once
  EXPECT_EQ(inbox.contended_drains(), refused);
  EXPECT_EQ(inbox.pending(), 0u);
}

}  // namespace marops

namespace marops {

// --profile's split (step_profile.hpp): one bucket per instance in system order, only due components' steps timed,
// only the steps after enable_profile counted, and the results the same with the clock read or not.
TEST(Execution, ProfileTimesOnlyDueStepsAndLeavesResultsUnchanged) {
  auto run = [](bool profile) {
    auto s = std::make_unique<System>();
    add(*s, "clock", std::make_unique<Clock>());
    auto& gain = add(*s, "gain", std::make_unique<Gain>());
    add(*s, "slow", std::make_unique<Gain>(), 5);
    s->connect({"clock.t", "gain.u", 2.0, 1.0, ""});
    auto e = std::make_unique<Execution>(std::move(s), from_seconds(0.1));
    e->initialize();
    e->step();  // step 0: every component is due
    if (profile) e->enable_profile();
    for (int k = 1; k < 5; ++k) e->step();  // steps 1..4: "slow" (multiple 5) is not due
    return std::make_pair(std::move(e), gain.y);
  };
  auto [plain, plain_y] = run(false);
  auto [profiled, profiled_y] = run(true);
  EXPECT_EQ(plain_y, profiled_y);
  EXPECT_FALSE(plain->profiling());
  EXPECT_EQ(plain->profile().steps, 0);
  ASSERT_TRUE(profiled->profiling());
  const StepProfile& p = profiled->profile();
  EXPECT_EQ(p.steps, 4);
  ASSERT_EQ(p.component_s.size(), 3u);
  EXPECT_EQ(p.component_s[2], 0.0) << "a component that was not due was timed";
  for (double c : p.component_s) EXPECT_GE(c, 0.0);
  EXPECT_GE(p.transfer_s, 0.0);
  EXPECT_GE(p.observers_s, 0.0);
}

}  // namespace marops
