// Process isolation with the FMUs this folder builds: the well-behaved Counter gives bit-identical values in
// process and isolated (steps, gets, sets, save and restore); Segfault, Abort, Hang and Exit fail their call with a message
// naming the instance, the FMU, the call, the simulation time and how the host process ended, the FMU's last log
// message forwarded, no child left behind, and this process going on.
#include <cmath>
#include <cstring>

#include "fmu_isolation_support.hpp"
#include "marops/core/error.hpp"

namespace {

using fmu_test::Fmu;
using fmu_test::test_fmu;
using marops::fmi::Isolation;
using marops::from_seconds;

// Bitwise equality of two doubles (the channel copies their bytes: not even the last bit may differ).
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Sample {
  double x;
  std::int64_t steps;
  bool odd;
};

// The Counter driven with an input that changes every step, a gain set at setup, a save at step 300 and a restore
// of it after step 600, then 300 steps again: the trajectory as read back.
std::vector<Sample> drive(Isolation isolation) {
  Fmu f(test_fmu("Counter"), 1.0, "counter", isolation);
  f.set("k", 0.7);
  f.initialize();
  std::vector<Sample> out;
  marops::ComponentState saved;
  for (int i = 0; i < 900; ++i) {
    if (i == 300) saved = f.component().save_state();
    if (i == 600) f.component().restore_state(saved);
    f.set("u", std::sin(0.01 * i));
    f.step(from_seconds(1e-3));
    out.push_back({f.real("x"), f.integer("steps"), f.boolean("odd")});
  }
  f.component().terminate();
  return out;
}

std::string failure_of(const std::string& id, double timeout_s = marops::fmi::default_timeout_s) {
  Fmu f(test_fmu(id), 1.0, "rogue", Isolation::process, timeout_s);
  f.initialize();
  try {
    for (int i = 0; i < 10; ++i) f.step(from_seconds(0.1));  // misbehaves in the step from t = 0.5 s
  } catch (const marops::Error& e) {
    EXPECT_EQ(e.category(), marops::ErrorCategory::model);
    EXPECT_EQ(f.component().lifecycle_state(), marops::LifecycleState::failed);
    EXPECT_TRUE(fmu_test::no_child_left()) << "the host process of " << id << " was not reaped";
    f.component().terminate();  // allowed after a failure, and does not wait for the dead child
    return e.what();
  }
  return "no error";
}

void expect_names_the_call(const std::string& message, const std::string& id) {
  EXPECT_NE(message.find("rogue (FMU " + id + ", " + test_fmu(id) + ")"), std::string::npos) << message;
  EXPECT_NE(message.find("during doStep at t = 0.5 s"), std::string::npos) << message;
  EXPECT_NE(message.find("(the FMU's last message: misbehaving at t = 0.5 s)"), std::string::npos) << message;
}

}  // namespace

TEST(FmuIsolation, WellBehavedFmuGivesBitIdenticalResults) {
  const std::vector<Sample> in_process = drive(Isolation::in_process);
  const std::vector<Sample> isolated = drive(Isolation::process);
  ASSERT_EQ(in_process.size(), isolated.size());
  for (std::size_t i = 0; i < in_process.size(); ++i) {
    ASSERT_TRUE(same_bits(in_process[i].x, isolated[i].x)) << "step " << i << ": " << in_process[i].x << " vs "
                                                           << isolated[i].x;
    ASSERT_EQ(in_process[i].steps, isolated[i].steps) << "step " << i;
    ASSERT_EQ(in_process[i].odd, isolated[i].odd) << "step " << i;
  }
  // The restore took the FMU back: after 900 steps it counted 300 + 300 + 300 - 300 = 600.
  EXPECT_EQ(isolated.back().steps, 600);
  EXPECT_TRUE(fmu_test::no_child_left());
}

TEST(FmuIsolation, DescriptionIsTheInProcessOne) {
  Fmu in_process(test_fmu("Counter"));
  Fmu isolated(test_fmu("Counter"), 0.0, "fmu", Isolation::process);
  const auto& a = in_process.component().description().variables;
  const auto& b = isolated.component().description().variables;
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, b[i].name);
    EXPECT_EQ(a[i].reference, b[i].reference);
    EXPECT_EQ(a[i].type, b[i].type);
    EXPECT_EQ(a[i].causality, b[i].causality);
    EXPECT_EQ(a[i].unit, b[i].unit);
  }
}

TEST(FmuIsolation, SegfaultFailsTheRunNamingTheSignal) {
  const std::string message = failure_of("Segfault");
  expect_names_the_call(message, "Segfault");
  EXPECT_NE(message.find("was killed by signal SIGSEGV"), std::string::npos) << message;
}

TEST(FmuIsolation, AbortFailsTheRunNamingTheSignal) {
  const std::string message = failure_of("Abort");
  expect_names_the_call(message, "Abort");
  EXPECT_NE(message.find("was killed by signal SIGABRT"), std::string::npos) << message;
}

TEST(FmuIsolation, AnFmuThatExitsFailsTheRunNamingItsExitCode) {
  const std::string message = failure_of("Exit");
  expect_names_the_call(message, "Exit");
  EXPECT_NE(message.find("exited with code 3"), std::string::npos) << message;
}

TEST(FmuIsolation, EndlessLoopIsKilledAfterTheTimeout) {
  const std::string message = failure_of("Hang", 0.5);
  expect_names_the_call(message, "Hang");
  EXPECT_NE(message.find("did not answer within its timeout of 0.5 s (wall-clock) and was killed"), std::string::npos)
      << message;
}

TEST(FmuIsolation, AnErrorTheFmuReportsKeepsTheChildAndItsMessage) {
  // An unknown value reference is the component's own usage error, passed back with its category and text.
  Fmu f(test_fmu("Counter"), 0.0, "counter", Isolation::process);
  const marops::value_ref missing = 99;
  double x = 0;
  try {
    f.component().get_real(&missing, 1, &x);
    ADD_FAILURE() << "no error";
  } catch (const marops::Error& e) {
    EXPECT_EQ(e.category(), marops::ErrorCategory::usage);
    EXPECT_NE(std::string(e.what()).find("no real variable with reference 99"), std::string::npos) << e.what();
  }
  f.initialize();  // the child still serves
  f.step(from_seconds(0.1));
  EXPECT_EQ(f.integer("steps"), 1);
}
