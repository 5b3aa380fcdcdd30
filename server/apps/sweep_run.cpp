#include "sweep_run.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "marops/config/column_infos.hpp"
#include "marops/config/scenario.hpp"
#include "marops/core/error.hpp"
#include "marops/models/register.hpp"
#include "sweep_statistics.hpp"

namespace marops::app {

namespace fs = std::filesystem;

namespace {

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

// The variables of every statistics entry, expanded in the scenario's system; a name matched twice counts once, under
// the first entry that named it.
SweepLayout layout_of(const Sweep& sweep, const System& system) {
  SweepLayout layout;
  std::map<std::string, bool> seen;
  for (std::size_t k = 0; k < sweep.statistics.size(); ++k) {
    for (auto& name : expand_patterns(system, {sweep.statistics[k].variable})) {
      if (seen[name]) continue;
      seen[name] = true;
      layout.units.push_back(system.variable(system.resolve(name)).unit);
      layout.variables.push_back(std::move(name));
      layout.spec.push_back(k);
    }
  }
  return layout;
}

}  // namespace

std::string kept_run_folder(std::size_t c) { return "runs/case_" + std::to_string(c); }

SweepLayout check_sweep(const Sweep& sweep, const SweepDesign& design) {
  Scenario s = load_scenario(sweep.scenario, models::builtin_registry(), case_overrides(sweep, design, design.cases.front()));
  const SweepLayout layout = layout_of(sweep, s.execution->system());
  if (s.duration <= 0) throw_config(sweep.file + ": the scenario has no duration; set duration_s in the sweep");
  check_events_before_end(s);
  if (!(sweep.statistics_from_s < to_seconds(s.duration))) {
    std::ostringstream what;
    what << sweep.statistics_from_where << ": the statistics window is empty: expected a time before the end of the run ("
         << to_seconds(s.duration) << " s), got " << sweep.statistics_from_s;
    throw_config(what.str());
  }
  initialize_scenario(s);
  s.execution->terminate();
  return layout;
}

CaseResult run_case(const Sweep& sweep, const SweepDesign& design, const SweepLayout& layout, std::size_t c,
                    const std::string& keep_dir) {
  CaseResult result;
  result.done = true;
  try {
    Scenario s = load_scenario(sweep.scenario, models::builtin_registry(), case_overrides(sweep, design, design.cases[c]));
    auto collector = std::make_shared<SampleCollector>(layout.variables, s.start_time + from_seconds(sweep.statistics_from_s));
    s.execution->add_observer(collector);
    if (!keep_dir.empty()) {
      fs::create_directories(keep_dir);
      const auto patterns = s.record_patterns.empty() ? std::vector<std::string>{"*"} : s.record_patterns;  // as marops run
      s.execution->add_observer(std::make_shared<CsvRecorder>((fs::path(keep_dir) / "results.csv").string(), patterns,
                                                              s.record_decimation));
      config::write_column_infos(s.execution->system(), expand_patterns(s.execution->system(), patterns),
                                 (fs::path(keep_dir) / "variables.json").string());
      std::ofstream resolved(fs::path(keep_dir) / "scenario.json");
      if (!resolved) throw Error(ErrorCategory::io, "cannot write '" + (fs::path(keep_dir) / "scenario.json").string() + "'");
      resolved << s.resolved.dump(2) << "\n";
    }
    initialize_scenario(s);
    s.execution->run_until(s.start_time + s.duration);
    s.execution->terminate();
    const double dt = to_seconds(s.base_step);
    const auto& samples = collector->samples();
    for (std::size_t v = 0; v < samples.size(); ++v) {
      if (samples[v].empty()) throw Error(ErrorCategory::usage, "no samples in the statistics window");
      const auto values = statistics_of(samples[v], dt, sweep.statistics[layout.spec[v]]);
      result.values.insert(result.values.end(), values.begin(), values.end());
      result.boxes.push_back(plot::tukey_box(samples[v], max_box_outliers));
    }
  } catch (const std::exception& e) {
    result.values.clear();
    result.boxes.clear();
    result.error = e.what();
  }
  return result;
}

}  // namespace marops::app
