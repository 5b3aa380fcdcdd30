// First use: the tutorial's scenario runs as the tutorial says, `marops types` lists every component type with its
// variables, `marops inspect --json` is machine-readable.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace marops::cli_test;  // cli_support.hpp

// The first ```json block of docs/tutorial.md: the scenario the tutorial builds.
std::string tutorial_scenario() {
  const std::string text = read_text(source("docs/tutorial.md"));
  const auto start = text.find("```json\n");
  if (start == std::string::npos) return {};
  const auto end = text.find("```", start + 8);
  return text.substr(start + 8, end - start - 8);
}

}  // namespace

TEST(CliFirstUse, TutorialScenarioRunsAndSettlesWhereTheTutorialSays) {
  const std::string scenario = tutorial_scenario();
  ASSERT_FALSE(scenario.empty()) << "docs/tutorial.md has no json block";
  const fs::path dir = temp_dir("tutorial");
  write_text(dir / "first.json", scenario);
  const Result r = run("run first.json --out out --plot", dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "(2 panels; 1 event or command marked)")) << r.output;  // the push at 2 s
  EXPECT_TRUE(fs::exists(dir / "out" / "plot.svg"));
  // The tutorial's reading of the result: a step force of 4 N on k = 8 N/m settles at F/k = 0.5 m; with zeta = 0.1 and
  // wn = 2 rad/s the overshoot decays as exp(-zeta wn t), 0.5 exp(-0.2 * 8) = 0.10 m at the end (8 s after the step).
  std::istringstream csv(read_text(dir / "out" / "results.csv"));
  std::string line, last;
  std::getline(csv, line);
  EXPECT_EQ(line, "time,mass.x,mass.force");
  double peak = 0;
  while (std::getline(csv, line)) {
    last = line;
    peak = std::max(peak, std::stod(line.substr(line.find(',') + 1)));
  }
  const double x_end = std::stod(last.substr(last.find(',') + 1));
  EXPECT_NEAR(x_end, 0.5, 0.5 * std::exp(-0.2 * 8.0) + 1e-3) << last;
  // Peak of a step response: 1 + exp(-zeta pi / sqrt(1 - zeta^2)) times the static deflection, 0.864 m.
  EXPECT_NEAR(peak, 0.5 * (1 + std::exp(-0.1 * M_PI / std::sqrt(1 - 0.01))), 5e-3);
  fs::remove_all(dir);
}

TEST(CliFirstUse, TypesListsEveryComponentTypeWithItsVariables) {
  const Result text = run("types");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_TRUE(contains(text.output, "MassSpringDamper - ")) << text.output;
  const Result json_out = run("types --json");
  ASSERT_EQ(json_out.exit_code, 0) << json_out.output;
  const auto types = nlohmann::json::parse(json_out.output);
  ASSERT_TRUE(types.is_array());
  EXPECT_GE(types.size(), 10u);
  bool found_k = false;
  for (const auto& t : types) {
    EXPECT_TRUE(contains(text.output, "\n" + t["type"].get<std::string>() + " - ") ||
                text.output.rfind(t["type"].get<std::string>() + " - ", 0) == 0)
        << t["type"];
    EXPECT_FALSE(t["variables"].empty()) << t["type"];
    if (t["type"] != "MassSpringDamper") continue;
    for (const auto& v : t["variables"]) {
      if (v["name"] != "k") continue;
      found_k = true;
      EXPECT_EQ(v["causality"], "parameter");
      EXPECT_EQ(v["unit"], "N/m");
      EXPECT_EQ(v["min"], 0.0);
      EXPECT_EQ(v["description"], "spring stiffness");
    }
  }
  EXPECT_TRUE(found_k);
  const Result one = run("types SignalGenerator");
  EXPECT_EQ(one.exit_code, 0);
  EXPECT_FALSE(contains(one.output, "MassSpringDamper"));
  const Result unknown = run("types MassSpringDamperr");
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_TRUE(contains(unknown.output, "did you mean: MassSpringDamper")) << unknown.output;
}

TEST(CliFirstUse, InspectJsonIsMachineReadable) {
  const Result r = run("inspect --json " + source("scenarios/examples/mass_spring_damper.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["scenario"], "mass_spring_damper");
  EXPECT_EQ(j["base_step_s"], 0.001);
  ASSERT_EQ(j["instances"].size(), 2u);
  EXPECT_EQ(j["instances"][0]["name"], "msd");
  bool found = false;
  for (const auto& v : j["instances"][0]["variables"]) {
    if (v["name"] == "k") found = v["value"] == 4.0 && v["unit"] == "N/m";
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(j["connections"][0]["from"], "push.y");
  EXPECT_EQ(j["operator_inputs"][0], "push.offset");
}
