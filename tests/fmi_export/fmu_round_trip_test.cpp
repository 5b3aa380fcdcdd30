// A native component exported as an FMU (the module marops_fmu, packaged as `marops export-fmu` packages it) and
// imported back as "type": "fmu" in the same scenario, both in process and isolated in the host process
// (`"isolation": "process"`), the three run side by side from one export: every real, integer and boolean variable of
// each FMU is bit-identical to the native component's after every step; and again after all three restore a state
// saved before a few more steps (the FMU's state through fmi2GetFMUstate and fmi2SerializeFMUstate, isolated as bytes
// across the channel).
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "../common/temp_dir_test.hpp"
#include "marops/models/register.hpp"
#include "round_trip_support.hpp"

namespace {

using namespace marops;

class FmuRoundTrip : public test_support::TempDirTest {
 protected:
  FmuRoundTrip() : TempDirTest("fmu_round_trip") {}
  void SetUp() override {
    TempDirTest::SetUp();
    setenv("XDG_CACHE_HOME", (dir_ / "cache").c_str(), 1);
  }

  // The scenario of one instance "m" of `type`, or of the FMU file when fmu is given, imported as `isolation` says.
  std::string scenario(const std::string& type, const std::string& parameters, const std::string& fmu = {},
                       fmi::Isolation isolation = fmi::Isolation::in_process) {
    nlohmann::json component = fmu.empty() ? nlohmann::json{{"name", "m"}, {"type", type}}
                                           : round_trip::fmu_entry("m", fmu, isolation);
    component["step_s"] = 0.02;
    component["parameters"] = nlohmann::json::parse(parameters);
    const nlohmann::json document{{"name", "rt"},       {"base_step_s", 0.01}, {"duration_s", 1}, {"seed", 7},
                                  {"tolerance", 1e-7}, {"components", nlohmann::json::array({component})}};
    return document.dump();
  }

  // Exports m once and runs the native scenario and the FMU's, in process and isolated, side by side, comparing
  // every non-string variable of each FMU with the native component's, reals bit for bit, after each step. Returns
  // how many real variables of the native component changed during the run (the comparison is not of constants).
  int expect_identical(const std::string& type, const std::string& parameters, int steps = 50) {
    SCOPED_TRACE(type);
    Scenario native = load_scenario(write("native.json", scenario(type, parameters)), models::builtin_registry());
    round_trip::export_instance(native, "m", dir_.string(), (dir_ / (type + ".fmu")).string());
    std::vector<Scenario> imported;
    for (const fmi::Isolation isolation : round_trip::isolations) {
      const std::string file = std::string(fmi::to_string(isolation)) + ".json";
      imported.push_back(load_scenario(write(file, scenario(type, parameters, type + ".fmu", isolation)),
                                       models::builtin_registry()));
    }
    initialize_scenario(native);
    for (Scenario& s : imported) initialize_scenario(s);
    Component& n = native.execution->system().component(0);
    const auto compare = [&](const std::string& when) {
      for (std::size_t i = 0; i < imported.size(); ++i) {
        EXPECT_EQ(round_trip::difference(n, imported[i].execution->system().component(0)), "")
            << when << ", " << fmi::to_string(round_trip::isolations[i]);
      }
    };
    const auto step = [&] {
      native.execution->step();
      for (Scenario& s : imported) s.execution->step();
    };
    compare("after initialization");
    const std::vector<double> first = reals(n);
    for (int i = 0; i < steps; ++i) {
      step();
      compare("after step " + std::to_string(i + 1));
      if (::testing::Test::HasFailure()) return 0;
    }
    const std::vector<double> last = reals(n);
    int changed = 0;
    for (std::size_t i = 0; i < first.size(); ++i) changed += std::memcmp(&first[i], &last[i], sizeof(double)) != 0;
    const ComponentState saved_native = n.save_state();
    std::vector<ComponentState> saved;
    for (Scenario& s : imported) saved.push_back(s.execution->system().component(0).save_state());
    for (int i = 0; i < 5; ++i) step();
    n.restore_state(saved_native);
    for (std::size_t i = 0; i < imported.size(); ++i) {
      imported[i].execution->system().component(0).restore_state(saved[i]);
    }
    compare("after the restore");
    return changed;
  }

  static std::vector<double> reals(const Component& c) {
    std::vector<double> values;
    for (const VariableDescription& v : c.description().variables) {
      if (v.type != VariableType::real) continue;
      values.push_back(0.0);
      c.get_real(&v.reference, 1, &values.back());
    }
    return values;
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
