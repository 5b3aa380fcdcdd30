// Runs the `marops` binary as a user would and checks its files, messages and exit codes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace marops::cli_test;  // cli_support.hpp

}  // namespace

TEST(Cli, RunWritesResultsMatchingTheClosedForm) {
  const fs::path out = temp_dir("msd");
  const Result r = run("run " + source("scenarios/examples/mass_spring_damper.json") + " --record msd.x --out " +
                       out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("real-time factor"), std::string::npos);
  EXPECT_NE(r.output.find("solver statistics"), std::string::npos);
  ASSERT_TRUE(fs::exists(out / "scenario.json"));
  std::ifstream csv(out / "results.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "time,msd.x");
  // m = 1, k = 4, c = 0.4, x0 = 1: x(t) = e^(-zeta wn t) (cos wd t + zeta wn / wd sin wd t).
  const double wn = 2.0, zeta = 0.1, wd = wn * std::sqrt(1 - zeta * zeta);
  int rows = 0;
  double max_error = 0;
  while (std::getline(csv, line)) {
    const auto comma = line.find(',');
    const double t = std::stod(line.substr(0, comma));
    const double x = std::stod(line.substr(comma + 1));
    max_error = std::max(max_error, std::fabs(x - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t))));
    ++rows;
  }
  EXPECT_EQ(rows, 1001);  // 10 s at 1 ms, decimation 10, plus the initial row
  EXPECT_LT(max_error, 1e-6);
  fs::remove_all(out);
}

TEST(Cli, OverridesAndPatterns) {
  const fs::path out = temp_dir("overrides");
  const Result r = run("run " + source("scenarios/examples/mass_spring_damper.json") +
                       " --duration 1 --step 0.01 --seed 7 --set msd.k=9 --set msd.x0=2 --record 'msd.*' --out " + out.string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream resolved(out / "scenario.json");
  std::stringstream text;
  text << resolved.rdbuf();
  EXPECT_NE(text.str().find("\"k\": 9.0"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("\"seed\": 7"), std::string::npos);
  std::ifstream csv(out / "results.csv");
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  EXPECT_EQ(header, "time,msd.m,msd.k,msd.c,msd.x0,msd.v0,msd.force,msd.x,msd.v,msd.a");
  EXPECT_EQ(first.substr(0, 14), "0,1,9,0.4,2,0,");
  fs::remove_all(out);
}

TEST(Cli, BrokenScenarioNamesFileAndPath) {
  const fs::path dir = temp_dir("broken");
  fs::create_directories(dir);
  const fs::path bad = dir / "broken.json";
  std::ofstream(bad) << R"({"name": "b", "base_step_s": 0.01, "duration_s": 1,
    "components": [{"name": "msd", "type": "MassSpringDamper", "parameters": {"k": "stiff"}}]})";
  const Result r = run("run " + bad.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(bad.string() + ": /components/0/parameters/k: expected a number, got string \"stiff\""),
            std::string::npos)
      << r.output;
  fs::remove_all(dir);
}

TEST(Cli, UnknownRecordNameSuggests) {
  const fs::path out = temp_dir("record");
  const Result r = run("run " + source("scenarios/examples/mass_spring_damper.json") + " --record msd.xx --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown variable 'xx' in instance 'msd' (MassSpringDamper) (did you mean: x"), std::string::npos)
      << r.output;
  fs::remove_all(out);
}

TEST(Cli, InspectListsVariables) {
  const Result r = run("inspect " + source("scenarios/examples/mass_spring_damper.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("msd : MassSpringDamper"), std::string::npos);
  EXPECT_NE(r.output.find("force"), std::string::npos);
  EXPECT_NE(r.output.find("coming from"), std::string::npos);
}

TEST(Cli, HelpAndVersion) {
  EXPECT_EQ(run("--version").exit_code, 0);
  const Result help = run("run --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("--realtime"), std::string::npos);
  EXPECT_NE(run("inspect --help").output.find("SCENARIO"), std::string::npos);
  EXPECT_EQ(run("no-such-command").exit_code, 2);
}

TEST(Cli, PlotWritesOnePanelPerVariable) {
  const fs::path out = temp_dir("plot");
  const Result r = run("run " + source("scenarios/examples/mass_spring_damper.json") + " --out " + out.string() + " --plot");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream svg(out / "plot.svg");
  std::stringstream text;
  text << svg.rdbuf();
  const std::string s = text.str();
  std::size_t polylines = 0;
  for (std::size_t p = s.find("<polyline"); p != std::string::npos; p = s.find("<polyline", p + 1)) ++polylines;
  EXPECT_EQ(polylines, 2u);  // msd.x and msd.v, the scenario's recording list
  EXPECT_NE(s.find(">msd.v [m/s]<"), std::string::npos) << s;  // the title carries the unit
  const Result bad = run("plot " + (out / "results.csv").string() + " --columns nothing.here");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("no column matches"), std::string::npos) << bad.output;
  fs::remove_all(out);
}

TEST(Cli, SweepStatisticsMatchAnIndependentCalculation) {
  // One factor with two levels of k, no damping: x(t) = cos(sqrt(k) t). The sweep's mean, std, min and max over
  // t >= 1 s must equal the same statistics computed here from the closed form on the same 1 ms grid; the integrator
  // runs at relative tolerance 1e-10, so 1e-6 is a wide margin.
  const fs::path dir = temp_dir("sweep");
  fs::create_directories(dir);
  std::ofstream(dir / "sweep.json") << R"({"scenario": ")" << source("scenarios/examples/mass_spring_damper.json")
                                     << R"(", "duration_s": 5, "statistics_from_s": 1, "statistics": ["msd.x"],
      "set": {"msd.c": 0},
      "factors": [{"name": "k", "set": ["msd.k"], "levels": {"4": 4, "9": 9}}]})";
  // The scenario path is absolute here; the sweep resolves it relative to the sweep file, which keeps absolute paths.
  const Result r = run("sweep " + (dir / "sweep.json").string() + " --out " + (dir / "out").string() + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream csv(dir / "out" / "sweep.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header, "case,k,msd.x.mean,msd.x.std,msd.x.min,msd.x.p25,msd.x.median,msd.x.p75,msd.x.max,error");
  for (double k : {4.0, 9.0}) {
    ASSERT_TRUE(std::getline(csv, line));
    std::vector<double> cells;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(cell.empty() ? std::nan("") : std::stod(cell));
    double sum = 0, sum2 = 0, lo = 1e9, hi = -1e9;
    int n = 0;
    for (int i = 1000; i <= 5000; ++i) {
      const double x = std::cos(std::sqrt(k) * i * 1e-3);
      sum += x;
      sum2 += x * x;
      lo = std::min(lo, x);
      hi = std::max(hi, x);
      ++n;
    }
    const double mean = sum / n, stddev = std::sqrt(sum2 / n - mean * mean);
    EXPECT_NEAR(cells[2], mean, 1e-6) << line;
    EXPECT_NEAR(cells[3], stddev, 1e-6) << line;
    EXPECT_NEAR(cells[4], lo, 1e-6) << line;
    EXPECT_NEAR(cells[8], hi, 1e-6) << line;
  }
  EXPECT_TRUE(fs::exists(dir / "out" / "boxplot.svg"));
  fs::remove_all(dir);
}

TEST(Cli, HydroCachesByContentHashAndRoundTripsWamit) {
  const fs::path dir = temp_dir("hydro");
  fs::create_directories(dir);
  const std::string db = (dir / "db.txt").string();
  const std::string common = source("scenarios/data/gunnerus_hull_offsets.csv") + " --draught 2.786" +
                           " --frequencies 3 --omega-min 0.4 --omega-max 1.2 --heading-step-deg 90 --panels 12" +
                           " --out " + db;
  const std::string args = common + " --kg 2.79";
  const Result first = run("hydro " + args + " --wamit " + (dir / "w").string() + " --plot " + (dir / "plot").string());
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_NE(first.output.find("computed 3 frequencies x 4 headings"), std::string::npos) << first.output;
  for (const char* f : {"w.1", "w.3", "w.hst", "plot/added_mass.svg", "plot/damping.svg", "plot/excitation.svg"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  EXPECT_FALSE(fs::exists(dir / "plot/motion_rao.svg"));  // no radii of gyration without a parameter set
  const Result second = run("hydro " + args);
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_NE(second.output.find("is up to date"), std::string::npos) << second.output;
  const Result changed = run("hydro " + common + " --kg 2.5");
  EXPECT_NE(changed.output.find("computed"), std::string::npos) << changed.output;
  const Result imported = run("hydro --from-wamit " + (dir / "w").string() + " --wamit-length 35.38 --out " +
                              (dir / "imported.txt").string());
  ASSERT_EQ(imported.exit_code, 0) << imported.output;
  EXPECT_NE(imported.output.find("3 frequencies, 4 headings"), std::string::npos) << imported.output;
  const Result missing = run("hydro --out " + db);
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  fs::remove_all(dir);
}
