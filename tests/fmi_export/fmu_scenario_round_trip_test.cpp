// The whole DP scenario (scenarios/gunnerus_dp.json) with every instance exported as an FMU (export_fmu, what
// `marops export-fmu --scenario` writes) and imported back as "type": "fmu", in process, connected as the native
// instances are: every variable of every instance is bit-identical to the native run's after every step, through the
// events at 50 s that switch DP on.
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "../common/temp_dir_test.hpp"
#include "marops/config/scenario.hpp"
#include "marops/fmi_export/export_fmu.hpp"
#include "marops/models/register.hpp"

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

// The first difference between the instances' variables, or "".
std::string difference(const System& a, const System& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Component& n = a.component(i);
    const Component& f = b.component(b.instance_index(a.name(i)));
    for (const VariableDescription& v : n.description().variables) {
      const VariableDescription* w = f.description().find(v.name);
      if (!w) return a.name(i) + "." + v.name + " is not in the FMU";
      bool same = true;
      if (v.type == VariableType::real) {
        double x = 0, y = 0;
        n.get_real(&v.reference, 1, &x);
        f.get_real(&w->reference, 1, &y);
        same = std::memcmp(&x, &y, sizeof x) == 0;
      } else if (v.type == VariableType::integer) {
        std::int64_t x = 0, y = 0;
        n.get_integer(&v.reference, 1, &x);
        f.get_integer(&w->reference, 1, &y);
        same = x == y;
      } else if (v.type == VariableType::boolean) {
        bool x = false, y = false;
        n.get_boolean(&v.reference, 1, &x);
        f.get_boolean(&w->reference, 1, &y);
        same = x == y;
      }
      if (!same) return a.name(i) + "." + v.name;
    }
  }
  return {};
}

TEST_F(FmuScenarioRoundTrip, GunnerusDpWithEveryInstanceAnFmuIsBitIdentical) {
  const std::string file = std::string(MAROPS_SOURCE_DIR) + "/scenarios/gunnerus_dp.json";
  Scenario native = load_scenario(file, models::builtin_registry());
  const System& system = native.execution->system();
  nlohmann::json document = native.resolved;
  for (nlohmann::json& c : document.at("components")) {
    const std::string name = c.at("name").get<std::string>();
    const std::size_t index = system.instance_index(name);
    fmi_export::Experiment experiment;
    experiment.start_time_s = to_seconds(native.start_time);
    experiment.step_size_s = to_seconds(native.base_step * system.step_multiple(index));
    experiment.tolerance = native.tolerance;
    experiment.seed = native.seed;
    const fs::path fmu = dir_ / (name + ".fmu");
    fmi_export::export_fmu(system.component(index), experiment, fs::path(file).parent_path().string(),
                           MAROPS_FMU_MODULE, fmu.string());
    c = nlohmann::json{{"name", name}, {"type", "fmu"}, {"fmu", fmu.string()}};  // its values are in the FMU
  }
  Scenario imported = load_scenario_json(document, file, models::builtin_registry());
  initialize_scenario(native);
  initialize_scenario(imported);
  ASSERT_EQ(difference(native.execution->system(), imported.execution->system()), "") << "after initialization";
  const int steps = 5200;  // 52 s: past the events at 50 s
  for (int k = 1; k <= steps; ++k) {
    native.execution->step();
    imported.execution->step();
    ASSERT_EQ(difference(native.execution->system(), imported.execution->system()), "") << "after step " << k;
  }
  EXPECT_EQ(native.execution->time(), imported.execution->time());
}

}  // namespace
