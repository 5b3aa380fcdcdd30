// `marops export-ssp`: scenarios written as SSP and run back with `marops run X.ssp` give byte-identical results.csv:
// gunnerus_dp without the sections SSP cannot carry (and the refusal naming them), a mix of an FMU and native
// components with transformed connections and an own step (.ssp and .ssd), and --fmus (every native instance exported
// as an FMU).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace marops::cli_test;  // cli_support.hpp

// The Reference FMUs: MAROPS_FMU_DIR, else ../shared/fmus beside the source tree; empty when absent.
std::string reference_fmu(const std::string& name) {
  const char* env = std::getenv("MAROPS_FMU_DIR");
  const fs::path file = fs::path(env && *env ? env : source("../shared/fmus")) / "reference-fmi2" / name;
  return fs::exists(file) ? file.string() : std::string();
}

// results.csv of `marops run SCENARIO ARGS --out DIR`.
std::string results_of(const std::string& scenario, const fs::path& dir, const std::string& args = {}) {
  const Result r = run("run " + scenario + " " + args + " --quiet --out " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << scenario << ": " << r.output;
  return read_text(dir / "results.csv");
}

class CliExportSsp : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = temp_dir("export_ssp");
    fs::create_directories(dir_);
    ::setenv("XDG_CACHE_HOME", (dir_ / "cache").string().c_str(), 1);  // where `marops run` unpacks the .ssp
  }
  void TearDown() override {
    ::unsetenv("XDG_CACHE_HOME");
    fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(CliExportSsp, GunnerusDpRoundTripsBitForBitWithoutItsScene) {
  // The scenario refuses: its scene (the hull the panel draws, a file) has no SSP form; its events, operator inputs,
  // environment, alarms and recording go into marops's annotation.
  const std::string scenario = source("scenarios/gunnerus_dp.json");
  const Result refused = run("export-ssp " + scenario + " --out " + (dir_ / "refused.ssp").string());
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_TRUE(contains(refused.output, "cannot carry the scenario's scene; leave them out with --drop scene")) << refused.output;
  EXPECT_FALSE(fs::exists(dir_ / "refused.ssp"));

  // The same scenario without it, beside the parameter sets and data it names.
  nlohmann::json doc = nlohmann::json::parse(read_text(scenario));
  doc.erase("scene");
  const fs::path folder = dir_ / "scenarios";
  fs::create_directories(folder);
  fs::create_directory_symlink(source("scenarios/parameters"), folder / "parameters");
  fs::create_directory_symlink(source("scenarios/data"), folder / "data");
  write_text(folder / "dp.json", doc.dump(2));

  const std::string ssp = (dir_ / "dp.ssp").string();
  const Result e = run("export-ssp " + scenario + " --drop scene --out " + ssp);
  ASSERT_EQ(e.exit_code, 0) << e.output;
  EXPECT_TRUE(contains(e.output, "wrote " + ssp + ": 12 components, 79 connections")) << e.output;
  // Its recording (decimation 10) through the events that switch DP on at 50 s, and every variable.
  const std::string through_events = results_of((folder / "dp.json").string(), dir_ / "json52", "--duration 52");
  EXPECT_GT(through_events.size(), 100000u);
  EXPECT_EQ(results_of(ssp, dir_ / "ssp52", "--duration 52"), through_events);
  // Shorter runs of every variable (the events at 50 s left out: an event after the end is refused).
  nlohmann::json no_events = doc;
  no_events.erase("events");
  write_text(folder / "dp_no_events.json", no_events.dump(2));
  const std::string ssp_no_events = (dir_ / "dp_no_events.ssp").string();
  ASSERT_EQ(run("export-ssp " + scenario + " --drop scene,events --out " + ssp_no_events).exit_code, 0);
  const std::string expected = results_of((folder / "dp_no_events.json").string(), dir_ / "json", "--duration 2");
  EXPECT_GT(expected.size(), 4000u);
  EXPECT_EQ(results_of(ssp_no_events, dir_ / "ssp", "--duration 2"), expected);
  const std::string all = results_of((folder / "dp_no_events.json").string(), dir_ / "json_all", "--duration 2 --record '*'");
  EXPECT_GT(all.size(), 50000u);
  EXPECT_EQ(results_of(ssp_no_events, dir_ / "ssp_all", "--duration 2 --record '*'"), all);
  // The carried sections read back as the scenario has them (what serve offers the operator, the alarms).
  const Result inspect = run("inspect " + ssp + " --json");
  ASSERT_EQ(inspect.exit_code, 0) << inspect.output;
  EXPECT_TRUE(contains(inspect.output, "roll_limit")) << inspect.output.substr(0, 500);

  // The .ssd form: the drives' rad/s -> rpm factor as the transformation, the units declared, the database copied.
  const std::string ssd = (dir_ / "ssd" / "dp.ssd").string();
  ASSERT_EQ(run("export-ssp " + (folder / "dp_no_events.json").string() + " --out " + ssd).exit_code, 0);
  const std::string text = read_text(ssd);
  EXPECT_TRUE(contains(text, R"(endConnector="input_act_revs" suppressUnitConversion="true">)")) << text.substr(0, 2000);
  EXPECT_TRUE(contains(text, R"(<ssc:LinearTransformation factor="9.5492965855137211" offset="0" />)"));
  EXPECT_TRUE(contains(text, R"(<ssc:BaseUnit s="-1" rad="1" factor="0.10471975511965977" />)"));
  EXPECT_TRUE(contains(text, R"(baseStep="0.01" seed="2019")"));
  EXPECT_TRUE(fs::exists(dir_ / "ssd" / "resources" / "gunnerus_hydro.txt"));
  EXPECT_TRUE(contains(read_text(dir_ / "ssd" / "resources" / "vesselModel.ssv"), R"(value="resources/gunnerus_hydro.txt")"));
  EXPECT_EQ(results_of(ssd, dir_ / "ssd_run", "--duration 2"), expected);
}

TEST_F(CliExportSsp, AnFmuAndNativeComponentsWithTransformedConnectionsRoundTrip) {
  const std::string fmu = reference_fmu("Feedthrough.fmu");
  if (fmu.empty()) GTEST_SKIP() << "the Reference FMUs are not there: put the shared test files next to the source tree or set MAROPS_FMU_DIR";
  const nlohmann::json doc = {
      {"name", "mix"}, {"base_step_s", 0.001}, {"duration_s", 1.5}, {"seed", 7},
      {"components",
       {{{"name", "push"}, {"type", "SignalGenerator"}, {"parameters", {{"kind", 1}, {"amplitude", 2.0}, {"start_time", 0.25}}}},
        {{"name", "ft"}, {"type", "fmu"}, {"fmu", fmu}, {"step_s", 0.002},
         {"parameters", {{"Float64_fixed_parameter", 1.5}, {"Int32_input", -7}, {"Boolean_input", true}, {"String_input", "ahoy"}}}},
        {{"name", "msd"}, {"type", "MassSpringDamper"}, {"parameters", {{"k", 4.0}, {"c", 0.3}, {"x0", 0.1}}}}}},
      {"connections",
       {{{"from", "push.y"}, {"to", "ft.Float64_continuous_input"}, {"factor", 2.0}, {"offset", 1.0}},
        {{"from", "ft.Float64_continuous_output"}, {"to", "msd.force"}, {"factor", 0.1}, {"offset", -0.3}}}}};
  write_text(dir_ / "mix.json", doc.dump(2));
  const std::string expected = results_of((dir_ / "mix.json").string(), dir_ / "json");
  EXPECT_GT(expected.size(), 10000u);
  for (const std::string out : {"mix.ssp", "folder/mix.ssd"}) {
    const Result e = run("export-ssp " + (dir_ / "mix.json").string() + " --out " + (dir_ / out).string());
    ASSERT_EQ(e.exit_code, 0) << e.output;
    EXPECT_TRUE(contains(e.output, "3 components, 2 connections, 10 parameter values")) << e.output;
    EXPECT_EQ(results_of((dir_ / out).string(), dir_ / ("run_" + fs::path(out).extension().string().substr(1))), expected) << out;
  }
  EXPECT_TRUE(fs::exists(dir_ / "folder" / "resources" / "Feedthrough.fmu"));
  const std::string ssd = read_text(dir_ / "folder" / "mix.ssd");
  EXPECT_TRUE(contains(ssd, R"(<ssd:Component name="ft" type="application/x-fmu-sharedlibrary" source="resources/Feedthrough.fmu">)")) << ssd;
  EXPECT_TRUE(contains(ssd, R"(<marops:Component xmlns:marops="https://marops.org/ssp/component" stepSize="0.002" />)")) << ssd;
}

TEST_F(CliExportSsp, FmusExportsEveryNativeInstanceAndRunsTheSame) {
  nlohmann::json doc = nlohmann::json::parse(read_text(source("tests/config/data/ssp/msd.json")));
  doc["duration_s"] = 2.0;
  doc["connections"][0]["factor"] = 0.75;
  doc["connections"][0]["offset"] = 0.125;
  write_text(dir_ / "msd.json", doc.dump(2));
  const std::string ssp = (dir_ / "msd_fmus.ssp").string();
  const Result e = run("export-ssp " + (dir_ / "msd.json").string() + " --fmus --out " + ssp);
  ASSERT_EQ(e.exit_code, 0) << e.output;
  EXPECT_TRUE(contains(e.output, "2 components (2 native instances exported as FMUs), 1 connection")) << e.output;
  const std::string expected = results_of((dir_ / "msd.json").string(), dir_ / "json");
  EXPECT_GT(expected.size(), 10000u);
  EXPECT_EQ(results_of(ssp, dir_ / "ssp"), expected);
  // The instances are FMUs in the package: `marops inspect` says so.
  const Result i = run("inspect " + ssp);
  EXPECT_TRUE(contains(i.output, "fmu")) << i.output;
}

TEST_F(CliExportSsp, ErrorsAndHelp) {
  const Result h = run("export-ssp --help");
  EXPECT_EQ(h.exit_code, 0);
  for (const char* part : {"--fmus", "--drop", ".ssd", "resources/"}) EXPECT_TRUE(contains(h.output, part)) << part << ": " << h.output;
  const Result missing = run("export-ssp " + (dir_ / "none.json").string() + " --out " + (dir_ / "x.ssp").string());
  EXPECT_EQ(missing.exit_code, 3) << missing.output;
  const Result bad = run("export-ssp " + source("tests/config/data/ssp/msd.json") + " --out " + (dir_ / "x.zip").string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_TRUE(contains(bad.output, "x.zip: expected a file name ending in .ssp")) << bad.output;
  // Refused before any FMU is exported.
  const Result fmus = run("export-ssp " + source("tests/config/data/ssp/msd.json") + " --fmus --out " + (dir_ / "y.zip").string());
  EXPECT_EQ(fmus.exit_code, 2) << fmus.output;
  EXPECT_TRUE(contains(fmus.output, "y.zip: expected a file name ending in .ssp")) << fmus.output;
  const Result drop = run("export-ssp " + source("tests/config/data/ssp/msd.json") + " --drop notes --out " + (dir_ / "x.ssp").string());
  EXPECT_EQ(drop.exit_code, 2) << drop.output;
  EXPECT_TRUE(contains(drop.output, "--drop notes: not a section that can be left out")) << drop.output;
  const Result ssd = run("export-ssp " + source("tests/config/data/ssp/msd.ssd") + " --out " + (dir_ / "x.ssp").string());
  EXPECT_EQ(ssd.exit_code, 2) << ssd.output;
  EXPECT_TRUE(contains(ssd.output, "this is a system structure already")) << ssd.output;
}

}  // namespace
