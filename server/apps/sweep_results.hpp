#pragma once
// What a sweep's cases produce and how it is written (docs/campaigns.md): sweep.csv (one row per case), sweep_seeds.csv
// (with seeds: per case without its seed, the mean over the replications and its confidence interval), boxplot.svg,
// report.html and, with --keep-runs, runs/case_N/. The same writer serves a local run, the merge of shards and MPI's rank 0, so the
// three give the same bytes. A case's result travels as JSON (shard files, MPI messages): doubles round-trip exactly.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "plot/box_plot.hpp"
#include "result_format.hpp"
#include "sweep_design.hpp"
#include "sweep_file.hpp"

namespace marops::app {

struct CaseResult {
  bool done = false;                 // run (or failed); false for a case of another shard
  std::string error;                 // empty when the case ran
  std::vector<double> values;        // every statistic column of the layout, NaN where not defined
  std::vector<plot::BoxSummary> boxes;  // per variable, SI: its samples over the window for boxplot.svg
  std::vector<std::pair<std::string, std::string>> files;  // kept run files (relative path, bytes), in MPI messages
};

// The statistic columns: the expanded variable names, each with the statistics entry it came from.
struct SweepLayout {
  std::vector<std::string> variables;
  std::vector<std::size_t> spec;  // index into Sweep::statistics, per variable
  std::vector<std::string> units;  // per variable, as declared (for the box plot's display unit)
};

// The outliers a case keeps per variable and side of its box (plot::tukey_box): the box plot's memory per case is
// bounded whatever the window's length and recording rate.
constexpr std::size_t max_box_outliers = 50;

nlohmann::json case_to_json(std::size_t index, const CaseResult& r);
std::pair<std::size_t, CaseResult> case_from_json(const nlohmann::json& j);

// Writes sweep.csv (and sweep.h5 beside it with ResultFormat::hdf5, docs/results.md), sweep_seeds.csv (when the sweep
// has seeds), boxplot.svg and report.html into out_dir and prints the summary unless quiet. Returns the number of
// failed cases.
std::size_t write_sweep_outputs(const Sweep& sweep, const SweepDesign& design, const SweepLayout& layout,
                                const std::vector<CaseResult>& results, const std::string& out_dir, bool quiet,
                                ResultFormat format = ResultFormat::csv);

// A shard's output (shard.json in out_dir): the sweep file's path and text, the shard, the layout and its cases.
void write_shard(const std::string& out_dir, const std::string& sweep_path, const std::string& sweep_text,
                 std::size_t shard, std::size_t shards, const SweepLayout& layout, const std::vector<CaseResult>& results);

// `marops sweep merge DIR...`: joins the shards' results (every case exactly once, every shard of the same sweep file
// and layout), copies their runs/ folders and writes what the unsharded sweep writes. Returns the number of failed cases.
std::size_t merge_shards(const std::vector<std::string>& dirs, const std::string& out_dir, bool quiet,
                         ResultFormat format = ResultFormat::csv);

}  // namespace marops::app
