#include "marops/config/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "marops/core/error.hpp"
#include "marops/models/register.hpp"
#include "scenario_fixture.hpp"

namespace marops {

namespace fs = std::filesystem;

namespace {

const std::string msd_path = std::string(MAROPS_SOURCE_DIR) + "/scenarios/examples/mass_spring_damper.json";

class ScenarioFiles : public test_support::ScenarioFixture {
 protected:
  ScenarioFiles() : ScenarioFixture("scenario_test") {}
  void SetUp() override {
    TempDirTest::SetUp();
    fs::create_directories(dir_ / "params");
  }
};

const char* minimal = R"({
  "name": "t", "base_step_s": 0.01, "duration_s": 1,
  "components": [ { "name": "msd", "type": "MassSpringDamper", "parameters": { "m": 2.0 } } ]
})";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

TEST_F(ScenarioFiles, LoadsAndAppliesParameters) {
  Scenario s = load_scenario(write("ok.json", minimal), models::builtin_registry());
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.base_step, 10'000'000);
  EXPECT_EQ(s.duration, ns_per_second);
  const VariableHandle m = s.execution->system().resolve("msd.m");
  EXPECT_EQ(s.execution->get_real(m), 2.0);
  EXPECT_EQ(s.resolved["components"][0]["parameters"]["m"], 2.0);
}

TEST_F(ScenarioFiles, WrongTypeNamesFileAndPath) {
  const std::string p = write("bad.json", replace(minimal, "\"m\": 2.0", "\"m\": \"heavy\""));
  EXPECT_EQ(error_of(p), p + ": /components/0/parameters/m: expected a number, got string \"heavy\"");
}

TEST_F(ScenarioFiles, MissingKeyNamesPath) {
  const std::string p = write("bad.json", replace(minimal, "\"base_step_s\": 0.01,", ""));
  EXPECT_EQ(error_of(p), p + ": /: missing required key \"base_step_s\"");
}

TEST_F(ScenarioFiles, UnknownKeySuggestsTheRightOne) {
  const std::string p = write("bad.json", replace(minimal, "\"duration_s\"", "\"duraton_s\""));
  EXPECT_EQ(error_of(p), p + ": /duraton_s: unknown key \"duraton_s\" (did you mean: duration_s?)");
}

TEST_F(ScenarioFiles, UnknownTypeAndVariableSuggest) {
  const std::string p = write("bad.json", replace(minimal, "MassSpringDamper", "MassSpringDampr"));
  EXPECT_EQ(error_of(p), p + ": /components/0/type: unknown component type 'MassSpringDampr' (did you mean: MassSpringDamper?)");
  const std::string q = write("bad2.json", replace(minimal, "\"m\": 2.0", "\"mass\": 2.0"));
  EXPECT_EQ(error_of(q), q + ": /components/0/parameters/mass: 'msd' (MassSpringDamper) has no variable 'mass' (did you mean: m?)");
}

TEST_F(ScenarioFiles, OutputsCannotBeSet) {
  const std::string p = write("bad.json", replace(minimal, "\"m\": 2.0", "\"x\": 2.0"));
  EXPECT_EQ(error_of(p), p + ": /components/0/parameters/x: 'msd.x' is output; only parameters and inputs can be set");
}

TEST_F(ScenarioFiles, InvalidJsonGivesLineAndColumn) {
  const std::string p = write("bad.json", "{\n  \"name\": \"t\",\n  oops\n}");
  const std::string m = error_of(p);
  EXPECT_EQ(m.rfind(p + ":3:3: invalid JSON", 0), 0u) << m;
}

TEST_F(ScenarioFiles, MissingFileIsAnIoError) {
  try {
    load_scenario((dir_ / "nope.json").string(), models::builtin_registry());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::io);
  }
}

TEST_F(ScenarioFiles, ParameterSetIsMergedAndOverridden) {
  write("params/spring.json", R"({ "description": "a spring", "parameters": { "m": 3.0, "k": 9.0 } })");
  const std::string p = write("set.json", replace(minimal, "\"parameters\": { \"m\": 2.0 }",
                                                  "\"parameter_set\": \"params/spring.json\", \"parameters\": { \"m\": 5.0 }"));
  Scenario s = load_scenario(p, models::builtin_registry());
  EXPECT_EQ(s.execution->get_real(s.execution->system().resolve("msd.m")), 5.0);
  EXPECT_EQ(s.execution->get_real(s.execution->system().resolve("msd.k")), 9.0);
  EXPECT_EQ(s.resolved["components"][0]["parameters"]["k"], 9.0);
  EXPECT_EQ(s.resolved["components"][0]["parameter_set_resolved_from"], "params/spring.json");
}

TEST_F(ScenarioFiles, ErrorInsideParameterSetNamesThatFile) {
  const std::string set = write("params/spring.json", R"({ "parameters": { "k": true } })");
  const std::string p = write("set.json", replace(minimal, "\"parameters\": { \"m\": 2.0 }", "\"parameter_set\": \"params/spring.json\""));
  EXPECT_EQ(error_of(p), (dir_ / "params/spring.json").string() + ": /parameters/k: expected a number, got boolean true");
}

TEST_F(ScenarioFiles, StepMustBeAMultipleOfTheBaseStep) {
  const std::string p = write("bad.json", replace(minimal, "\"type\": \"MassSpringDamper\"", "\"type\": \"MassSpringDamper\", \"step_s\": 0.015"));
  EXPECT_EQ(error_of(p), p + ": /components/0/step_s: step 0.015000 s is not an integer multiple of the base step 0.010000 s");
}

TEST_F(ScenarioFiles, CountsAreBoundedBeforeTheyNarrow) {
  // A step of more than 2^31 - 1 base steps, a decimation or an integrator step count beyond 10^9 would wrap in the
  // int/long the core keeps them in; each is refused at its path.
  const auto error_with = [&](const std::string& from, const std::string& to) {
    const std::string p = write("bad.json", replace(minimal, from, to));
    const std::string m = error_of(p);
    return m.rfind(p + ": ", 0) == 0 ? m.substr(p.size() + 2) : m;
  };
  EXPECT_EQ(error_with("\"base_step_s\": 0.01, \"duration_s\": 1", "\"base_step_s\": 1e-9, \"duration_s\": 1e-6")
                .rfind("no error", 0), 0u);
  EXPECT_EQ(error_with("\"base_step_s\": 0.01, \"duration_s\": 1,\n  \"components\": [ { \"name\": \"msd\", \"type\": \"MassSpringDamper\"",
                       "\"base_step_s\": 1e-9, \"duration_s\": 1,\n  \"components\": [ { \"name\": \"msd\", \"type\": \"MassSpringDamper\", \"step_s\": 3"),
            "/components/0/step_s: step 3.000000 s: expected a positive multiple of the base step 0.000000 s of at most 2^31 - 1 base steps");
  EXPECT_EQ(error_with("\"duration_s\": 1,", "\"duration_s\": 1, \"recording\": {\"decimation\": 2000000000},"),
            "/recording/decimation: expected an integer from 1 to 10^9, got number 2000000000");
  EXPECT_EQ(error_with("\"parameters\": { \"m\": 2.0 }", "\"parameters\": { \"m\": 2.0 }, \"integrator\": {\"max_steps\": 0}"),
            "/components/0/integrator/max_steps: expected an integer from 1 to 10^9, got number 0");
}

TEST_F(ScenarioFiles, OverridesApplyBeforeInitialization) {
  ScenarioOverrides o;
  o.duration_s = 3.0;
  o.seed = 99;
  o.sets = {{"msd.k", "16"}, {"msd.x0", "0.5"}};
  Scenario s = load_scenario(write("ok.json", minimal), models::builtin_registry(), o);
  EXPECT_EQ(s.duration, 3 * ns_per_second);
  EXPECT_EQ(s.seed, 99u);
  EXPECT_EQ(s.resolved["components"][0]["parameters"]["k"], 16.0);
  EXPECT_EQ(s.execution->get_real(s.execution->system().resolve("msd.x0")), 0.5);
  ScenarioOverrides bad;
  bad.sets = {{"msd.k", "stiff"}};
  EXPECT_EQ(error_of(write("ok2.json", minimal), bad), "msd.k: expected a finite number, got 'stiff'");
  bad.sets = {{"msd.v", "1"}};
  EXPECT_EQ(error_of(write("ok3.json", minimal), bad), "msd.v: the variable is output; only parameters and inputs can be set");
  // The caller names where a value came from; the loader puts it in front of the message.
  bad.sets = {{"msd.k", "stiff", "sweep.json: /set/msd.k"}};
  EXPECT_EQ(error_of(write("ok4.json", minimal), bad), "sweep.json: /set/msd.k: expected a finite number, got 'stiff'");
}

TEST_F(ScenarioFiles, ExtendsMergesComponentsAndAppendsEvents) {
  write("params/spring.json", R"({ "parameters": { "k": 9.0 } })");
  write("base.json", R"({ "name": "base", "base_step_s": 0.01, "duration_s": 1,
    "components": [ { "name": "msd", "type": "MassSpringDamper", "parameter_set": "params/spring.json",
                      "parameters": { "m": 2.0, "c": 0.1 } } ],
    "events": [ { "time_s": 0.5, "set": "msd.force", "value": 1.0 } ] })");
  fs::create_directories(dir_ / "variants");
  const std::string p = write("variants/heavy.json", R"({ "extends": "../base.json", "name": "heavy", "duration_s": 2,
    "components": [ { "name": "msd", "parameters": { "m": 8.0 } },
                    { "name": "gen", "type": "SignalGenerator" } ],
    "events": [ { "time_s": 1.0, "set": "msd.force", "value": 0.0 } ] })");
  Scenario s = load_scenario(p, models::builtin_registry());
  EXPECT_EQ(s.name, "heavy");
  EXPECT_EQ(s.duration, 2 * ns_per_second);
  const System& sys = s.execution->system();
  EXPECT_EQ(sys.size(), 2u);
  EXPECT_EQ(s.execution->get_real(sys.resolve("msd.m")), 8.0);  // overridden
  EXPECT_EQ(s.execution->get_real(sys.resolve("msd.c")), 0.1);  // kept from the base
  EXPECT_EQ(s.execution->get_real(sys.resolve("msd.k")), 9.0);  // the base's parameter set, path rewritten
  EXPECT_EQ(s.resolved["events"].size(), 2u);
  EXPECT_FALSE(s.resolved.contains("extends"));
}

TEST_F(ScenarioFiles, ExtendsCycleIsAnError) {
  const std::string a = write("a.json", R"({ "extends": "b.json", "name": "a" })");
  write("b.json", R"({ "extends": "a.json", "name": "b" })");
  const std::string m = error_of(a);
  EXPECT_NE(m.find("/extends: 'extends' forms a cycle"), std::string::npos) << m;
}

TEST(Scenario, ExampleMatchesClosedForm) {
  // scenarios/examples/mass_spring_damper.json: m = 1, k = 4, c = 0.4, x0 = 1, tolerance 1e-10.
  Scenario s = load_scenario(msd_path, models::builtin_registry());
  auto last = std::make_shared<LastValueObserver>(std::vector<std::string>{"msd.x"});
  s.execution->add_observer(last);
  s.execution->initialize();
  double max_error = 0;
  const double wn = 2.0, zeta = 0.1, wd = wn * std::sqrt(1 - zeta * zeta);
  while (s.execution->time() < s.duration) {
    s.execution->step();
    const double t = to_seconds(s.execution->time());
    const double exact = std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t));
    max_error = std::max(max_error, std::fabs(last->value("msd.x") - exact));
  }
  EXPECT_LT(max_error, 1e-6);
}

TEST(Scenario, DeterministicCsvBytes) {
  auto run = [](const std::string& csv) {
    Scenario s = load_scenario(msd_path, models::builtin_registry());
    s.execution->add_observer(std::make_shared<CsvRecorder>(csv, std::vector<std::string>{"*"}, 1));
    s.execution->initialize();
    s.execution->run_until(s.duration);
    s.execution->terminate();
    std::ifstream in(csv, std::ios::binary);
    std::stringstream b;
    b << in.rdbuf();
    return b.str();
  };
  const auto dir = fs::temp_directory_path();
  const std::string a = run((dir / "marops_det_a.csv").string());
  const std::string b = run((dir / "marops_det_b.csv").string());
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
}

// A document nested 10^5 deep (it once crashed the CLI in the recursive copy of `extends` resolution) is refused at
// parsing, naming the file and the path, before any value is built; so is one in a file it extends.
TEST_F(ScenarioFiles, DeeplyNestedJsonIsRefusedNamingFileAndPath) {
  const std::size_t deep = 100000;
  const std::string nested = std::string(deep, '[') + std::string(deep, ']');
  const std::string p = write("deep.json", R"({ "name": "deep", "components": )" + nested + "}");
  const std::string m = error_of(p);
  EXPECT_NE(m.find("deep.json: /components/0/0/0"), std::string::npos) << m.substr(0, 300);
  EXPECT_NE(m.find("nested deeper than 128 levels"), std::string::npos) << m.substr(0, 300);
  EXPECT_LT(m.size(), 400u);
  write("deep_base.json", R"({ "name": "b", "x": )" + nested + "}");
  const std::string child = write("child.json", R"({ "extends": "deep_base.json", "name": "c" })");
  const std::string m2 = error_of(child);
  EXPECT_NE(m2.find("deep_base.json: /x/0/0"), std::string::npos) << m2.substr(0, 300);
  std::string objects;
  for (std::size_t i = 0; i < deep; ++i) objects += R"({"a":)";
  objects += "1" + std::string(deep, '}');
  const std::string m3 = error_of(write("deep_objects.json", objects));
  EXPECT_NE(m3.find("deep_objects.json: /a/a/a"), std::string::npos) << m3.substr(0, 300);
}

// load_scenario_text reads nothing for the main document: its name only anchors relative paths and leads messages.
TEST(ScenarioText, LoadsFromTextUnderAVirtualName) {
  const std::string file = std::string(MAROPS_SOURCE_DIR) + "/scenarios/not_a_file.json";
  ASSERT_FALSE(fs::exists(file));
  Scenario s = load_scenario_text(minimal, file, models::builtin_registry());
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.file, file);
  try {
    load_scenario_text("{\"name\":", file, models::builtin_registry());
    FAIL() << "a truncated document was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::config);
    EXPECT_NE(std::string(e.what()).find(file + ":1:9: invalid JSON"), std::string::npos) << e.what();
  }
}

// Found by the scenario fuzzer (tests/fuzz): any scenario with "extends" read freed memory (the component created to
// learn which parameters name files died before its variables were read). Fails under AddressSanitizer without the fix.
TEST(ScenarioText, FuzzExtendsReadsComponentDeclarationsSafely) {
  const std::string file = std::string(MAROPS_SOURCE_DIR) + "/scenarios/fuzz.json";
  Scenario s = load_scenario_text(
      R"({"name":"x","base_step_s":0.01,"duration_s":1,"extends":"gunnerus_dp.json","components":[]})", file,
      models::builtin_registry());
  EXPECT_EQ(s.name, "x");
  EXPECT_GT(s.execution->system().size(), 0u);  // the base's components
}

}  // namespace

}  // namespace marops
