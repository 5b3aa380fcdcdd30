// `marops sweep --format hdf5` end to end (docs/results.md): sweep.h5 read back with the HDF5 C API against sweep.csv
// of the same sweep. sweep.csv prints 10 significant digits, so each value of sweep.h5, printed the same way, must
// give the CSV's cell exactly (an empty cell is NaN); texts (levels, errors) compare as they are.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <map>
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

#ifdef MAROPS_HAVE_HDF5

// Two masses (one refused: its cases fail) x two sampled stiffnesses x two seeds = 8 cases, an extended statistic.
std::string sweep_file() {
  return R"({"scenario": ")" + source("scenarios/examples/mass_spring_damper.json") + R"(", "duration_s": 2,
    "statistics_from_s": 0.5, "seeds": 2, "seed": 11,
    "sampling": {"method": "latin_hypercube", "samples": 2, "variables": [
      {"name": "k", "set": ["msd.k"], "distribution": "uniform", "min": 1, "max": 9}]},
    "statistics": [{"variable": "msd.x", "quantiles": [0.9], "limits": [0.1]}, "msd.v"],
    "factors": [{"name": "mass", "set": ["msd.m"], "levels": {"light": 1, "negative": -1}}]})";
}

std::string ten_digits(double x) {
  if (!std::isfinite(x)) return "";
  std::ostringstream s;
  s << std::setprecision(10) << x;
  return s.str();
}

// sweep.csv as text cells; the last column (error) keeps its commas and loses its quotes.
std::vector<std::vector<std::string>> csv_cells(const fs::path& file, std::vector<std::string>& header) {
  std::istringstream lines(read_text(file));
  std::string line, cell;
  std::getline(lines, line);
  std::istringstream h(line);
  while (std::getline(h, cell, ',')) header.push_back(cell);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(lines, line)) {
    std::vector<std::string> row;
    std::size_t begin = 0;
    for (std::size_t c = 0; c + 1 < header.size(); ++c) {
      const std::size_t comma = line.find(',', begin);
      row.push_back(line.substr(begin, comma - begin));
      begin = comma + 1;
    }
    std::string error = line.substr(begin);
    if (error.size() >= 2 && error.front() == '"') error = error.substr(1, error.size() - 2);
    row.push_back(error);
    rows.push_back(row);
  }
  return rows;
}

// The dataset of sweep.h5 that holds a column of sweep.csv.
std::string dataset_of(const std::string& column) {
  static const std::map<std::string, std::string> design = {
      {"case", "/case"}, {"mass", "/factors/mass/level"}, {"sample", "/sample"}, {"k", "/samples/k"},
      {"seed", "/seed"}, {"error", "/error"}};
  if (design.count(column)) return design.at(column);
  for (const char* variable : {"msd.x", "msd.v"}) {
    const std::string prefix = std::string(variable) + ".";
    if (column.rfind(prefix, 0) == 0) return "/statistics/" + std::string(variable) + "/" + column.substr(prefix.size());
  }
  return "(none for " + column + ")";
}

class SweepHdf5 : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = temp_dir("sweep_h5");
    write_text(dir_ / "sweep.json", sweep_file());
    const Result csv = run("sweep " + (dir_ / "sweep.json").string() + " --jobs 2 --quiet --out " + (dir_ / "csv").string());
    ASSERT_EQ(csv.exit_code, 1) << csv.output;  // the refused mass
    const Result h5 = run("sweep " + (dir_ / "sweep.json").string() + " --jobs 2 --format hdf5 --out " + (dir_ / "h5").string());
    ASSERT_EQ(h5.exit_code, 1) << h5.output;
    ASSERT_TRUE(contains(h5.output, (dir_ / "h5" / "sweep.h5").string())) << h5.output;
    // sweep.h5 comes beside sweep.csv (report.html shows the CSV), which is the same with and without it.
    EXPECT_EQ(read_text(dir_ / "h5" / "sweep.csv"), read_text(dir_ / "csv" / "sweep.csv"));
    EXPECT_TRUE(fs::exists(dir_ / "h5" / "report.html"));
    EXPECT_TRUE(fs::exists(dir_ / "h5" / "sweep_seeds.csv"));
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(SweepHdf5, EveryColumnOfTheCsvIsADatasetWithTheSameValues) {
  std::vector<std::string> header;
  const auto rows = csv_cells(dir_ / "csv" / "sweep.csv", header);
  ASSERT_EQ(rows.size(), 8u);
  const h5_test::File f((dir_ / "h5" / "sweep.h5").string());
  ASSERT_TRUE(f.ok());
  std::size_t compared = 0;
  for (std::size_t c = 0; c < header.size(); ++c) {
    const std::string path = dataset_of(header[c]);
    ASSERT_TRUE(f.has(path)) << header[c] << " -> " << path;
    std::vector<std::string> cells;
    if (header[c] == "mass" || header[c] == "error") {
      cells = f.texts(path);
    } else if (header[c] == "case" || header[c] == "sample" || header[c] == "seed") {
      for (auto x : f.integers(path)) cells.push_back(std::to_string(x));
    } else {
      for (double x : f.doubles(path)) cells.push_back(ten_digits(x));
    }
    ASSERT_EQ(cells.size(), rows.size()) << path;
    for (std::size_t r = 0; r < rows.size(); ++r) EXPECT_EQ(cells[r], rows[r][c]) << header[c] << " row " << r;
    ++compared;
  }
  // case, mass, sample, k, seed; 7 + 1 quantile + 3 extremes + 2 per limit of msd.x; 7 of msd.v; error
  EXPECT_EQ(compared, 26u);
}

TEST_F(SweepHdf5, UnitsDescriptionsAndTheSweep) {
  const h5_test::File f((dir_ / "h5" / "sweep.h5").string());
  ASSERT_TRUE(f.ok());
  EXPECT_EQ(f.text_attribute("/", "format"), "marops.sweep.v1");
  EXPECT_EQ(f.number_attribute("/", "cases"), 8.0);
  EXPECT_EQ(f.number_attribute("/", "failed"), 4.0);
  EXPECT_EQ(f.number_attribute("/", "statistics_from_s"), 0.5);
  EXPECT_EQ(f.text_attribute("/", "scenario"), "mass_spring_damper");
  EXPECT_FALSE(f.text_attribute("/", "marops_version").empty());
  EXPECT_EQ(f.text_attribute("/statistics/msd.x/mean", "unit"), "m");
  EXPECT_EQ(f.text_attribute("/statistics/msd.x/mean", "name"), "msd.x");
  EXPECT_EQ(f.text_attribute("/statistics/msd.x/mean", "column"), "msd.x.mean");
  EXPECT_EQ(f.text_attribute("/statistics/msd.x/mean", "causality"), "output");
  EXPECT_TRUE(contains(f.text_attribute("/statistics/msd.x/mean", "description"), "position")) << "the variable's";
  EXPECT_EQ(f.text_attribute("/statistics/msd.v/std", "unit"), "m/s");
  EXPECT_EQ(f.text_attribute("/statistics/msd.x/up_rate", "unit"), "1/s");
  EXPECT_EQ(f.text_attribute("/statistics/msd.x/exceed_0.1", "unit"), "1");
  EXPECT_EQ(f.text_attribute("/statistics/msd.x/p90", "unit"), "m");
  EXPECT_EQ(f.text_attribute("/factors/mass/msd.m", "unit"), "kg");
  EXPECT_EQ(f.text_attribute("/samples/k", "unit"), "N/m");
  const auto masses = f.doubles("/factors/mass/msd.m");
  ASSERT_EQ(masses.size(), 8u);
  EXPECT_EQ(masses.front(), 1.0);
  EXPECT_EQ(masses.back(), -1.0);
}

TEST_F(SweepHdf5, MergedShardsWriteTheSameStatistics) {
  const std::string file = (dir_ / "sweep.json").string();
  for (const char* shard : {"0/2", "1/2"}) {
    const Result r = run("sweep " + file + " --quiet --shard " + shard + " --out " + (dir_ / ("s" + std::string(1, shard[0]))).string());
    ASSERT_EQ(r.exit_code, 1) << r.output;
  }
  const Result refused = run("sweep " + file + " --shard 0/2 --format hdf5 --out " + (dir_ / "x").string());
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_TRUE(contains(refused.output, "give --format to `marops sweep merge`")) << refused.output;
  const Result merged = run("sweep merge " + (dir_ / "s0").string() + " " + (dir_ / "s1").string() +
                            " --quiet --format hdf5 --out " + (dir_ / "merged").string());
  ASSERT_EQ(merged.exit_code, 1) << merged.output;
  const h5_test::File a((dir_ / "h5" / "sweep.h5").string()), b((dir_ / "merged" / "sweep.h5").string());
  ASSERT_TRUE(a.ok() && b.ok());
  for (const char* path : {"/statistics/msd.x/mean", "/statistics/msd.x/mpm", "/statistics/msd.v/max", "/samples/k"}) {
    const auto x = a.doubles(path), y = b.doubles(path);
    ASSERT_EQ(x.size(), y.size()) << path;
    for (std::size_t i = 0; i < x.size(); ++i) {
      EXPECT_TRUE(x[i] == y[i] || (std::isnan(x[i]) && std::isnan(y[i]))) << path << " " << i;
    }
  }
  EXPECT_EQ(a.texts("/error"), b.texts("/error"));
}

#else

TEST(SweepHdf5, RefusedWithoutHdf5) {
  const fs::path dir = temp_dir("sweep_h5_refused");
  const Result r = run("sweep " + source("scenarios/examples/msd_sweep.json") + " --format hdf5 --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "this marops was built without HDF5")) << r.output;
  fs::remove_all(dir);
  GTEST_SKIP() << "built without HDF5 (libhdf5-dev): sweep.h5 is not tested";
}

#endif

}  // namespace
}  // namespace marops::cli_test
