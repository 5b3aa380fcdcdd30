// `marops sweep` end to end (docs/campaigns.md): replications over seeds, shards joined by `marops sweep merge`, and
// MPI on loopback, each against the plain local run, byte for byte.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "marops/core/version.hpp"

namespace marops::cli_test {
namespace {

namespace fs = std::filesystem;

bool same_tree(const fs::path& a, const fs::path& b, std::string& why) {
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), a);
    if (rel == "shard.json") continue;
    ++files;
    if (!fs::exists(b / rel)) {
      why = rel.string() + " missing in " + b.string();
      return false;
    }
    if (read_text(e.path()) != read_text(b / rel)) {
      why = rel.string() + " differs";
      return false;
    }
  }
  for (const auto& e : fs::recursive_directory_iterator(b)) {
    if (e.is_regular_file() && !fs::exists(a / fs::relative(e.path(), b))) {
      why = fs::relative(e.path(), b).string() + " only in " + b.string();
      return false;
    }
  }
  why = std::to_string(files) + " files";
  return files > 0;
}

// Three stiffnesses x two seeds (the mass-spring-damper has no random input: the seeds only replicate) x a Latin
// hypercube of two damping values, with extended statistics: 12 cases.
void write_msd_sweep(const fs::path& file) {
  write_text(file, R"({"scenario": ")" + source("scenarios/examples/mass_spring_damper.json") + R"(", "duration_s": 2,
    "statistics_from_s": 0.5, "seeds": 2,
    "statistics": [{"variable": "msd.x", "quantiles": [0.95], "limits": [0.1]}, "msd.v"],
    "sampling": {"method": "latin_hypercube", "samples": 2, "variables": [
      {"name": "c", "set": ["msd.c"], "distribution": "uniform", "min": 0.1, "max": 0.5}]},
    "factors": [{"name": "k", "set": ["msd.k"], "levels": {"4": 4, "9": 9, "16": 16}}]})");
}

TEST(SweepModes, ReplicationsChangeOnlyWhatTheSeedChanges) {
  // Gunnerus in a random beam sea (62 s: the scenario turns the waves at 60 s): two seeds, kept runs. The two cases' resolved scenarios differ in the seed alone,
  // their seas differ, and each kept time series is the one `marops run --seed S` writes.
  const fs::path dir = temp_dir("sweep_seeds");
  write_text(dir / "s.json", R"({"scenario": ")" + source("scenarios/examples/vessel_beam_sea.json") + R"(",
    "duration_s": 62, "seeds": [3, 4], "statistics": ["vesselModel.wave_elevation"]})");
  const Result r = run("sweep " + (dir / "s.json").string() + " --keep-runs --jobs 2 --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto a = nlohmann::json::parse(read_text(dir / "out/runs/case_0/scenario.json"));
  auto b = nlohmann::json::parse(read_text(dir / "out/runs/case_1/scenario.json"));
  EXPECT_EQ(a["seed"], 3);
  EXPECT_EQ(b["seed"], 4);
  b["seed"] = 3;
  EXPECT_EQ(a, b);
  EXPECT_NE(read_text(dir / "out/runs/case_0/results.csv"), read_text(dir / "out/runs/case_1/results.csv"));
  const Result single = run("run " + source("scenarios/examples/vessel_beam_sea.json") + " --seed 4 --duration 62 --out " +
                            (dir / "single").string());
  ASSERT_EQ(single.exit_code, 0) << single.output;
  EXPECT_EQ(read_text(dir / "single/results.csv"), read_text(dir / "out/runs/case_1/results.csv"));
  const std::string csv = read_text(dir / "out/sweep.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "case,seed,vesselModel.wave_elevation.mean,vesselModel.wave_elevation.std,vesselModel.wave_elevation.min,"
            "vesselModel.wave_elevation.p25,vesselModel.wave_elevation.median,vesselModel.wave_elevation.p75,"
            "vesselModel.wave_elevation.max,error");
  const std::string seeds = read_text(dir / "out/sweep_seeds.csv");
  EXPECT_EQ(seeds.substr(0, seeds.find(',', 30)), "point,replications,failed,vesselModel.wave_elevation.mean.mean");
  fs::remove_all(dir);
}

TEST(SweepModes, ShardsMergeIntoTheUnshardedOutput) {
  const fs::path dir = temp_dir("sweep_shards");
  write_msd_sweep(dir / "s.json");
  const std::string sweep = "sweep " + (dir / "s.json").string() + " --keep-runs --quiet --jobs 2 ";
  ASSERT_EQ(run(sweep + "--out " + (dir / "whole").string()).exit_code, 0);
  std::string dirs;
  for (int k = 0; k < 5; ++k) {  // 5 shards of 12 cases: 3, 3, 2, 2, 2
    const std::string out = (dir / ("shard" + std::to_string(k))).string();
    const Result r = run(sweep + "--shard " + std::to_string(k) + "/5 --out " + out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    dirs += " " + out;
  }
  const Result merged = run("sweep merge" + dirs + " --quiet --out " + (dir / "merged").string());
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  std::string why;
  EXPECT_TRUE(same_tree(dir / "whole", dir / "merged", why)) << why;
  EXPECT_NE(read_text(dir / "whole/sweep.csv").find(",k,sample,c,seed,msd.x.mean,"), std::string::npos);
  EXPECT_NE(read_text(dir / "whole/sweep.csv").find(",msd.x.p95,msd.x.up_rate,msd.x.significant,msd.x.mpm,"
                                                    "msd.x.exceed_0.1,msd.x.up_rate_0.1,msd.v.mean,"),
            std::string::npos);
  // A shard left out is named.
  const Result partial = run("sweep merge " + (dir / "shard0").string() + " --out " + (dir / "partial").string());
  EXPECT_EQ(partial.exit_code, 2) << partial.output;
  EXPECT_NE(partial.output.find("9 of 12 cases are in none of the folders given (1, 2, 3, 4, 6, 7, 8, 9, 11)"),
            std::string::npos)
      << partial.output;
  const Result bad = run(sweep + "--shard 5/5 --out " + (dir / "bad").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("--shard: expected K/N"), std::string::npos) << bad.output;
  fs::remove_all(dir);
}

std::size_t count_of(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto p = text.find(part); p != std::string::npos; p = text.find(part, p + 1)) ++n;
  return n;
}

// report.html: the box plot inlined, both tables (a row per CSV line), the sweep file's text, the version, every text
// escaped (a factor level with markup in its label) and nothing fetched from elsewhere.
TEST(SweepModes, ReportHoldsThePlotTheTablesAndTheFile) {
  const fs::path dir = temp_dir("sweep_report");
  write_text(dir / "s.json", R"({"scenario": ")" + source("scenarios/examples/mass_spring_damper.json") + R"(",
    "duration_s": 2, "statistics_from_s": 0.5, "seeds": 2, "statistics": ["msd.x"],
    "factors": [{"name": "k", "set": ["msd.k"], "levels": {"4<script>&": 4, "9": 9, "16": 16}}]})");
  const Result r = run("sweep " + (dir / "s.json").string() + " --quiet --jobs 2 --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string html = read_text(dir / "out/report.html");
  const std::string box = read_text(dir / "out/boxplot.svg");
  EXPECT_EQ(count_of(html, "<svg"), 1u);
  EXPECT_NE(html.find(box.substr(box.find("width="), 200)), std::string::npos) << "the box plot inlined";
  EXPECT_EQ(count_of(html, "<table>"), 2u);
  const std::size_t rows = count_of(read_text(dir / "out/sweep.csv"), "\n") + count_of(read_text(dir / "out/sweep_seeds.csv"), "\n");
  EXPECT_EQ(rows, 7u + 4u);  // header + 6 cases, header + 3 points
  EXPECT_EQ(count_of(html, "<tr>"), rows);
  EXPECT_NE(html.find("<th>msd.x.p75</th>"), std::string::npos);
  EXPECT_NE(html.find("<th>msd.x.mean.ci95</th>"), std::string::npos);
  EXPECT_NE(html.find("&quot;statistics_from_s&quot;: 0.5"), std::string::npos) << "the sweep file's text";
  EXPECT_NE(html.find(std::string("marops ") + marops::version_string), std::string::npos);
  EXPECT_NE(html.find("4&lt;script&gt;&amp;"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find(" src="), std::string::npos);
  // The box plot: k along the axis (its three levels), one colour (no other factor), two boxes per group (the seeds).
  EXPECT_EQ(count_of(box, "class='group-label'"), 3u);
  EXPECT_EQ(count_of(box, "class='box'"), 6u);
  EXPECT_EQ(count_of(box, "class='legend'"), 0u);
  EXPECT_NE(box.find(">msd.x [m]<"), std::string::npos);
  fs::remove_all(dir);
}

TEST(SweepModes, MpiOnLoopbackGivesTheLocalOutput) {
  if (!MAROPS_HAVE_MPI) GTEST_SKIP() << "marops was built without MPI (no MPI found by CMake): --mpi is not tested";
  const fs::path dir = temp_dir("sweep_mpi");
  write_msd_sweep(dir / "s.json");
  const std::string args = "sweep " + (dir / "s.json").string() + " --keep-runs --quiet ";
  ASSERT_EQ(run(args + "--jobs 2 --out " + (dir / "local").string()).exit_code, 0);
  // Under AddressSanitizer (CI's sanitizer stage) the MPI ranks run without leak detection: Open MPI keeps its own
  // allocations past MPI_Finalize by design, and their stacks cannot be unwound to suppress them by library. Memory
  // errors are still caught; marops's own leaks are checked by every other test, the local sweep above included.
  const std::string mpirun = "OMPI_MCA_btl_vader_single_copy_mechanism=none ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 " +
                             std::string(MAROPS_MPIEXEC) +
                             " --oversubscribe --allow-run-as-root -n 3 " + std::string(MAROPS_BIN) + " " + args +
                             "--mpi --out " + (dir / "mpi").string() + " 2>&1";
  const int status = std::system(mpirun.c_str());
  ASSERT_EQ(status, 0) << mpirun;
  std::string why;
  EXPECT_TRUE(same_tree(dir / "local", dir / "mpi", why)) << why;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace marops::cli_test
