// FMI 1.0 FMUs in scenarios ({"type": "fmu"}): parameters and start values by name, the run against the FMU's
// discrete solution and the closed form, an FMI 1.0 output driving an FMI 1.0 input, an error status that fails the
// run naming component, time and status, and the same run isolated in a host process.
#include <fstream>

#include "../common/error_message.hpp"
#include "../common/temp_dir_test.hpp"
#include "fmu1_decay.hpp"
#include "fmu_isolation_support.hpp"
#include "marops/config/scenario.hpp"
#include "marops/core/error.hpp"
#include "marops/models/register.hpp"

namespace {

namespace fs = std::filesystem;

class Fmu1Scenario : public marops::test_support::TempDirTest {
 protected:
  Fmu1Scenario() : TempDirTest("fmu1_scenario") {}
  void SetUp() override {
    TempDirTest::SetUp();
    fs::copy_file(fmu_test::test_fmu("Dahlquist1"), dir_ / "Dahlquist1.fmu", fs::copy_options::overwrite_existing);
  }
  marops::Scenario load(const std::string& components, const std::string& connections = "") {
    return marops::load_scenario(write("scenario.json", R"({"name": "fmi1", "base_step_s": 0.02, "duration_s": 2,
                                                            "components": [)" + components +
                                                            R"(], "connections": [)" + connections + "]}"),
                                 marops::models::builtin_registry());
  }
};

double value(const marops::Scenario& s, const std::string& name) {
  return s.execution->get_real(s.execution->system().resolve(name));
}

TEST_F(Fmu1Scenario, RunsWithItsParametersAndStartValuesByName) {
  marops::Scenario s = load(R"({"name": "decay", "type": "fmu", "fmu": "Dahlquist1.fmu",
                                "parameters": {"k": -0.8, "x0": 3, "label": "tank", "hold": false, "scheme": 1}})");
  marops::initialize_scenario(s);
  const fmu_test::Decay decay{3.0, -0.8, 0.02};
  EXPECT_EQ(value(s, "decay.x"), 3.0);
  for (int n = 1; n <= 100; ++n) {
    s.execution->step();
    const double x = value(s, "decay.x");
    EXPECT_NEAR(x, decay.discrete(n), decay.relative_tolerance * decay.discrete(n)) << "step " << n;
    EXPECT_NEAR(x, decay.closed_form(n), decay.euler_bound(n)) << "step " << n;
  }
  EXPECT_EQ(value(s, "decay.steps"), 100.0);
}

TEST_F(Fmu1Scenario, AnOutputDrivesAnotherFmusBooleanInput) {
  // b holds its x on the steps that start with a's step count odd: b moves on every other step.
  marops::Scenario s = load(R"({"name": "a", "type": "fmu", "fmu": "Dahlquist1.fmu"},
                               {"name": "b", "type": "fmu", "fmu": "Dahlquist1.fmu", "parameters": {"k": -0.5}})",
                            R"({"from": "a.odd", "to": "b.hold"})");
  marops::initialize_scenario(s);
  for (int n = 1; n <= 10; ++n) s.execution->step();
  const fmu_test::Decay b{1.0, -0.5, 0.02};
  EXPECT_NEAR(value(s, "b.x"), b.discrete(5), b.relative_tolerance);
  EXPECT_EQ(value(s, "a.steps"), 10.0);
}

TEST_F(Fmu1Scenario, UnknownParameterNamesSuggestTheFmusVariables) {
  const std::string m = marops::test_support::error_message(
      [&] { load(R"({"name": "decay", "type": "fmu", "fmu": "Dahlquist1.fmu", "parameters": {"kk": 2}})"); });
  EXPECT_NE(m.find("/components/0/parameters/kk"), std::string::npos) << m;
  EXPECT_NE(m.find("'decay' (Dahlquist1) has no variable 'kk' (did you mean: k"), std::string::npos) << m;
}

TEST_F(Fmu1Scenario, AnErrorStatusFailsTheRunNamingComponentTimeAndStatus) {
  for (const char* isolation : {"in_process", "process"}) {
    marops::Scenario s = load(std::string(R"({"name": "decay", "type": "fmu", "fmu": "Dahlquist1.fmu", "isolation": ")") +
                              isolation + R"(", "parameters": {"fail_at_step": 3}})");
    marops::initialize_scenario(s);
    const std::string message = marops::test_support::error_message([&] {
      for (int i = 0; i < 10; ++i) s.execution->step();
    });
    EXPECT_NE(message.find("decay (FMU Dahlquist1"), std::string::npos) << isolation << ": " << message;
    EXPECT_NE(message.find("Dahlquist1_fmiDoStep at t = 0.04 s returned fmiError"), std::string::npos)
        << isolation << ": " << message;
    EXPECT_NE(message.find("step 3 fails (fail_at_step)"), std::string::npos) << isolation << ": " << message;
  }
  EXPECT_TRUE(fmu_test::no_child_left());
}

TEST_F(Fmu1Scenario, IsolatedAndInProcessRunsAreBitIdentical) {
  marops::Scenario s = load(R"({"name": "here", "type": "fmu", "fmu": "Dahlquist1.fmu", "isolation": "in_process",
                                "parameters": {"k": -0.3, "x0": 5}},
                               {"name": "there", "type": "fmu", "fmu": "Dahlquist1.fmu", "isolation": "process",
                                "parameters": {"k": -0.3, "x0": 5}})");
  marops::initialize_scenario(s);
  for (int n = 1; n <= 50; ++n) {
    s.execution->step();
    EXPECT_EQ(value(s, "there.x"), value(s, "here.x")) << "step " << n;
  }
  s.execution.reset();
  EXPECT_TRUE(fmu_test::no_child_left());
}

}  // namespace
