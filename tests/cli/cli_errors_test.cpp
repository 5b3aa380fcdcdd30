// The command line refuses bad configuration before it runs: every refusal exits 2 and names the file (or the option),
// the JSON path, the value and what was expected. A failed sweep case is reported next to the others.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace marops::cli_test;  // cli_support.hpp

// A one-component scenario: a mass-spring-damper with the given parameters and events, 1 s at 10 ms.
std::string msd_scenario(const std::string& parameters, const std::string& events = "[]") {
  return R"({"name": "t", "base_step_s": 0.01, "duration_s": 1,
    "components": [{"name": "msd", "type": "MassSpringDamper", "parameters": {)" + parameters + R"(}}],
    "events": )" + events + "}";
}

const std::string msd_example = source("scenarios/examples/mass_spring_damper.json");

}  // namespace

TEST(CliErrors, ParameterRefusedAtInitializationNamesWhereItWasSet) {
  const fs::path dir = temp_dir("init_error");
  const fs::path file = dir / "heavy.json";
  write_text(file, msd_scenario(R"("k": 4, "m": -1)"));
  const Result r = run("run " + file.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, file.string() + ": /components/0/parameters/m: msd (MassSpringDamper): parameter 'm' " +
                                     "must be >= 1e-12 kg, got -1"))
      << r.output;
  // Nothing ran, so nothing is claimed to be kept.
  EXPECT_FALSE(contains(r.output, "results up to the failure")) << r.output;
  EXPECT_FALSE(contains(r.output, "run stopped early")) << r.output;

  // The same value from --set names the option; from a parameter set, the set's file and path.
  const Result set = run("run " + msd_example + " --set msd.m=-2 --out " + (dir / "out").string());
  EXPECT_EQ(set.exit_code, 2) << set.output;
  EXPECT_TRUE(contains(set.output, "--set msd.m: msd (MassSpringDamper): parameter 'm' must be >= 1e-12 kg, got -2"))
      << set.output;
  write_text(dir / "params" / "negative.json", R"({"parameters": {"c": -3}})");
  const fs::path with_set = dir / "with_set.json";
  write_text(with_set, R"({"name": "t", "base_step_s": 0.01, "duration_s": 1,
    "components": [{"name": "msd", "type": "MassSpringDamper", "parameter_set": "params/negative.json"}]})");
  const Result from_set = run("run " + with_set.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(from_set.exit_code, 2) << from_set.output;
  EXPECT_TRUE(contains(from_set.output, (dir / "params" / "negative.json").string() + ": /parameters/c: msd "))
      << from_set.output;
  fs::remove_all(dir);
}

TEST(CliErrors, DurationsOutOfRangeAreRefusedNamingTheField) {
  const fs::path out = temp_dir("durations");
  const std::string expected = "expected a positive number of seconds up to 9200000000, got '";
  for (const std::string bad : {"1e10", "nan", "-1", "0", "inf", "ten"}) {
    const Result r = run("run " + msd_example + " --duration " + bad + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_TRUE(contains(r.output, "--duration: " + expected + bad + "'")) << r.output;
  }
  const Result step = run("run " + msd_example + " --step nan --out " + out.string());
  EXPECT_EQ(step.exit_code, 2) << step.output;
  EXPECT_TRUE(contains(step.output, "--step: " + expected + "nan'")) << step.output;

  const fs::path dir = temp_dir("duration_file");
  const fs::path file = dir / "long.json";
  write_text(file, R"({"name": "t", "base_step_s": 0.01, "duration_s": 1e10,
    "components": [{"name": "msd", "type": "MassSpringDamper"}]})");
  const Result r = run("run " + file.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, file.string() + ": /duration_s: expected a number of seconds >= 0 up to 9200000000, " +
                                     "got number 10000000000.0"))
      << r.output;
  fs::remove_all(dir);
  fs::remove_all(out);
}

TEST(CliErrors, SeedsOutsideTheUnsignedRangeAreRefused) {
  const fs::path out = temp_dir("seeds");
  for (const std::string bad : {"-1", "18446744073709551616", "1.5", "x"}) {
    const Result r = run("run " + msd_example + " --duration 0.01 --seed " + bad + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_TRUE(contains(r.output, "--seed: expected an integer from 0 to 18446744073709551615, got '" + bad + "'"))
        << r.output;
  }
  const Result largest = run("run " + msd_example + " --duration 0.01 --quiet --seed 18446744073709551615 --out " + out.string());
  EXPECT_EQ(largest.exit_code, 0) << largest.output;
  EXPECT_TRUE(contains(read_text(out / "scenario.json"), "\"seed\": 18446744073709551615"));
  fs::remove_all(out);
}

TEST(CliErrors, PlotRefusesAnUnknownCausalityInVariablesJson) {
  // variables.json names each column's causality by the core's names (enum_names.hpp); a misspelt one is refused.
  const fs::path dir = temp_dir("plot_causality");
  write_text(dir / "results.csv", "time,v.x\n0,0\n1,2\n");
  write_text(dir / "variables.json", R"({"columns": [{"name": "v.x", "causality": "outptu", "unit": "m"}]})");
  const Result r = run("plot " + (dir / "results.csv").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, (dir / "variables.json").string() + ": /columns/0/causality")) << r.output;
  EXPECT_TRUE(contains(r.output, "expected one of parameter, input, output, local, got 'outptu'")) << r.output;
  fs::remove_all(dir);
}

TEST(CliErrors, EventAtOrAfterTheEndIsRefused) {
  const fs::path dir = temp_dir("late_event");
  const fs::path file = dir / "late.json";
  write_text(file, msd_scenario("", R"([{"time_s": 0.5, "set": "msd.force", "value": 1},
                                         {"time_s": 2, "set": "msd.force", "value": 0}])"));
  const Result r = run("run " + file.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, file.string() + ": /events/1/time_s: expected an event time before the end of the run " +
                                     "(1 s), got 2"))
      << r.output;
  // A longer run takes the event in; a shorter one refuses the first event too.
  EXPECT_EQ(run("run " + file.string() + " --quiet --duration 3 --out " + (dir / "out").string()).exit_code, 0);
  const Result shorter = run("run " + file.string() + " --duration 0.5 --out " + (dir / "out").string());
  EXPECT_EQ(shorter.exit_code, 2) << shorter.output;
  EXPECT_TRUE(contains(shorter.output, "/events/0/time_s: expected an event time before the end of the run (0.5 s), got 0.5"))
      << shorter.output;
  fs::remove_all(dir);
}

TEST(CliErrors, SweepWithAnEmptyStatisticsWindowIsAnError) {
  const fs::path dir = temp_dir("sweep_window");
  const fs::path file = dir / "sweep.json";
  write_text(file, R"({"scenario": ")" + msd_example + R"(", "duration_s": 2, "statistics_from_s": 2,
      "statistics": ["msd.x"], "factors": [{"name": "k", "set": ["msd.k"], "levels": {"4": 4, "9": 9}}]})");
  const Result r = run("sweep " + file.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, file.string() + ": /statistics_from_s: the statistics window is empty: expected a time " +
                                     "before the end of the run (2 s), got 2"))
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "sweep.csv"));
  fs::remove_all(dir);
}

TEST(CliErrors, FailedSweepCaseIsMarkedWhileTheOthersAreReported) {
  // The second level gives a negative mass, which the model refuses at initialization: that case fails, the first
  // and third are reported, the box plot shows all three. The file name carries XML's special characters.
  const fs::path dir = temp_dir("sweep_failed");
  const fs::path file = dir / "a&b <c>.json";
  write_text(file, R"({"scenario": ")" + msd_example + R"(", "duration_s": 1, "statistics": ["msd.x"],
      "factors": [{"name": "mass", "set": ["msd.m"], "levels": {"light": 1, "negative": -1, "heavy": 4}}]})");
  const Result r = run("sweep '" + file.string() + "' --jobs 1 --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "case 1 (mass=negative) failed: " + file.string() +
                                     ": /factors/0/set/0: msd (MassSpringDamper): parameter 'm' must be >= 1e-12 kg"))
      << r.output;
  const std::string csv = read_text(dir / "out" / "sweep.csv");
  std::istringstream lines(csv);
  std::string header, light, negative, heavy;
  std::getline(lines, header);
  std::getline(lines, light);
  std::getline(lines, negative);
  std::getline(lines, heavy);
  EXPECT_EQ(light.substr(0, 8), "0,light,") << csv;
  EXPECT_EQ(light.back(), ',') << "no error for a case that ran: " << light;
  EXPECT_EQ(negative.substr(0, 26), "1,negative,,,,,,,,\"failed:") << csv;
  EXPECT_EQ(heavy.substr(0, 8), "2,heavy,") << csv;
  const std::string svg = read_text(dir / "out" / "boxplot.svg");
  EXPECT_TRUE(contains(svg, ">failed: mass=negative</text>")) << svg;  // in its place, the group labelled below
  EXPECT_TRUE(contains(svg, "class='group-label'>negative</text>")) << svg;
  EXPECT_TRUE(contains(svg, ">a&amp;b &lt;c&gt;.json</text>")) << svg;
  EXPECT_FALSE(contains(svg, "a&b")) << svg;
  EXPECT_EQ(std::count(svg.begin(), svg.end(), '<') - std::count(svg.begin(), svg.end(), '>'), 0);
  const std::string html = read_text(dir / "out" / "report.html");
  EXPECT_TRUE(contains(html, "<title>marops sweep: a&amp;b &lt;c&gt;.json</title>")) << html;
  EXPECT_FALSE(contains(html, "a&b")) << html;
  fs::remove_all(dir);
}

TEST(CliErrors, AbsoluteExtendsFromARelativeCommandLinePath) {
  // gunnerus_dp.json names parameter sets relative to itself; extended by absolute path from a file given relative to
  // the working folder, they still resolve.
  const fs::path dir = temp_dir("extends_absolute");
  write_text(dir / "child.json", R"({"extends": ")" + source("scenarios/gunnerus_dp.json") +
                                     R"(", "name": "child", "duration_s": 51})");
  const Result r = run("run child.json --quiet --record vesselModel.cgShipMotion.angularDisplacement.roll --out out", dir);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "out" / "results.csv"));
  fs::remove_all(dir);
}

TEST(CliErrors, ExtendsRebasesFileParametersOfTheBase) {
  // The base sets rao_file relative to its own folder; a scenario in another folder extends it.
  const fs::path dir = temp_dir("extends_files");
  fs::create_directories(dir / "base");
  fs::copy_file(source("scenarios/data/gunnerus_force_rao.csv"), dir / "base" / "rao.csv");
  write_text(dir / "base" / "vessel.json", R"({"name": "base", "base_step_s": 0.01, "duration_s": 0.05,
    "components": [{"name": "vesselModel", "type": "VesselModel", "parameter_set": ")" +
                                               source("scenarios/parameters/gunnerus_vessel.json") + R"(",
                    "parameters": {"hydro_database": "", "rao_file": "rao.csv"}}]})");
  write_text(dir / "variant" / "calm.json", R"({"extends": "../base/vessel.json", "name": "calm"})");
  const Result r = run("run variant/calm.json --quiet --out out", dir);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(read_text(dir / "out" / "scenario.json"), "\"rao_file\": \"../base/rao.csv\""));
  fs::remove_all(dir);
}
