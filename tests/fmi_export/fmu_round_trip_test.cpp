// A native component exported as an FMU (the module marops_fmu, packaged as `marops export-fmu` packages it) and
// imported back as "type": "fmu" in the same scenario, in process: every real, integer and boolean variable is
// bit-identical to the native component's after every step; and again after both components restore a state saved
// before a few more steps (the FMU's state through fmi2GetFMUstate and fmi2SerializeFMUstate).
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "../common/temp_dir_test.hpp"
#include "marops/config/scenario.hpp"
#include "marops/fmi_export/export_plan.hpp"
#include "marops/fmi_export/fmu_archive.hpp"
#include "marops/models/register.hpp"

namespace {

namespace fs = std::filesystem;
using namespace marops;

class FmuRoundTrip : public test_support::TempDirTest {
 protected:
  FmuRoundTrip() : TempDirTest("fmu_round_trip") {}
  void SetUp() override {
    TempDirTest::SetUp();
    setenv("XDG_CACHE_HOME", (dir_ / "cache").c_str(), 1);
  }

  // The scenario of one instance "m" of `type` (or of the FMU file, when fmu is given), stepped `steps` times.
  std::string scenario(const std::string& type, const std::string& parameters, const std::string& fmu = {}) {
    const std::string component = fmu.empty() ? R"("type": ")" + type + R"(")"
                                              : R"("type": "fmu", "fmu": ")" + fmu + R"(")";
    return R"({"name": "rt", "base_step_s": 0.01, "duration_s": 1, "seed": 7, "tolerance": 1e-7,
               "components": [{"name": "m", )" + component + R"(, "step_s": 0.02, "parameters": )" + parameters +
           "}]}";
  }

  // Exports instance m of the native scenario into dir_/<type>.fmu; returns the file's name.
  std::string export_fmu(const Scenario& native) {
    const System& system = native.execution->system();
    const std::size_t index = system.instance_index("m");
    fmi_export::Experiment experiment;
    experiment.start_time_s = 0.0;
    experiment.step_size_s = to_seconds(native.base_step * system.step_multiple(index));
    experiment.tolerance = native.tolerance;
    experiment.seed = native.seed;
    const fmi_export::ExportPlan plan = fmi_export::plan_export(system.component(index), experiment);
    const std::string name = plan.model.model_identifier + ".fmu";
    fmi_export::write_fmu_archive((dir_ / name).string(),
                                  {{"modelDescription.xml", plan.model_description, {}},
                                   {"binaries/linux64/" + plan.model.model_identifier + ".so", {}, MAROPS_FMU_MODULE},
                                   {"resources/marops_component.json", fmi_export::spec_json(plan.spec), {}}});
    return name;
  }

  // Runs both and compares every non-string variable of m bit for bit after each step. Returns how many real
  // variables of the native component changed during the run (the comparison is not of constants).
  int expect_identical(const std::string& type, const std::string& parameters, int steps = 50) {
    SCOPED_TRACE(type);
    Scenario native = load_scenario(write("native.json", scenario(type, parameters)), models::builtin_registry());
    const std::string fmu = export_fmu(native);
    Scenario imported =
        load_scenario(write("imported.json", scenario(type, parameters, fmu)), models::builtin_registry());
    initialize_scenario(native);
    initialize_scenario(imported);
    compare(native, imported, "after initialization");
    const std::vector<double> first = reals(native);
    for (int i = 0; i < steps; ++i) {
      native.execution->step();
      imported.execution->step();
      compare(native, imported, "after step " + std::to_string(i + 1));
      if (::testing::Test::HasFailure()) return 0;
    }
    const std::vector<double> last = reals(native);
    int changed = 0;
    for (std::size_t i = 0; i < first.size(); ++i) changed += std::memcmp(&first[i], &last[i], sizeof(double)) != 0;
    Component& n = native.execution->system().component(0);
    Component& f = imported.execution->system().component(0);
    const ComponentState saved_native = n.save_state();
    const ComponentState saved_fmu = f.save_state();
    for (int i = 0; i < 5; ++i) {
      native.execution->step();
      imported.execution->step();
    }
    n.restore_state(saved_native);
    f.restore_state(saved_fmu);
    compare(native, imported, "after the restore");
    return changed;
  }

  static std::vector<double> reals(const Scenario& s) {
    const Component& c = s.execution->system().component(0);
    std::vector<double> values;
    for (const VariableDescription& v : c.description().variables) {
      if (v.type != VariableType::real) continue;
      values.push_back(0.0);
      c.get_real(&v.reference, 1, &values.back());
    }
    return values;
  }

  static void compare(const Scenario& a, const Scenario& b, const std::string& when) {
    const Component& n = a.execution->system().component(0);
    const Component& f = b.execution->system().component(0);
    for (const VariableDescription& v : n.description().variables) {
      const VariableDescription* w = f.description().find(v.name);
      ASSERT_NE(w, nullptr) << v.name;
      if (v.type == VariableType::real) {
        double x = 0, y = 0;
        n.get_real(&v.reference, 1, &x);
        f.get_real(&w->reference, 1, &y);
        EXPECT_EQ(std::memcmp(&x, &y, sizeof x), 0) << v.name << " " << when << ": " << x << " != " << y;
      } else if (v.type == VariableType::integer) {
        std::int64_t x = 0, y = 0;
        n.get_integer(&v.reference, 1, &x);
        f.get_integer(&w->reference, 1, &y);
        EXPECT_EQ(x, y) << v.name << " " << when;
      } else if (v.type == VariableType::boolean) {
        bool x = false, y = false;
        n.get_boolean(&v.reference, 1, &x);
        f.get_boolean(&w->reference, 1, &y);
        EXPECT_EQ(x, y) << v.name << " " << when;
      }
    }
  }
};

TEST_F(FmuRoundTrip, MassSpringDamperIsBitIdentical) {
  const int changed =
      expect_identical("MassSpringDamper", R"({"m": 2.5, "k": 3.0, "c": 0.4, "x0": 0.3, "v0": -0.1, "force": 1.5})");
  EXPECT_EQ(changed, 3);  // x, v, a
}

TEST_F(FmuRoundTrip, SignalGeneratorIsBitIdentical) { expect_identical("SignalGenerator", "{}"); }

// Every registry type that runs alone with its default parameters (a type that needs a data file or refuses its
// defaults is left out, named in the test's output).
TEST_F(FmuRoundTrip, EveryTypeThatRunsAloneIsBitIdentical) {
  std::vector<std::string> compared, left_out;
  for (const std::string& type : models::builtin_registry().types()) {
    try {
      Scenario alone = load_scenario(write("alone.json", scenario(type, "{}")), models::builtin_registry());
      initialize_scenario(alone);
      alone.execution->step();
    } catch (const std::exception& e) {
      left_out.push_back(type + " (" + std::string(e.what()).substr(0, 80) + ")");
      continue;
    }
    const int changed = expect_identical(type, "{}", 20);
    compared.push_back(type + "(" + std::to_string(changed) + " changed)");
  }
  std::string names;
  for (const auto& t : compared) names += " " + t;
  std::cout << "compared " << compared.size() << ":" << names << "\n";
  for (const auto& t : left_out) std::cout << "left out: " << t << "\n";
  EXPECT_GE(compared.size(), 2u);
}

}  // namespace
