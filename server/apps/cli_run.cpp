#include "cli_run.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli_common.hpp"
#include "cli_plot.hpp"
#include "plot_columns.hpp"
#include "result_format.hpp"
#include "marops/config/scenario.hpp"
#include "marops/models/register.hpp"

namespace marops::app {

namespace fs = std::filesystem;

namespace {

struct RunOptions {
  std::string scenario;
  std::optional<std::string> duration_s;
  std::optional<std::string> step_s;
  std::optional<std::string> seed;
  std::vector<std::string> sets;
  std::vector<std::string> record;
  std::string out = "out";
  std::string format = "csv";
  std::string realtime;  // "" off; "1" default factor when given without value
  bool realtime_given = false;
  bool quiet = false;
  bool plot = false;
  bool degrees = false;
  bool profile = false;
};

// With --profile: the wall time of the stepping by part, largest first (Execution::profile, step_profile.hpp).
void print_profile(const Execution& e) {
  const StepProfile& p = e.profile();
  std::vector<std::pair<std::string, double>> parts;
  for (std::size_t i = 0; i < p.component_s.size(); ++i) parts.emplace_back(e.system().name(i), p.component_s[i]);
  parts.emplace_back("(transfer)", p.transfer_s);
  parts.emplace_back("(observers)", p.observers_s);
  parts.emplace_back("(commands, events)", p.commands_and_events_s);
  std::stable_sort(parts.begin(), parts.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  const double total = p.total_s();
  std::cout << "  time by component (--profile: wall time of " << p.steps << " steps, " << std::setprecision(3)
            << total << " s)\n";
  for (const auto& [name, s] : parts) {
    std::cout << "    " << std::left << std::setw(18) << name << std::right << std::setw(9) << std::setprecision(3) << s
              << " s " << std::setw(6) << std::setprecision(1) << (total > 0 ? 100.0 * s / total : 0.0) << " %  "
              << std::setprecision(2) << (p.steps > 0 ? 1e6 * s / static_cast<double>(p.steps) : 0.0)
              << " us per step\n";
  }
}

void print_summary(const Scenario& s, const Execution& e, double wall_s, const RealTimePacer* pacer,
                   const std::string& results, std::int64_t rows, bool failed) {
  const double sim_s = to_seconds(e.time() - e.start_time());
  std::cout << (failed ? "run stopped early" : "run complete") << ": " << s.name << "\n"
            << "  simulated time   " << std::fixed << std::setprecision(3) << sim_s << " s (" << e.step_count()
            << " steps of " << to_seconds(e.base_step()) << " s)\n"
            << "  wall time        " << wall_s << " s\n"
            << "  real-time factor " << std::setprecision(1) << (wall_s > 0 ? sim_s / wall_s : 0.0) << "x\n";
  if (pacer) {
    const auto p = pacer->statistics();
    std::cout << std::setprecision(3) << "  pacing           target " << p.target_factor << "x, lateness p50 "
              << p.lateness_p50_s * 1e3 << " ms, p99 " << p.lateness_p99_s * 1e3 << " ms, max " << p.lateness_max_s * 1e3
              << " ms, overruns " << p.overruns << "\n";
  }
  std::cout << "  results          " << results << " (" << rows << " rows)\n";
  bool header = false;
  const System& system = e.system();
  for (std::size_t i = 0; i < system.size(); ++i) {
    const auto stats = system.component(i).statistics();
    if (stats.empty()) continue;
    if (!header) {
      std::cout << "  solver statistics (CVODE)\n";
      header = true;
    }
    std::cout << "    " << std::left << std::setw(18) << system.name(i) << std::right;
    for (const auto& [k, v] : stats) {
      if (k == "last_step_s") {
        std::cout << " " << k << "=" << std::defaultfloat << std::setprecision(3) << v;
      } else {
        std::cout << " " << k << "=" << static_cast<long long>(v);
      }
    }
    std::cout << std::fixed << "\n";
  }
  if (e.profiling()) print_profile(e);
}

int run_scenario(const RunOptions& o) {
  const ResultFormat format = result_format(o.format);
  if (o.plot && format != ResultFormat::csv) throw_usage("--plot reads results.csv: it combines with --format csv only");
  ScenarioOverrides overrides;
  if (o.duration_s) overrides.duration_s = seconds_option("--duration", *o.duration_s);
  if (o.step_s) overrides.base_step_s = seconds_option("--step", *o.step_s);
  if (o.seed) overrides.seed = seed_option("--seed", *o.seed);
  for (const auto& s : o.sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) throw_config("--set expects NAME=VALUE, got '" + s + "'");
    overrides.sets.emplace_back(s.substr(0, eq), s.substr(eq + 1), "--set " + s.substr(0, eq));
  }
  for (const auto& r : o.record) {
    // --record accepts a comma-separated list as well as repeated flags; brackets stay inside names.
    std::string item;
    for (char c : r + ",") {
      if (c == ',') {
        if (!item.empty()) overrides.record.push_back(item);
        item.clear();
      } else {
        item += c;
      }
    }
  }

  Scenario scenario = load_scenario(o.scenario, models::builtin_registry(), overrides);
  if (scenario.duration <= 0) throw_config(o.scenario + ": no duration (set duration_s or pass --duration)");
  check_events_before_end(scenario);
  if (scenario.record_patterns.empty()) scenario.record_patterns.push_back("*");

  const fs::path out(o.out);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw Error(ErrorCategory::io, "cannot create output folder '" + o.out + "': " + ec.message());
  {
    std::ofstream resolved(out / "scenario.json");
    if (!resolved) throw Error(ErrorCategory::io, "cannot write '" + (out / "scenario.json").string() + "'");
    resolved << scenario.resolved.dump(2) << "\n";
  }

  Execution& e = *scenario.execution;
  const RunInfo info{scenario.name, o.scenario, scenario.seed, to_seconds(scenario.start_time),
                     to_seconds(scenario.start_time + scenario.duration)};
  auto recorder = std::make_shared<Recorder>(result_writer(format, (out / results_file(format)).string(), info),
                                             scenario.record_patterns, scenario.record_decimation);
  e.add_observer(recorder);
  // Causality and unit of each recorded column, for marops plot (plot_columns.hpp).
  config::write_column_infos(e.system(), expand_patterns(e.system(), scenario.record_patterns), (out / "variables.json").string());

  std::unique_ptr<RealTimePacer> pacer;
  if (o.realtime_given) {
    double factor = 1.0;
    if (!o.realtime.empty()) {
      try {
        std::size_t used = 0;
        factor = std::stod(o.realtime, &used);
        if (used != o.realtime.size() || !(factor >= 0)) throw std::invalid_argument("x");
      } catch (...) {
        throw_config("--realtime expects a factor >= 0, got '" + o.realtime + "'");
      }
    }
    pacer = std::make_unique<RealTimePacer>(factor);
  }

  // A parameter refused at initialization is a configuration error (exit 2, named where the value was set); nothing
  // has been recorded yet.
  if (o.profile) e.enable_profile();
  initialize_scenario(scenario);
  ProgressBar bar(!o.quiet && stderr_is_terminal());
  const auto wall0 = std::chrono::steady_clock::now();
  int code = 0;
  try {
    e.run_until(scenario.start_time + scenario.duration, pacer.get(), [&](double f) { bar.update(f); });
  } catch (const Error& err) {
    bar.finish();
    e.terminate();
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    std::cerr << "marops run: " << to_string(err.category()) << ": " << err.what() << "\n";
    print_summary(scenario, e, wall_s, pacer.get(), recorder->path(), recorder->rows_written(), true);
    if (recorder->rows_written() > 0) {
      std::cerr << "results up to the failure are kept in " << recorder->path() << "\n";
    } else {
      std::cerr << "no results were recorded before the failure\n";
    }
    return exit_code_for(err);
  }
  bar.finish();
  e.terminate();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (!o.quiet) print_summary(scenario, e, wall_s, pacer.get(), recorder->path(), recorder->rows_written(), false);
  if (o.plot) {
    PlotRequest request;
    request.patterns = scenario.record_patterns;  // what was asked for: a glob plots outputs, a name any column
    request.degrees = o.degrees;
    request.title = scenario.name;
    const PlotReport report = write_svg_plot((out / "results.csv").string(), (out / "plot.svg").string(), request);
    if (!o.quiet) std::cout << "  plot             " << (out / "plot.svg").string() << " (" << describe_plot(report) << ")\n";
  }
  return code;
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "Run a scenario as fast as possible (or paced) and write results");
  run->add_option("SCENARIO", options->scenario, "Scenario file: .json, an SSP 1.0 .ssd or .ssp, or an OSP-IS OspSystemStructure.xml (docs/fmi.md)")->required();
  run->add_option("--duration", options->duration_s,
                  "Simulated duration in s, > 0 (overrides the scenario)");
  run->add_option("--step", options->step_s, "Base step in s, > 0 (overrides the scenario)");
  run->add_option("--seed", options->seed,
                  "Random seed of the environment, an integer from 0 to 2^64 - 1 (overrides the scenario)");
  run->add_option("--set", options->sets,
                  "instance.variable=VALUE: set a parameter or input before initialization (repeatable)");
  run->add_option("--record", options->record,
                  "Variables to record: names or glob patterns (crane.*), comma-separated or repeated; "
                  "replaces the scenario's recording list");
  run->add_option("--out", options->out, "Output folder for results.csv (or results.h5), variables.json and scenario.json")
      ->capture_default_str();
  run->add_option("--format", options->format,
                  std::string("Format of the results: csv (results.csv) or hdf5 (results.h5, docs/results.md)") +
                      (hdf5_available() ? "" : "; this marops was built without HDF5: hdf5 is refused"))
      ->capture_default_str();
  auto* rt = run->add_option("--realtime", options->realtime,
                             "Pace to the wall clock at this real-time factor (default 1 when given without a value; 0 = "
                             "as fast as possible)");
  rt->expected(0, 1);
  run->add_flag("--quiet", options->quiet, "Print nothing but errors");
  run->add_flag("--plot", options->plot,
                "Also write DIR/plot.svg with the recorded variables (up to 16 panels; a glob in the recording list "
                "plots outputs only)");
  run->add_flag("--profile", options->profile,
                "Also print the wall time of the stepping by component (and transfer, observers, commands and "
                "events); the clock is read around each component's step, which costs a little");
  run->add_flag("--deg", options->degrees, "With --plot: show angles (rad, rad/s, rad/s2) in degrees");
  run->callback([options, rt, &exit_code] {
    options->realtime_given = rt->count() > 0;
    exit_code = guarded("run", [&] { return run_scenario(*options); });
  });
}

}  // namespace marops::app
