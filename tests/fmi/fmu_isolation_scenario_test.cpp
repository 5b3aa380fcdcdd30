// FMUs with "isolation" in scenarios: the keys "isolation" and "timeout_s" read and refused with the file, the JSON
// path and what was expected; a crash of an isolated FMU in a scenario's run names the component and the time.
#include <fstream>

#include "../common/error_message.hpp"
#include "../common/temp_dir_test.hpp"
#include "fmu_isolation_support.hpp"
#include "marops/config/scenario.hpp"
#include "marops/core/error.hpp"
#include "marops/models/register.hpp"

namespace {

namespace fs = std::filesystem;
using fmu_test::test_fmu;

// The scenario keys: "isolation" and "timeout_s" on an FMU component, refused elsewhere and out of range.
class FmuIsolationScenario : public marops::test_support::TempDirTest {
 protected:
  FmuIsolationScenario() : TempDirTest("fmu_isolation") {}
  void SetUp() override {
    TempDirTest::SetUp();
    for (const char* id : {"Counter", "Segfault"}) {
      fs::copy_file(test_fmu(id), dir_ / (std::string(id) + ".fmu"), fs::copy_options::overwrite_existing);
    }
  }
  marops::Scenario load(const std::string& component) {
    const fs::path p = dir_ / "scenario.json";
    std::ofstream(p) << R"({"name": "iso", "base_step_s": 0.1, "duration_s": 1, "components": [)" << component
                     << R"(], "connections": []})";
    return marops::load_scenario(p.string(), marops::models::builtin_registry());
  }
  std::string error_of(const std::string& component) {
    return marops::test_support::error_message([&] { load(component); });
  }
};

TEST_F(FmuIsolationScenario, RefusesBadIsolationKeys) {
  EXPECT_NE(error_of(R"({"name": "c", "type": "fmu", "fmu": "Counter.fmu", "isolation": "sideways"})")
                .find(R"(/components/0/isolation: expected "in_process" or "process")"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"name": "c", "type": "fmu", "fmu": "Counter.fmu", "isolation": "process", "timeout_s": 0})")
                .find("/components/0/timeout_s: expected a wall-clock time in seconds > 0 and <= 86400"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"name": "c", "type": "fmu", "fmu": "Counter.fmu", "isolation": "process", "timeout_s": 1e6})")
                .find("/components/0/timeout_s: expected a wall-clock time in seconds > 0 and <= 86400"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"name": "c", "type": "fmu", "fmu": "Counter.fmu", "timeout_s": 2})")
                .find("runs in process"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"name": "m", "type": "MassSpringDamper", "isolation": "process"})")
                .find(R"("isolation" is for a component of type "fmu")"),
            std::string::npos);
}

TEST_F(FmuIsolationScenario, CrashInAScenarioFailsTheRunNamingComponentAndTime) {
  marops::Scenario s = load(R"({"name": "rogue", "type": "fmu", "fmu": "Segfault.fmu", "isolation": "process",
                                "timeout_s": 30, "parameters": {"fail_at_s": 0.3}})");
  marops::initialize_scenario(s);
  const std::string message = marops::test_support::error_message([&] {
    for (int i = 0; i < 10; ++i) s.execution->step();
  });
  EXPECT_NE(message.find("rogue (FMU Segfault"), std::string::npos) << message;
  EXPECT_NE(message.find("was killed by signal SIGSEGV"), std::string::npos) << message;
  EXPECT_NE(message.find("during doStep at t = 0.3 s"), std::string::npos) << message;
  s.execution.reset();
  EXPECT_TRUE(fmu_test::no_child_left());
}

}  // namespace
