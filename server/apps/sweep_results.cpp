#include "sweep_results.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

#include "marops/config/json_reader.hpp"
#include "marops/core/error.hpp"
#include "sweep_box_plot.hpp"
#include "sweep_report.hpp"
#include "sweep_statistics.hpp"
#include "sweep_table.hpp"

namespace marops::app {

namespace fs = std::filesystem;

namespace {

// v2: the cases carry their boxes (boxplot.svg) and the layout its units.
constexpr const char* shard_format = "marops.sweep-shard.v2";

nlohmann::json number_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }
double number_from(const nlohmann::json& x) { return x.is_null() ? std::numeric_limits<double>::quiet_NaN() : x.get<double>(); }

// A CSV field: quoted, with quotes doubled and line breaks as spaces.
std::string csv_quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += "\"\"";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out + "\"";
}

// A value cell: empty when not defined.
void cell(std::ostream& out, double x) {
  out << ",";
  if (std::isfinite(x)) out << x;
}

std::vector<std::string> column_names(const Sweep& sweep, const SweepLayout& layout) {
  std::vector<std::string> names;
  for (std::size_t v = 0; v < layout.variables.size(); ++v) {
    for (const auto& c : statistic_columns(sweep.statistics[layout.spec[v]])) names.push_back(layout.variables[v] + "." + c);
  }
  return names;
}

// The design columns of a case: its factors' labels, the sample and its values, the seed.
void design_header(std::ostream& out, const Sweep& sweep, bool with_seed) {
  for (const auto& f : sweep.factors) out << "," << f.name;
  if (sweep.sampling) {
    out << ",sample";
    for (const auto& v : sweep.sampling->variables) out << "," << v.name;
  }
  if (with_seed && !sweep.seeds.empty()) out << ",seed";
}

void design_cells(std::ostream& out, const Sweep& sweep, const SweepDesign& design, const Case& c, bool with_seed) {
  for (std::size_t f = 0; f < sweep.factors.size(); ++f) out << "," << sweep.factors[f].levels[c.level_index[f]].first;
  if (sweep.sampling) {
    out << "," << c.sample;
    for (double x : design.samples[c.sample]) cell(out, x);
  }
  if (with_seed && !sweep.seeds.empty()) out << "," << sweep.seeds[c.seed_index];
}

void write_seed_summary(const Sweep& sweep, const SweepDesign& design, const std::vector<std::string>& columns,
                        const std::vector<CaseResult>& results, const fs::path& file) {
  std::ofstream csv(file);
  if (!csv) throw Error(ErrorCategory::io, "cannot write '" + file.string() + "'");
  std::ostringstream level;
  level << std::setprecision(6) << sweep.confidence * 100.0;
  csv << "point";
  design_header(csv, sweep, false);
  csv << ",replications,failed";
  for (const auto& c : columns) csv << "," << c << ".mean," << c << ".ci" << level.str();
  csv << "\n" << std::setprecision(10);
  const std::size_t seeds = sweep.seeds.size();
  for (std::size_t p = 0; p < design.points; ++p) {
    std::size_t failed = 0;
    for (std::size_t k = 0; k < seeds; ++k) failed += results[p * seeds + k].error.empty() ? 0 : 1;
    csv << p;
    design_cells(csv, sweep, design, design.cases[p * seeds], false);
    csv << "," << (seeds - failed) << "," << failed;
    for (std::size_t col = 0; col < columns.size(); ++col) {
      std::vector<double> values;
      for (std::size_t k = 0; k < seeds; ++k) {
        const auto& r = results[p * seeds + k];
        if (r.error.empty()) values.push_back(r.values[col]);
      }
      const SeedSummary s = seed_summary(values, sweep.confidence);
      cell(csv, s.mean);
      cell(csv, s.half_width);
    }
    csv << "\n";
  }
}

// sweep.csv: one row per case, its design columns, every statistic column and the error.
void write_sweep_csv(const Sweep& sweep, const SweepDesign& design, const std::vector<std::string>& columns,
                     const std::vector<CaseResult>& results, const fs::path& csv_path) {
  const auto& cases = design.cases;
  std::ofstream csv(csv_path);
  if (!csv) throw Error(ErrorCategory::io, "cannot write '" + csv_path.string() + "'");
  csv << "case";
  design_header(csv, sweep, true);
  for (const auto& n : columns) csv << "," << n;
  csv << ",error\n" << std::setprecision(10);
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const CaseResult& r = results[c];
    csv << c;
    design_cells(csv, sweep, design, cases[c], true);
    for (std::size_t k = 0; k < columns.size(); ++k) {
      if (r.error.empty()) cell(csv, r.values[k]);
      else csv << ",";
    }
    csv << "," << (r.error.empty() ? "" : csv_quoted("failed: " + r.error)) << "\n";
  }
  csv.close();  // complete before report.html reads it
  if (!csv) throw Error(ErrorCategory::io, "cannot write '" + csv_path.string() + "'");
}

}  // namespace

nlohmann::json case_to_json(std::size_t index, const CaseResult& r) {
  nlohmann::json j = {{"case", index}, {"error", r.error}, {"values", nlohmann::json::array()}};
  for (double x : r.values) j["values"].push_back(number_or_null(x));
  if (!r.boxes.empty()) {
    j["boxes"] = nlohmann::json::array();
    for (const auto& b : r.boxes) {
      nlohmann::json q = nlohmann::json::array();
      for (double x : {b.p25, b.median, b.p75, b.whisker_low, b.whisker_high}) q.push_back(number_or_null(x));
      nlohmann::json outliers = nlohmann::json::array();
      for (double x : b.outliers) outliers.push_back(number_or_null(x));
      j["boxes"].push_back({{"box", q}, {"outliers", outliers}, {"below", b.outliers_below}, {"above", b.outliers_above}});
    }
  }
  if (!r.files.empty()) {
    j["files"] = nlohmann::json::array();
    for (const auto& [path, bytes] : r.files) j["files"].push_back({{"path", path}, {"bytes", bytes}});
  }
  return j;
}

std::pair<std::size_t, CaseResult> case_from_json(const nlohmann::json& j) {
  CaseResult r;
  r.done = true;
  r.error = j.at("error").get<std::string>();
  for (const auto& x : j.at("values")) r.values.push_back(number_from(x));
  if (j.contains("boxes")) {
    for (const auto& e : j.at("boxes")) {
      plot::BoxSummary b;
      const auto& q = e.at("box");
      b.p25 = number_from(q.at(0));
      b.median = number_from(q.at(1));
      b.p75 = number_from(q.at(2));
      b.whisker_low = number_from(q.at(3));
      b.whisker_high = number_from(q.at(4));
      for (const auto& x : e.at("outliers")) b.outliers.push_back(number_from(x));
      b.outliers_below = e.at("below").get<std::size_t>();
      b.outliers_above = e.at("above").get<std::size_t>();
      r.boxes.push_back(std::move(b));
    }
  }
  if (j.contains("files")) {
    for (const auto& f : j.at("files")) r.files.emplace_back(f.at("path").get<std::string>(), f.at("bytes").get<std::string>());
  }
  return {j.at("case").get<std::size_t>(), r};
}

std::size_t write_sweep_outputs(const Sweep& sweep, const SweepDesign& design, const SweepLayout& layout,
                                const std::vector<CaseResult>& results, const std::string& out_dir, bool quiet,
                                ResultFormat format) {
  const auto& cases = design.cases;
  const auto columns = column_names(sweep, layout);
  fs::create_directories(out_dir);
  const fs::path csv_path = fs::path(out_dir) / "sweep.csv", h5_path = fs::path(out_dir) / "sweep.h5";
  write_sweep_csv(sweep, design, columns, results, csv_path);  // always: report.html shows it
  if (format == ResultFormat::hdf5) write_hdf5_table(h5_path.string(), sweep_table(sweep, design, layout, results));
  std::size_t failed = 0;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    if (results[c].error.empty()) continue;
    ++failed;
    std::cerr << "case " << c << " (" << cases[c].label << ") failed: " << results[c].error << "\n";
  }
  if (!sweep.seeds.empty()) write_seed_summary(sweep, design, columns, results, fs::path(out_dir) / "sweep_seeds.csv");
  std::vector<std::size_t> first_column;  // of each variable
  for (std::size_t v = 0, k = 0; v < layout.variables.size(); ++v) {
    first_column.push_back(k);
    k += statistic_columns(sweep.statistics[layout.spec[v]]).size();
  }
  // The box plot shows every case that ran; a failed case keeps its place, marked "failed".
  const bool plotted = failed < cases.size();
  const fs::path box_path = fs::path(out_dir) / "boxplot.svg", report_path = fs::path(out_dir) / "report.html";
  if (plotted) write_sweep_box_plot(sweep, design, layout, results, box_path.string());
  write_sweep_report(sweep, out_dir, plotted ? box_path.string() : "", report_path.string());
  if (!quiet) {
    std::cout << "sweep: " << cases.size() << " cases, " << failed << " failed\n"
              << "  " << csv_path.string() << "\n";
    if (format == ResultFormat::hdf5) std::cout << "  " << h5_path.string() << "\n";
    if (!sweep.seeds.empty()) std::cout << "  " << (fs::path(out_dir) / "sweep_seeds.csv").string() << "\n";
    if (plotted) std::cout << "  " << box_path.string() << "\n";
    std::cout << "  " << report_path.string() << "\n";
    for (std::size_t c = 0; c < cases.size(); ++c) {
      std::cout << "  " << std::left << std::setw(40) << cases[c].label << std::right;
      if (!results[c].error.empty()) {
        std::cout << "  failed\n";
        continue;
      }
      for (std::size_t k : first_column) {
        std::cout << "  mean " << std::setprecision(4) << results[c].values[k] << " std " << results[c].values[k + 1];
      }
      std::cout << "\n";
    }
  }
  return failed;
}

void write_shard(const std::string& out_dir, const std::string& sweep_path, const std::string& sweep_text,
                 std::size_t shard, std::size_t shards, const SweepLayout& layout, const std::vector<CaseResult>& results) {
  nlohmann::json j = {{"format", shard_format}, {"sweep_file", sweep_path}, {"sweep_text", sweep_text},
                      {"shard", shard},        {"shards", shards},          {"cases", results.size()},
                      {"variables", layout.variables}, {"specs", layout.spec}, {"units", layout.units}, {"results", nlohmann::json::array()}};
  for (std::size_t c = 0; c < results.size(); ++c) {
    if (results[c].done) j["results"].push_back(case_to_json(c, results[c]));
  }
  fs::create_directories(out_dir);
  const fs::path file = fs::path(out_dir) / "shard.json";
  std::ofstream out(file);
  if (!out) throw Error(ErrorCategory::io, "cannot write '" + file.string() + "'");
  out << j.dump() << "\n";
}

std::size_t merge_shards(const std::vector<std::string>& dirs, const std::string& out_dir, bool quiet, ResultFormat format) {
  if (dirs.empty()) throw_usage("sweep merge: no shard folders given");
  nlohmann::json first;
  std::vector<CaseResult> results;
  std::vector<std::string> owner;  // the folder each case came from, for a duplicate's message
  for (const auto& dir : dirs) {
    const std::string file = (fs::path(dir) / "shard.json").string();
    const nlohmann::json j = config::read_json_file(file);
    const config::JsonReader r(j, file);
    if (r.at("format").string() != shard_format) r.at("format").expected(std::string("\"") + shard_format + "\"", config::JsonProblem::out_of_range);
    if (first.is_null()) {
      first = j;
      results.resize(r.at("cases").unsigned_integer());
      owner.resize(results.size());
    } else {
      for (const char* key : {"sweep_file", "sweep_text", "shards", "cases", "variables", "specs", "units"}) {
        if (j.at(key) != first.at(key)) {
          r.at(key).fail(std::string("differs from the first shard's (") + dirs.front() + "): not a shard of the same sweep");
        }
      }
    }
    for (const auto& e : r.at("results").elements()) {
      auto [index, result] = case_from_json(e.json());
      if (index >= results.size()) e.at("case").expected("a case below " + std::to_string(results.size()), config::JsonProblem::out_of_range);
      if (results[index].done) e.at("case").fail("case " + std::to_string(index) + " is also in " + owner[index]);
      results[index] = std::move(result);
      owner[index] = dir;
    }
    const fs::path runs = fs::path(dir) / "runs";
    if (fs::exists(runs)) {
      fs::create_directories(fs::path(out_dir) / "runs");
      fs::copy(runs, fs::path(out_dir) / "runs", fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    }
  }
  std::string missing;
  std::size_t count = 0;
  for (std::size_t c = 0; c < results.size(); ++c) {
    if (results[c].done) continue;
    if (++count <= 10) missing += (missing.empty() ? "" : ", ") + std::to_string(c);
  }
  if (count > 0) {
    throw_usage("sweep merge: " + std::to_string(count) + " of " + std::to_string(results.size()) +
                " cases are in none of the folders given (" + missing + (count > 10 ? ", ..." : "") +
                "): a shard is missing or did not finish");
  }
  const Sweep sweep = parse_sweep(first.at("sweep_text").get<std::string>(), first.at("sweep_file").get<std::string>());
  const SweepDesign design = design_sweep(sweep);
  SweepLayout layout{first.at("variables").get<std::vector<std::string>>(), first.at("specs").get<std::vector<std::size_t>>(),
                     first.at("units").get<std::vector<std::string>>()};
  if (design.cases.size() != results.size()) throw_usage("sweep merge: the shards' case count does not match their sweep file");
  return write_sweep_outputs(sweep, design, layout, results, out_dir, quiet, format);
}

}  // namespace marops::app
