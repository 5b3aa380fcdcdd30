// FMUs in scenarios: "type": "fmu" with the file relative to the scenario; connections between FMUs of every
// connectable type; an FMU next to a native component; parameters by name with suggestions; and a failing FMU call
// that names the component, the time and the status.
#include <cmath>
#include <fstream>

#include "../common/error_message.hpp"
#include "../common/temp_dir_test.hpp"
#include "fmu_test_support.hpp"
#include "marops/config/scenario.hpp"
#include "marops/core/error.hpp"
#include "marops/models/register.hpp"

namespace {

namespace fs = std::filesystem;
using fmu_test::reference_fmu;

class FmuScenario : public marops::test_support::TempDirTest {
 protected:
  FmuScenario() : TempDirTest("fmu_scenario") {}
  void SetUp() override {
    if (!fs::exists(reference_fmu(3, "Feedthrough"))) {
      GTEST_SKIP() << "the Reference FMUs are not there (" << reference_fmu(3, "Feedthrough")
                   << "): put the shared test files next to the source tree or set MAROPS_FMU_DIR";
    }
    fs::create_directories(dir_ / "fmus");
    for (int version : {2, 3}) {
      for (const char* model : {"Feedthrough", "Dahlquist"}) {
        fs::copy_file(reference_fmu(version, model), dir_ / "fmus" / (std::string(model) + std::to_string(version) + ".fmu"),
                      fs::copy_options::overwrite_existing);
      }
    }
  }
  marops::Scenario load(const std::string& text) {
    return marops::load_scenario(write("scenario.json", text), marops::models::builtin_registry());
  }
  std::string error_of(const std::string& text) {
    return marops::test_support::error_message([&] { load(text); });
  }
};

double value(const marops::Scenario& s, const std::string& name) {
  return s.execution->get_real(s.execution->system().resolve(name));
}

TEST_F(FmuScenario, FeedthroughFmusConnectEveryConnectableType) {
  // a's inputs are set by the scenario; a's outputs drive b's inputs; b's outputs are read. (Strings are not
  // connectable in marops: docs/architecture.md.)
  marops::Scenario s = load(R"({
    "name": "ft", "base_step_s": 0.01, "duration_s": 1,
    "components": [
      { "name": "a", "type": "fmu", "fmu": "fmus/Feedthrough3.fmu",
        "parameters": { "Float64_continuous_input": 0.25, "Float32_continuous_input": 1.5, "Int16_input": -7,
                        "UInt64_input": 9000000000, "Boolean_input": true, "Enumeration_input": 2 } },
      { "name": "b", "type": "fmu", "fmu": "fmus/Feedthrough3.fmu" },
      { "name": "c", "type": "fmu", "fmu": "fmus/Feedthrough2.fmu" }
    ],
    "connections": [
      { "from": "a.Float64_continuous_output", "to": "b.Float64_continuous_input", "factor": 2, "offset": 1 },
      { "from": "a.Float32_continuous_output", "to": "b.Float32_continuous_input" },
      { "from": "a.Int16_output", "to": "b.Int16_input" },
      { "from": "a.UInt64_output", "to": "b.UInt64_input" },
      { "from": "a.Boolean_output", "to": "b.Boolean_input" },
      { "from": "a.Enumeration_output", "to": "b.Enumeration_input" },
      { "from": "b.Float64_continuous_output", "to": "c.Float64_continuous_input" },
      { "from": "b.Int16_output", "to": "c.Int32_input" }
    ]
  })");
  marops::initialize_scenario(s);
  for (int i = 0; i < 5; ++i) s.execution->step();
  EXPECT_EQ(value(s, "b.Float64_continuous_output"), 2 * 0.25 + 1);
  EXPECT_EQ(value(s, "b.Float32_continuous_output"), 1.5);
  EXPECT_EQ(value(s, "b.Int16_output"), -7);
  EXPECT_EQ(value(s, "b.UInt64_output"), 9000000000.0);
  EXPECT_EQ(value(s, "b.Boolean_output"), 1.0);
  EXPECT_EQ(value(s, "b.Enumeration_output"), 2);
  EXPECT_EQ(value(s, "c.Float64_continuous_output"), 1.5);  // FMI 3 into FMI 2
  EXPECT_EQ(value(s, "c.Int32_output"), -7);
}

TEST_F(FmuScenario, AnFmuDrivesANativeComponentAndBack) {
  // Dahlquist (FMI 2) x(t) pushes the native mass-spring-damper; its position drives a Feedthrough (FMI 3).
  marops::Scenario s = load(R"({
    "name": "mixed", "base_step_s": 0.1, "duration_s": 2,
    "components": [
      { "name": "decay", "type": "fmu", "fmu": "fmus/Dahlquist2.fmu", "parameters": { "k": 0.5 } },
      { "name": "msd", "type": "MassSpringDamper", "parameters": { "m": 1.0, "k": 4.0, "c": 0.5 } },
      { "name": "ft", "type": "fmu", "fmu": "fmus/Feedthrough3.fmu" }
    ],
    "connections": [
      { "from": "decay.x", "to": "msd.force" },
      { "from": "msd.x", "to": "ft.Float64_continuous_input" }
    ]
  })");
  marops::initialize_scenario(s);
  for (int n = 1; n <= 20; ++n) {
    s.execution->step();
    // The FMU integrates x' = -k x with forward Euler of step 0.1 s: x_n = (1 - 0.05)^n.
    EXPECT_NEAR(value(s, "decay.x"), std::pow(0.95, n), 1e-12);
    EXPECT_EQ(value(s, "msd.force"), value(s, "decay.x"));
    EXPECT_EQ(value(s, "ft.Float64_continuous_input"), value(s, "msd.x"));
    // Direct feedthrough: the FMU computes the output from the input as it is when read.
    EXPECT_EQ(value(s, "ft.Float64_continuous_output"), value(s, "msd.x"));
  }
  EXPECT_GT(value(s, "msd.x"), 0.0);  // pushed by a positive force from rest
}

TEST_F(FmuScenario, UnknownParameterNamesSuggestTheFmusVariables) {
  const std::string m = error_of(R"({ "name": "p", "base_step_s": 0.1, "duration_s": 1,
    "components": [ { "name": "decay", "type": "fmu", "fmu": "fmus/Dahlquist3.fmu", "parameters": { "kk": 2 } } ] })");
  EXPECT_NE(m.find("/components/0/parameters/kk"), std::string::npos) << m;
  EXPECT_NE(m.find("'decay' (Dahlquist) has no variable 'kk' (did you mean: k?)"), std::string::npos) << m;
}

TEST_F(FmuScenario, AMissingFmuFileNamesTheScenarioPath) {
  const std::string m = error_of(R"({ "name": "p", "base_step_s": 0.1, "duration_s": 1,
    "components": [ { "name": "d", "type": "fmu", "fmu": "fmus/Nothing.fmu" } ] })");
  EXPECT_NE(m.find("/components/0/fmu"), std::string::npos) << m;
  EXPECT_NE(m.find("Nothing.fmu: no such FMU file"), std::string::npos) << m;
  const std::string no_file = error_of(R"({ "name": "p", "base_step_s": 0.1, "duration_s": 1,
    "components": [ { "name": "d", "type": "MassSpringDamper", "fmu": "fmus/Dahlquist3.fmu" } ] })");
  EXPECT_NE(no_file.find("names the file of a component of type \"fmu\""), std::string::npos) << no_file;
}

TEST(FmuStatus, AnErrorStatusFailsTheStepNamingComponentTimeAndStatus) {
  for (int version : {2, 3}) {
    const std::string path = reference_fmu(version, "Dahlquist");
    FMU_OR_SKIP(path);
    fmu_test::Fmu fmu(path, 10.0, "decay");
    fmu.initialize();
    fmu.step(100000000);
    // The FMU is at t = 0.1 s; a step from another communication point is refused by it with an error status.
    try {
      fmu.component().do_step(500000000, 100000000);
      FAIL() << "the FMU accepted a step from the wrong time";
    } catch (const marops::Error& e) {
      const std::string m = e.what();
      EXPECT_EQ(e.category(), marops::ErrorCategory::model);
      const std::string status = version == 2 ? "fmi2DoStep at t = 0.5 s returned fmi2Error" : "fmi3DoStep at t = 0.5 s returned fmi3Error";
      EXPECT_NE(m.find("decay (FMU Dahlquist"), std::string::npos) << m;
      EXPECT_NE(m.find(status), std::string::npos) << m;
      EXPECT_NE(m.find("the FMU logged: "), std::string::npos) << m;
    }
    EXPECT_EQ(fmu.component().lifecycle_state(), marops::LifecycleState::failed);
    ASSERT_FALSE(fmu.log().empty());  // the FMU's message reached the log with instance, category and status
    EXPECT_EQ(fmu.log().back().instance, "decay");
    EXPECT_EQ(fmu.log().back().status, version == 2 ? "fmi2Error" : "fmi3Error");
    EXPECT_FALSE(fmu.log().back().category.empty());
  }
}

}  // namespace
