// Declared state: a model declares its internal state once (as it declares variables) and the core saves and restores
// it: round trip of every supported kind, refusal of a state that does not fit (named in the error), opaque blobs, and
// the continuous state of a ContinuousComponent as an entry of its own.
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "marops/core/continuous_component.hpp"
#include "marops/core/error.hpp"
#include "marops/core/native_component.hpp"
#include "test_components.hpp"

namespace marops {
namespace {

enum class Mode : int { idle = 0, running = 7 };

// A filter with internal state of every kind the core supports; each step changes all of it.
class Stateful : public NativeComponent {
 public:
  explicit Stateful(std::size_t buffer_size = 3) : NativeComponent("Stateful", "internal state of every kind"),
                                                   buffer_size_(buffer_size) {
    real("u", &u, Causality::input, "", "input");
    real("y", &y, Causality::output, "", "output");
    state("filter", filter.data(), filter.size());
    state("count", &count);
    state("small_count", &small_count);
    state("started", &started);
    state("mode", &mode);
    state("buffer", &buffer);
    state("noise", &engine);
  }
  double u = 0.0, y = 0.0;
  std::array<double, 2> filter{};
  std::int64_t count = 0;
  int small_count = 0;
  bool started = false;
  Mode mode = Mode::idle;
  std::vector<double> buffer;
  std::mt19937_64 engine{42};
  int restores = 0;

 protected:
  void on_initialize() override { buffer.assign(buffer_size_, 0.0); }
  void on_step(time_ns, time_ns) override {
    filter[0] += 0.5 * (u - filter[0]);
    filter[1] = filter[0] * filter[0];
    ++count;
    small_count += 2;
    started = true;
    mode = Mode::running;
    for (std::size_t i = buffer.size(); i-- > 1;) buffer[i] = buffer[i - 1];
    buffer[0] = u + static_cast<double>(engine() % 1000) * 1e-3;
    y = filter[0] + buffer[0];
  }
  void on_restore() override { ++restores; }

 private:
  std::size_t buffer_size_;
};

// An imported model whose state the simulator cannot look into: it hands over a serialized blob.
class Opaque : public NativeComponent {
 public:
  Opaque() : NativeComponent("Opaque", "state as a blob") {
    real("y", &y, Causality::output, "", "output");
    opaque_state(
        "fmu_state", [this] { return std::vector<std::uint8_t>(hidden.begin(), hidden.end()); },
        [this](const std::vector<std::uint8_t>& blob) { hidden.assign(blob.begin(), blob.end()); });
  }
  double y = 0.0;
  std::string hidden = "start";

 protected:
  void on_step(time_ns, time_ns) override {
    hidden += "+";
    y = static_cast<double>(hidden.size());
  }
};

std::vector<double> run(Stateful& c, int steps) {
  std::vector<double> out;
  for (int k = 0; k < steps; ++k) {
    c.u = 0.1 * k;
    c.do_step(0, 10);
    out.push_back(c.y);
  }
  return out;
}

TEST(DeclaredState, RoundTripOfEveryKindContinuesBitIdentically) {
  Stateful c;
  c.setup(testing::context_for("f"));
  c.initialize();
  run(c, 5);
  const ComponentState saved = c.save_state();
  EXPECT_EQ(saved.type_name, "Stateful");
  const auto first = run(c, 20);
  c.restore_state(saved);
  EXPECT_EQ(c.restores, 1);
  EXPECT_EQ(c.count, 5);
  EXPECT_EQ(c.small_count, 10);
  EXPECT_TRUE(c.started);
  EXPECT_EQ(c.mode, Mode::running);
  const auto second = run(c, 20);
  EXPECT_EQ(first, second);  // the engine, buffer and filter were all restored: bit for bit
}

TEST(DeclaredState, EntriesNameWhatTheListsHold) {
  Stateful c;
  c.setup(testing::context_for("f"));
  c.initialize();
  const ComponentState s = c.save_state();
  const StateEntry* filter = s.find("filter");
  ASSERT_NE(filter, nullptr);
  EXPECT_EQ(filter->kind, StateKind::real);
  EXPECT_EQ(filter->count, 2u);
  const StateEntry* buffer = s.find("buffer");
  ASSERT_NE(buffer, nullptr);
  EXPECT_EQ(buffer->count, 3u);
  EXPECT_EQ(s.find("noise")->kind, StateKind::text);
  EXPECT_EQ(s.find("mode")->kind, StateKind::integer);
  EXPECT_EQ(s.integers[s.find("mode")->offset], 0);  // Mode::idle before the first step
  EXPECT_EQ(s.find("real variables")->count, 2u);
  EXPECT_EQ(s.find("no such entry"), nullptr);
}

void expect_refused(Component& c, const ComponentState& s, const std::string& message) {
  try {
    c.restore_state(s);
    FAIL() << "restore accepted: " << message;
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::usage);
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST(DeclaredState, WrongSizeRestoreIsRefusedNamingTheEntry) {
  Stateful small(3), large(4);
  small.setup(testing::context_for("small"));
  large.setup(testing::context_for("large"));
  small.initialize();
  large.initialize();
  run(large, 3);
  const auto before = large.buffer;
  expect_refused(large, small.save_state(),
                 "large (Stateful): restore_state: state 'buffer' holds 3 values, this component has 4");
  EXPECT_EQ(large.buffer, before);  // refused before anything was written
  EXPECT_EQ(large.restores, 0);

  ComponentState edited = small.save_state();
  edited.reals.push_back(0.0);
  expect_refused(small, edited, "small (Stateful): restore_state: the real list holds 8 values, the entries 7");
  edited = small.save_state();
  edited.entries[5].name = "filtre";
  expect_refused(small, edited, "small (Stateful): restore_state: entry 5 is 'filtre', expected 'filter'");
  testing::Gain g;
  g.setup(testing::context_for("g"));
  expect_refused(small, g.save_state(), "small (Stateful): restore_state with the state of a Gain");
}

TEST(DeclaredState, OpaqueStateRoundTrips) {
  Opaque c;
  c.setup(testing::context_for("fmu"));
  c.initialize();
  c.do_step(0, 10);
  const ComponentState saved = c.save_state();
  const StateEntry* blob = saved.find("fmu_state");
  ASSERT_NE(blob, nullptr);
  EXPECT_EQ(blob->kind, StateKind::opaque);
  ASSERT_EQ(saved.opaque.size(), 1u);
  EXPECT_EQ(std::string(saved.opaque[0].begin(), saved.opaque[0].end()), "start+");
  c.do_step(10, 10);
  c.do_step(20, 10);
  EXPECT_EQ(c.hidden, "start+++");
  c.restore_state(saved);
  EXPECT_EQ(c.hidden, "start+");
  EXPECT_EQ(c.y, 6.0);
  c.do_step(10, 10);
  EXPECT_EQ(c.hidden, "start++");
}

TEST(DeclaredState, DeclaringANameTwiceIsAUsageError) {
  class Twice : public NativeComponent {
   public:
    Twice() : NativeComponent("Twice") {
      state("x", &x);
      state("x", &x);
    }
    double x = 0.0;

   protected:
    void on_step(time_ns, time_ns) override {}
  };
  EXPECT_THROW(Twice{}, Error);
}

// x' = -x: the continuous state is the entry "continuous_state" = (t, x).
class Decay : public ContinuousComponent {
 public:
  Decay() : ContinuousComponent("Decay", "x' = -x", IntegratorOptions::Method::bdf) {
    real("x", &x_out, Causality::output, "", "state");
  }
  double x_out = 0.0;

 protected:
  std::size_t state_size() const override { return 1; }
  void initial_state(double* x) override { x[0] = 1.0; }
  void derivatives(double, const double* x, double* xdot) override { xdot[0] = -x[0]; }
  void update_outputs(double, const double* x) override { x_out = x[0]; }
};

TEST(DeclaredState, ContinuousStateIsAnEntryOfItsOwn) {
  Decay d;
  const ComponentState before_initialize = [&] {
    d.setup(testing::context_for("decay"));
    return d.save_state();
  }();
  EXPECT_EQ(before_initialize.find("continuous_state")->count, 0u);
  d.initialize();
  for (int k = 0; k < 10; ++k) d.do_step(from_seconds(0.1 * k), from_seconds(0.1));
  ComponentState s = d.save_state();
  const StateEntry* e = s.find("continuous_state");
  ASSERT_NE(e, nullptr);
  ASSERT_EQ(e->count, 2u);
  EXPECT_DOUBLE_EQ(s.reals[e->offset], 1.0);  // t
  EXPECT_NEAR(s.reals[e->offset + 1], std::exp(-1.0), 1e-4);  // x(1) = e^-1 to the integrator's tolerance
  // Write a new state through the saved state: the integrator restarts from it.
  s.reals[e->offset + 1] = 2.0;
  d.restore_state(s);
  d.do_step(from_seconds(1.0), from_seconds(1.0));
  EXPECT_NEAR(d.x_out, 2.0 * std::exp(-1.0), 1e-4);
  // A state saved before initialize has no continuous state: refused by an initialized component.
  try {
    d.restore_state(before_initialize);
    FAIL() << "restore accepted";
  } catch (const Error& e2) {
    EXPECT_EQ(std::string(e2.what()), "decay (Decay): restore_state: state 'continuous_state' holds 0 values, this component has 2");
  }
}

}  // namespace
}  // namespace marops
