#include "cli_sweep.hpp"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "campaign_options.hpp"
#include "cli_common.hpp"
#include "marops/core/error.hpp"
#include "sweep_design.hpp"
#include "sweep_file.hpp"
#include "result_format.hpp"
#include "sweep_mpi.hpp"
#include "sweep_results.hpp"
#include "sweep_run.hpp"

namespace marops::app {

namespace fs = std::filesystem;

namespace {

struct Shard {
  std::size_t index = 0, count = 1;
};

// "K/N" with 0 <= K < N.
Shard shard_option(const std::string& text) {
  const std::string what = "--shard: expected K/N, the shard K of N (0 <= K < N, e.g. 0/4), got '" + text + "'";
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw_usage(what);
  const std::string k = text.substr(0, slash), n = text.substr(slash + 1);
  for (const auto& part : {k, n}) {
    if (part.empty() || part.size() > 9 || part.find_first_not_of("0123456789") != std::string::npos) throw_usage(what);
  }
  Shard s{std::stoul(k), std::stoul(n)};
  if (s.count < 1 || s.index >= s.count) throw_usage(what);
  return s;
}

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCategory::io, "cannot open '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

int run_sweep(const std::string& path, const std::string& out_dir, int jobs, bool quiet, bool keep_runs,
              const Shard& shard, bool sharded, ResultFormat format) {
  const std::string text = file_text(path);
  const Sweep sweep = parse_sweep(text, path);
  const SweepDesign design = design_sweep(sweep);
  fs::create_directories(out_dir);
  const SweepLayout layout = check_sweep(sweep, design);

  const std::size_t n = design.cases.size();
  std::vector<std::size_t> mine;  // this shard's cases: every count-th from index
  for (std::size_t c = shard.index; c < n; c += shard.count) mine.push_back(c);
  std::vector<CaseResult> results(n);
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex print_mutex;
  ProgressBar bar(!quiet && stderr_is_terminal());
  auto worker = [&] {
    for (std::size_t k = next++; k < mine.size(); k = next++) {
      const std::size_t c = mine[k];
      results[c] = run_case(sweep, design, layout, c, keep_runs ? (fs::path(out_dir) / kept_run_folder(c)).string() : "");
      const std::size_t finished = ++done;
      std::lock_guard<std::mutex> lock(print_mutex);
      bar.update(double(finished) / double(mine.size()));
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, jobs); ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  bar.finish();

  if (!sharded) return write_sweep_outputs(sweep, design, layout, results, out_dir, quiet, format) == 0 ? 0 : 1;
  write_shard(out_dir, path, text, shard.index, shard.count, layout, results);
  std::size_t failed = 0;
  for (std::size_t c : mine) {
    if (results[c].error.empty()) continue;
    ++failed;
    std::cerr << "case " << c << " (" << design.cases[c].label << ") failed: " << results[c].error << "\n";
  }
  if (!quiet) {
    std::cout << "sweep shard " << shard.index << "/" << shard.count << ": " << mine.size() << " of " << n << " cases, "
              << failed << " failed\n  " << (fs::path(out_dir) / "shard.json").string()
              << "\n  join the shards with: marops sweep merge DIR... --out OUT\n";
  }
  return failed == 0 ? 0 : 1;
}

}  // namespace

void add_sweep_command(CLI::App& app, int& exit_code) {
  struct Options : CampaignOptions {
    std::string shard;
    bool keep_runs = false, mpi = false;
    std::vector<std::string> merge_dirs;
    std::string merge_out = "out/sweep";
    std::string format = "csv", merge_format = "csv";
  };
  auto o = std::make_shared<Options>();
  CLI::App* sweep = app.add_subcommand(
      "sweep", "Run a scenario for every case of a sweep file (factor levels x random samples x seeds) and summarize "
               "outputs (docs/campaigns.md)");
  add_campaign_options(*sweep, *o, "SWEEP", "Sweep file (JSON; see docs/campaigns.md)",
                       "Output folder: sweep.csv (and sweep.h5 with --format hdf5), sweep_seeds.csv (with seeds), "
                       "boxplot.svg, report.html; shard.json with --shard",
                       "Runs in parallel (default: the number of cores; with --mpi, 1 per rank)");
  const std::string format_help = std::string("Format of the statistics: csv (sweep.csv) or hdf5 (sweep.h5 as well, "
                                              "docs/results.md); sweep_seeds.csv, boxplot.svg and report.html either way") +
                                  (hdf5_available() ? "" : "; this marops was built without HDF5: hdf5 is refused");
  sweep->add_option("--format", o->format, format_help)->capture_default_str();
  sweep->add_flag("--keep-runs", o->keep_runs, "Keep each case's time series in OUT/runs/case_N/ (results.csv, "
                                               "variables.json, scenario.json)");
  sweep->add_option("--shard", o->shard, "Run only the cases c with c mod N = K (K/N, 0 <= K < N) and write shard.json "
                                         "for `marops sweep merge`");
  sweep->add_flag("--mpi", o->mpi, mpi_available() ? "Run under mpirun: rank 0 hands the cases out and runs cases too"
                                                   : "Run under mpirun (this marops was built without MPI: refused)");
  CLI::App* merge = sweep->add_subcommand("merge", "Join the shard folders of one sweep into the outputs of the unsharded run");
  merge->add_option("DIR", o->merge_dirs, "Shard folders (each holding shard.json)")->required();
  merge->add_option("--out", o->merge_out, "Output folder")->capture_default_str();
  merge->add_flag("--quiet", o->quiet, "Print nothing but errors");
  merge->add_option("--format", o->merge_format, format_help)->capture_default_str();
  merge->callback([o, &exit_code] {
    exit_code = guarded("sweep merge", [&] {
      return merge_shards(o->merge_dirs, o->merge_out, o->quiet, result_format(o->merge_format)) == 0 ? 0 : 1;
    });
  });
  sweep->callback([o, merge, &exit_code] {
    if (merge->parsed()) return;
    exit_code = guarded("sweep", [&] {
      if (o->file.empty()) throw_usage("give a sweep file (marops sweep SWEEP.json) or merge shards (marops sweep merge DIR...)");
      const ResultFormat format = result_format(o->format);
      if (!o->shard.empty() && format != ResultFormat::csv) {
        throw_usage("--format with --shard: a shard writes shard.json; give --format to `marops sweep merge`");
      }
      if (o->mpi) {
        if (!o->shard.empty()) throw_usage("--mpi and --shard do not combine: MPI already spreads the cases over its ranks");
        return run_sweep_mpi(o->file, o->out, o->quiet, o->keep_runs, format);
      }
      const bool sharded = !o->shard.empty();
      const Shard shard = sharded ? shard_option(o->shard) : Shard{};
      return run_sweep(o->file, o->out, o->jobs_or_cores(), o->quiet, o->keep_runs, shard, sharded, format);
    });
  });
}

}  // namespace marops::app
