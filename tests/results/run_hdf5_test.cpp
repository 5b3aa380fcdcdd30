// `marops run --format hdf5` end to end (docs/results.md): results.h5 read back with the HDF5 C API against results.csv
// of the same run, bit for bit (the CSV prints every double in its shortest round-trip form, so parsing it gives the
// recorded doubles exactly); the attributes; a run that fails mid-way keeps its rows. Skipped without HDF5, where
// --format hdf5 must be refused instead.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#ifdef MAROPS_HAVE_HDF5
#include "h5_reader.hpp"
#endif

namespace marops::cli_test {
namespace {

namespace fs = std::filesystem;

const std::string msd = source("scenarios/examples/mass_spring_damper.json");

#ifdef MAROPS_HAVE_HDF5

// A scenario whose run fails at t = 5 s: a force of 1e308 N stops CVODE's corrector (exit code 1, rows kept). Every
// step is recorded, so the 5001 rows span several flushes (every 1024 rows).
const char* failing_scenario = R"({
  "name": "msd_fails_at_5s", "base_step_s": 0.001, "duration_s": 10.0, "seed": 7,
  "components": [{ "name": "msd", "type": "MassSpringDamper",
                   "parameters": { "m": 1.0, "k": 4.0, "c": 0.4, "x0": 1.0, "v0": 0.0 } }],
  "events": [{ "time_s": 5.0, "set": "msd.force", "value": 1e308 }],
  "recording": { "variables": ["msd.*"], "decimation": 1 }
})";

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> columns;
};

Csv read_csv(const fs::path& file) {
  Csv csv;
  std::istringstream lines(read_text(file));
  std::string line, cell;
  std::getline(lines, line);
  std::istringstream h(line);
  while (std::getline(h, cell, ',')) csv.header.push_back(cell);
  csv.columns.resize(csv.header.size());
  while (std::getline(lines, line)) {
    std::istringstream row(line);
    for (std::size_t c = 0; c < csv.header.size() && std::getline(row, cell, ','); ++c) {
      csv.columns[c].push_back(std::strtod(cell.c_str(), nullptr));
    }
  }
  return csv;
}

// The number of values that differ in their bits (NaN included: the same NaN bits compare equal).
std::size_t bit_differences(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return std::max(a.size(), b.size());
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) n += std::memcmp(&a[i], &b[i], sizeof(double)) == 0 ? 0 : 1;
  return n;
}

// results.csv and results.h5 of the same scenario and options, each in its own folder.
void run_both(const std::string& args, const fs::path& dir, int expected_exit) {
  const Result csv = run("run " + args + " --quiet --out " + (dir / "csv").string());
  ASSERT_EQ(csv.exit_code, expected_exit) << csv.output;
  const Result h5 = run("run " + args + " --quiet --format hdf5 --out " + (dir / "h5").string());
  ASSERT_EQ(h5.exit_code, expected_exit) << h5.output;
  ASSERT_TRUE(fs::exists(dir / "h5" / "results.h5")) << h5.output;
  EXPECT_FALSE(fs::exists(dir / "h5" / "results.csv"));
}

void expect_same_values(const fs::path& dir, std::size_t expected_rows) {
  const Csv csv = read_csv(dir / "csv" / "results.csv");
  const h5_test::File f((dir / "h5" / "results.h5").string());
  ASSERT_TRUE(f.ok());
  ASSERT_EQ(csv.header.front(), "time");
  EXPECT_EQ(csv.columns.front().size(), expected_rows);
  EXPECT_EQ(bit_differences(f.doubles("/time"), csv.columns.front()), 0u) << "time";
  for (std::size_t c = 1; c < csv.header.size(); ++c) {
    EXPECT_EQ(bit_differences(f.doubles("/variables/" + csv.header[c]), csv.columns[c]), 0u) << csv.header[c];
  }
}

TEST(RunHdf5, ValuesAreTheCsvsBitForBit) {
  const fs::path dir = temp_dir("h5_values");
  // The crane scenario: the slew angle and every ship-motion output of the vessel (22 columns), every 10th step.
  run_both(source("scenarios/gunnerus_crane.json") + " --duration 60 --record 'crane.slewAngle,vesselModel.cgShipMotion.*'",
           dir, 0);
  expect_same_values(dir, 601);
  fs::remove_all(dir);
}

TEST(RunHdf5, AttributesNameUnitsDescriptionsAndTheRun) {
  const fs::path dir = temp_dir("h5_attributes");
  run_both(msd + " --seed 42 --duration 2", dir, 0);
  const h5_test::File f((dir / "h5" / "results.h5").string());
  ASSERT_TRUE(f.ok());
  EXPECT_EQ(f.text_attribute("/", "format"), "marops.results.v1");
  EXPECT_EQ(f.text_attribute("/", "scenario"), "mass_spring_damper");
  EXPECT_EQ(f.text_attribute("/", "scenario_file"), msd);
  EXPECT_EQ(f.number_attribute("/", "seed"), 42.0);
  EXPECT_FALSE(f.text_attribute("/", "marops_version").empty());
  EXPECT_EQ(f.number_attribute("/", "start_time_s"), 0.0);
  EXPECT_EQ(f.number_attribute("/", "stop_time_s"), 2.0);
  EXPECT_EQ(f.text_attribute("/time", "unit"), "s");
  EXPECT_TRUE(f.extendible("/time"));
  EXPECT_EQ(f.text_attribute("/variables/msd.x", "name"), "msd.x");
  EXPECT_EQ(f.text_attribute("/variables/msd.x", "unit"), "m");
  EXPECT_EQ(f.text_attribute("/variables/msd.x", "description"), "position");
  EXPECT_EQ(f.text_attribute("/variables/msd.x", "causality"), "output");
  EXPECT_EQ(f.text_attribute("/variables/msd.v", "unit"), "m/s");
  EXPECT_TRUE(f.extendible("/variables/msd.v"));
  expect_same_values(dir, 201);  // decimation 10 over 2 s at 1 ms, and the initial row
  fs::remove_all(dir);
}

TEST(RunHdf5, AFailedRunKeepsTheRowsWrittenBeforeTheFailure) {
  const fs::path dir = temp_dir("h5_failed");
  write_text(dir / "fails.json", failing_scenario);
  run_both((dir / "fails.json").string(), dir, 1);
  const Result r = run("run " + (dir / "fails.json").string() + " --format hdf5 --out " + (dir / "h5").string());
  EXPECT_TRUE(contains(r.output, "results up to the failure are kept in " + (dir / "h5" / "results.h5").string()))
      << r.output;
  EXPECT_TRUE(contains(r.output, "(5001 rows)")) << r.output;
  expect_same_values(dir, 5001);
  const h5_test::File f((dir / "h5" / "results.h5").string());
  EXPECT_EQ(f.doubles("/time").back(), 5.0);
  fs::remove_all(dir);
}

TEST(RunHdf5, PlotNeedsTheCsv) {
  const fs::path dir = temp_dir("h5_plot");
  const Result r = run("run " + msd + " --format hdf5 --plot --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "--plot reads results.csv: it combines with --format csv only")) << r.output;
  fs::remove_all(dir);
}

#else

TEST(RunHdf5, RefusedWithoutHdf5) {
  const fs::path dir = temp_dir("h5_refused");
  const Result r = run("run " + msd + " --format hdf5 --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "this marops was built without HDF5")) << r.output;
  fs::remove_all(dir);
  GTEST_SKIP() << "built without HDF5 (libhdf5-dev): results.h5 is not tested";
}

#endif

TEST(RunFormat, UnknownFormatIsAUsageError) {
  const Result r = run("run " + msd + " --format xlsx --out " + temp_dir("h5_unknown").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "--format: expected csv or hdf5, got 'xlsx'")) << r.output;
}

}  // namespace
}  // namespace marops::cli_test
