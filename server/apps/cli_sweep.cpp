#include "cli_sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "cli_common.hpp"
#include "marops/config/json_reader.hpp"
#include "marops/config/scenario.hpp"
#include "marops/core/error.hpp"
#include "marops/core/math/percentile.hpp"
#include "marops/models/register.hpp"
#include "plot/box_plot.hpp"
#include "sweep_file.hpp"

namespace marops::app {

namespace fs = std::filesystem;

namespace {

struct Case {
  std::vector<std::size_t> level_index;  // per factor
  std::string label;        // "sea_state=slight direction_deg=45"
  std::string short_label;  // "slight/45", under the boxes
};

struct Stats {
  double mean = 0, stddev = 0, min = 0, p25 = 0, median = 0, p75 = 0, max = 0;
  std::size_t samples = 0;
};

std::vector<Case> enumerate(const Sweep& s) {
  std::vector<Case> cases(1);
  for (std::size_t f = 0; f < s.factors.size(); ++f) {
    std::vector<Case> next;
    for (const auto& c : cases) {
      for (std::size_t l = 0; l < s.factors[f].levels.size(); ++l) {
        Case n = c;
        n.level_index.push_back(l);
        n.label += (n.label.empty() ? "" : " ") + s.factors[f].name + "=" + s.factors[f].levels[l].first;
        n.short_label += (n.short_label.empty() ? "" : "/") + s.factors[f].levels[l].first;
        next.push_back(n);
      }
    }
    cases = std::move(next);
  }
  return cases;
}

// Collects every sample of the statistics variables from the window start on.
class SampleCollector : public Observer {
 public:
  SampleCollector(std::vector<std::string> names, time_ns from) : names_(std::move(names)), from_(from) {}
  void on_start(const Execution& e) override {
    reader_ = VariableReader(e.system(), names_);
    row_.assign(names_.size(), 0.0);
    samples_.assign(names_.size(), {});
    collect(e);
  }
  void on_step(const Execution& e) override { collect(e); }
  const std::vector<std::vector<double>>& samples() const { return samples_; }

 private:
  void collect(const Execution& e) {
    if (e.time() < from_) return;
    reader_.read(e.system(), row_.data());
    for (std::size_t i = 0; i < row_.size(); ++i) samples_[i].push_back(row_[i]);
  }
  std::vector<std::string> names_;
  time_ns from_;
  VariableReader reader_;
  std::vector<double> row_;
  std::vector<std::vector<double>> samples_;
};

Stats statistics_of(std::vector<double> v) {
  Stats s;
  s.samples = v.size();
  if (v.empty()) return s;
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / double(v.size());
  double var = 0;
  for (double x : v) var += (x - s.mean) * (x - s.mean);
  s.stddev = std::sqrt(var / double(v.size()));
  std::sort(v.begin(), v.end());
  s.min = v.front();
  s.p25 = math::percentile_of_sorted(v, 0.25);
  s.median = math::percentile_of_sorted(v, 0.5);
  s.p75 = math::percentile_of_sorted(v, 0.75);
  s.max = v.back();
  return s;
}

// The overrides of one case: the sweep's fixed values, then each factor's level.
ScenarioOverrides case_overrides(const Sweep& sweep, const std::vector<std::size_t>& level_index) {
  ScenarioOverrides o;
  o.duration_s = sweep.duration_s;
  o.sets = sweep.fixed_sets;
  for (std::size_t f = 0; f < sweep.factors.size(); ++f) {
    const auto& factor = sweep.factors[f];
    const auto& values = factor.levels[level_index[f]].second;
    for (std::size_t k = 0; k < factor.variables.size(); ++k) {
      std::ostringstream v;
      v << std::setprecision(17) << values[k];
      o.sets.emplace_back(factor.variables[k], v.str(), factor.origins[k]);
    }
  }
  return o;
}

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

int run_sweep(const std::string& path, const std::string& out_dir, int jobs, bool quiet) {
  const Sweep sweep = read_sweep(path);
  const auto cases = enumerate(sweep);
  fs::create_directories(out_dir);
  // Validate once with the first case (names, values, the statistics window, parameters at initialization) before
  // spending time on the runs: a configuration error is one error, not a failure of every case.
  {
    Scenario s = load_scenario(sweep.scenario, models::builtin_registry(), case_overrides(sweep, cases.front().level_index));
    expand_patterns(s.execution->system(), sweep.statistics);
    if (s.duration <= 0) throw_config(path + ": the scenario has no duration; set duration_s in the sweep");
    check_events_before_end(s);
    if (!(sweep.statistics_from_s < to_seconds(s.duration))) {
      std::ostringstream what;
      what << sweep.statistics_from_where << ": the statistics window is empty: expected a time before the end of the run ("
           << to_seconds(s.duration) << " s), got " << sweep.statistics_from_s;
      throw_config(what.str());
    }
    initialize_scenario(s);
    s.execution->terminate();
  }

  std::vector<std::vector<Stats>> results(cases.size());
  std::vector<std::string> failures(cases.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex print_mutex;
  ProgressBar bar(!quiet && stderr_is_terminal());
  auto worker = [&] {
    for (std::size_t c = next++; c < cases.size(); c = next++) {
      try {
        Scenario s = load_scenario(sweep.scenario, models::builtin_registry(), case_overrides(sweep, cases[c].level_index));
        const auto names = expand_patterns(s.execution->system(), sweep.statistics);
        auto collector = std::make_shared<SampleCollector>(names, s.start_time + from_seconds(sweep.statistics_from_s));
        s.execution->add_observer(collector);
        initialize_scenario(s);
        s.execution->run_until(s.start_time + s.duration);
        s.execution->terminate();
        for (const auto& v : collector->samples()) {
          if (v.empty()) throw Error(ErrorCategory::usage, "no samples in the statistics window");
          results[c].push_back(statistics_of(v));
        }
      } catch (const std::exception& e) {
        results[c].clear();
        failures[c] = e.what();
      }
      const std::size_t finished = ++done;
      std::lock_guard<std::mutex> lock(print_mutex);
      bar.update(double(finished) / double(cases.size()));
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, jobs); ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  bar.finish();

  Scenario names_source = load_scenario(sweep.scenario, models::builtin_registry());
  const auto names = expand_patterns(names_source.execution->system(), sweep.statistics);
  std::ofstream csv(fs::path(out_dir) / "sweep.csv");
  csv << "case";
  for (const auto& f : sweep.factors) csv << "," << f.name;
  for (const auto& n : names) {
    for (const char* k : {"mean", "std", "min", "p25", "median", "p75", "max"}) csv << "," << n << "." << k;
  }
  csv << ",error\n" << std::setprecision(10);
  std::size_t failed = 0;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    csv << c;
    for (std::size_t f = 0; f < sweep.factors.size(); ++f) csv << "," << sweep.factors[f].levels[cases[c].level_index[f]].first;
    for (std::size_t v = 0; v < names.size(); ++v) {
      if (results[c].size() != names.size()) {
        csv << ",,,,,,,";
        continue;
      }
      const Stats& s = results[c][v];
      csv << "," << s.mean << "," << s.stddev << "," << s.min << "," << s.p25 << "," << s.median << "," << s.p75 << "," << s.max;
    }
    csv << "," << (failures[c].empty() ? "" : csv_quoted("failed: " + failures[c])) << "\n";
    if (!failures[c].empty()) {
      ++failed;
      std::cerr << "case " << c << " (" << cases[c].label << ") failed: " << failures[c] << "\n";
    }
  }
  // The box plot shows every case that ran; a failed case keeps its place, marked "failed".
  const bool plotted = failed < cases.size();
  if (plotted) {
    std::string factor_names;
    for (const auto& f : sweep.factors) factor_names += (factor_names.empty() ? "" : "/") + f.name;
    std::vector<std::string> labels;
    for (const auto& c : cases) labels.push_back(c.short_label);
    std::vector<std::vector<plot::BoxSummary>> boxes(cases.size());
    for (std::size_t c = 0; c < cases.size(); ++c) {
      for (const Stats& st : results[c]) boxes[c].push_back({st.min, st.p25, st.median, st.p75, st.max});
    }
    plot::write_box_plot((fs::path(out_dir) / "boxplot.svg").string(), fs::path(path).filename().string(), factor_names,
                         labels, names, boxes);
  }
  if (!quiet) {
    std::cout << "sweep: " << cases.size() << " cases, " << failed << " failed\n"
              << "  " << (fs::path(out_dir) / "sweep.csv").string() << "\n";
    if (plotted) std::cout << "  " << (fs::path(out_dir) / "boxplot.svg").string() << "\n";
    for (std::size_t c = 0; c < cases.size(); ++c) {
      std::cout << "  " << std::left << std::setw(40) << cases[c].label << std::right;
      if (!failures[c].empty()) std::cout << "  failed";
      for (std::size_t v = 0; v < results[c].size(); ++v) {
        std::cout << "  mean " << std::setprecision(4) << results[c][v].mean << " std " << results[c][v].stddev;
      }
      std::cout << "\n";
    }
  }
  return failed == 0 ? 0 : 1;
}

}  // namespace

void add_sweep_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string file, out = "out/sweep";
    int jobs = 0;
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sweep = app.add_subcommand("sweep", "Run a scenario for every combination of factor levels (SWEEP.json) and summarize outputs");
  sweep->add_option("SWEEP", o->file, "Sweep file (JSON; see docs/case_studies.md)")->required();
  sweep->add_option("--out", o->out, "Output folder for sweep.csv and boxplot.svg")->capture_default_str();
  sweep->add_option("--jobs", o->jobs, "Runs in parallel (default: the number of cores)");
  sweep->add_flag("--quiet", o->quiet, "Print nothing but errors");
  sweep->callback([o, &exit_code] {
    try {
      const int jobs = o->jobs > 0 ? o->jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
      exit_code = run_sweep(o->file, o->out, jobs, o->quiet);
    } catch (const Error& e) {
      std::cerr << "marops sweep: " << to_string(e.category()) << ": " << e.what() << "\n";
      exit_code = exit_code_for(e);
    }
  });
}

}  // namespace marops::app
