// `marops run` of SSP 1.0 system structures (.ssd): the results of the equivalent JSON scenario, a refusal at its
// file and line, and the help naming the formats.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace marops::cli_test;  // cli_support.hpp

TEST(CliSsp, RunOfAnSsdWritesTheResultsOfItsJsonEquivalent) {
  const fs::path dir = temp_dir("ssp");
  const Result a = run("run " + source("tests/config/data/ssp/msd.ssd") + " --out " + (dir / "ssd").string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  EXPECT_TRUE(contains(a.output, "run complete: mass_spring_damper")) << a.output;
  const Result b = run("run " + source("tests/config/data/ssp/msd.json") + " --out " + (dir / "json").string());
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const std::string csv = read_text(dir / "ssd" / "results.csv");
  EXPECT_GT(csv.size(), 10000u);
  EXPECT_EQ(csv, read_text(dir / "json" / "results.csv"));
  // --step overrides the annotation's base step.
  const Result c = run("run " + source("tests/config/data/ssp/msd.ssd") + " --step 0.01 --duration 1 --quiet --out " +
                       (dir / "step").string());
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_TRUE(contains(read_text(dir / "step" / "results.csv"), "\n0.01,")) << c.output;
  fs::remove_all(dir);
}

TEST(CliSsp, ABrokenSsdNamesFileAndLine) {
  const fs::path dir = temp_dir("ssp_broken");
  const fs::path bad = dir / "broken.ssd";
  write_text(bad, R"(<?xml version="1.0"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="b">
  <ssd:System name="root">
    <ssd:Elements>
      <ssd:Component name="msd" type="application/x-marops-component" source="marops:MassSpringDamper"/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="msd" startConnector="x" endElement="pendulum" endConnector="force"/>
    </ssd:Connections>
  </ssd:System>
</ssd:SystemStructureDescription>
)");
  const Result r = run("run " + bad.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.output, bad.string() + ":8: endElement 'pendulum': the system has no component of that name")) << r.output;
  fs::remove_all(dir);
}

TEST(CliSsp, HelpNamesTheScenarioFormats) {
  for (const char* command : {"run", "serve", "inspect"}) {
    const Result r = run(std::string(command) + " --help");
    EXPECT_TRUE(contains(r.output, ".ssd") && contains(r.output, ".ssp") && contains(r.output, "OspSystemStructure.xml")) << command << ": " << r.output;
  }
}

}  // namespace
