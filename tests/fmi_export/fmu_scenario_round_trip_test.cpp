// The whole DP scenario (scenarios/gunnerus_dp.json) with every instance exported as an FMU (export_fmu, what
// `marops export-fmu --scenario` writes) and imported back as "type": "fmu", connected as the native instances are,
// once in process and once isolated (every instance in a host process of its own), side by side with the native run
// from one export: every variable of every instance is bit-identical to the native run's after every step. In process
// for 52 s, through the events at 50 s that switch DP on; isolated for the first 2 s only, since there every get, set
// and step of the master is a round trip to a child process (docs/fmi.md, "Isolation").
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "../common/temp_dir_test.hpp"
#include "marops/models/register.hpp"
#include "round_trip_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace marops;

class FmuScenarioRoundTrip : public test_support::TempDirTest {
 protected:
  FmuScenarioRoundTrip() : TempDirTest("fmu_scenario_round_trip") {}
  void SetUp() override {
    TempDirTest::SetUp();
    setenv("XDG_CACHE_HOME", (dir_ / "cache").c_str(), 1);
  }
};

TEST_F(FmuScenarioRoundTrip, GunnerusDpWithEveryInstanceAnFmuIsBitIdentical) {
  const std::string file = std::string(MAROPS_SOURCE_DIR) + "/scenarios/gunnerus_dp.json";
  Scenario native = load_scenario(file, models::builtin_registry());
  nlohmann::json in_process = native.resolved, isolated = native.resolved;
  for (std::size_t i = 0; i < in_process.at("components").size(); ++i) {
    const std::string name = in_process["components"][i].at("name").get<std::string>();
    const fs::path fmu = dir_ / (name + ".fmu");
    round_trip::export_instance(native, name, fs::path(file).parent_path().string(), fmu.string());
    in_process["components"][i] = round_trip::fmu_entry(name, fmu.string(), fmi::Isolation::in_process);
    isolated["components"][i] = round_trip::fmu_entry(name, fmu.string(), fmi::Isolation::process);
  }
  Scenario a = load_scenario_json(in_process, file, models::builtin_registry());
  auto b = std::make_unique<Scenario>(load_scenario_json(isolated, file, models::builtin_registry()));
  initialize_scenario(native);
  initialize_scenario(a);
  initialize_scenario(*b);
  const System& n = native.execution->system();
  ASSERT_EQ(round_trip::difference(n, a.execution->system()), "") << "after initialization, in process";
  ASSERT_EQ(round_trip::difference(n, b->execution->system()), "") << "after initialization, isolated";
  const int steps = 5200, isolated_steps = 200;  // 52 s (past the events at 50 s); 2 s
  for (int k = 1; k <= steps; ++k) {
    native.execution->step();
    a.execution->step();
    ASSERT_EQ(round_trip::difference(n, a.execution->system()), "") << "after step " << k << ", in process";
    if (!b) continue;
    b->execution->step();
    ASSERT_EQ(round_trip::difference(n, b->execution->system()), "") << "after step " << k << ", isolated";
    if (k == isolated_steps) b.reset();  // ends the host processes
  }
  EXPECT_EQ(native.execution->time(), a.execution->time());
}

}  // namespace
