#include "cli_run.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli_common.hpp"
#include "cli_plot.hpp"
#include "marops/config/scenario.hpp"
#include "marops/models/register.hpp"

namespace marops::app {

namespace fs = std::filesystem;

namespace {

struct RunOptions {
  std::string scenario;
  std::optional<double> duration_s;
  std::optional<double> step_s;
  std::optional<std::uint64_t> seed;
  std::vector<std::string> sets;
  std::vector<std::string> record;
  std::string out = "out";
  std::string realtime;  // "" off; "1" default factor when given without value
  bool realtime_given = false;
  bool quiet = false;
  bool plot = false;
};

void print_summary(const Scenario& s, const Execution& e, double wall_s, const RealTimePacer* pacer, const fs::path& out,
                   std::int64_t rows, bool failed) {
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
  std::cout << "  results          " << (out / "results.csv").string() << " (" << rows << " rows)\n";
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
}

int run_scenario(const RunOptions& o) {
  ScenarioOverrides overrides;
  overrides.duration_s = o.duration_s;
  overrides.base_step_s = o.step_s;
  overrides.seed = o.seed;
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
  auto recorder = std::make_shared<CsvRecorder>((out / "results.csv").string(), scenario.record_patterns,
                                                scenario.record_decimation);
  e.add_observer(recorder);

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

  ProgressBar bar(!o.quiet && stderr_is_terminal());
  const auto wall0 = std::chrono::steady_clock::now();
  int code = 0;
  try {
    e.initialize();
    e.run_until(scenario.start_time + scenario.duration, pacer.get(), [&](double f) { bar.update(f); });
  } catch (const Error& err) {
    bar.finish();
    e.terminate();
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    std::cerr << "marops run: " << to_string(err.category()) << ": " << err.what() << "\n";
    print_summary(scenario, e, wall_s, pacer.get(), out, recorder->rows_written(), true);
    std::cerr << "results up to the failure are kept in " << (out / "results.csv").string() << "\n";
    return exit_code_for(err);
  }
  bar.finish();
  e.terminate();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (!o.quiet) print_summary(scenario, e, wall_s, pacer.get(), out, recorder->rows_written(), false);
  if (o.plot) {
    const int panels = write_svg_plot((out / "results.csv").string(), {}, (out / "plot.svg").string(), scenario.name);
    if (!o.quiet) std::cout << "  plot             " << (out / "plot.svg").string() << " (" << panels << " panels)\n";
  }
  return code;
}

std::string quote_if_needed(const std::string& s) { return s.empty() ? "-" : s; }

int inspect_scenario(const std::string& path) {
  Scenario scenario = load_scenario(path, models::builtin_registry());
  const System& system = scenario.execution->system();
  std::cout << "scenario " << scenario.name << " (" << path << ")\n"
            << "  base step " << to_seconds(scenario.base_step) << " s, duration " << to_seconds(scenario.duration)
            << " s, seed " << scenario.seed << ", " << system.size() << " instances, " << system.connections().size()
            << " connections\n";
  if (!scenario.description.empty()) std::cout << "  " << scenario.description << "\n";
  std::cout << "  conventions: SI units (m, s, rad, N, kg); directions of waves, wind and current are 'coming from',\n"
               "  clockwise from north, in rad; body axes x forward, y starboard, z down.\n";
  for (std::size_t i = 0; i < system.size(); ++i) {
    const auto& d = system.component(i).description();
    std::cout << "\n" << system.name(i) << " : " << d.type_name << " (steps every " << system.step_multiple(i)
              << " base step" << (system.step_multiple(i) > 1 ? "s" : "") << ")";
    if (!d.description.empty()) std::cout << " - " << d.description;
    std::cout << "\n";
    std::cout << "  " << std::left << std::setw(52) << "variable" << std::setw(10) << "causality" << std::setw(8)
              << "type" << std::setw(9) << "unit" << std::setw(14) << "value" << "description [range]\n";
    for (const auto& v : d.variables) {
      // The value after the scenario's parameters and --set were applied (the start value of this run).
      std::string start;
      const Component& c = system.component(i);
      std::ostringstream s;
      s << std::setprecision(6);
      switch (v.type) {
        case VariableType::string: {
          std::string text;
          c.get_string(&v.reference, 1, &text);
          s << '"' << text << '"';
          break;
        }
        case VariableType::boolean: {
          bool b = false;
          c.get_boolean(&v.reference, 1, &b);
          s << (b ? "true" : "false");
          break;
        }
        case VariableType::integer: {
          std::int64_t k = 0;
          c.get_integer(&v.reference, 1, &k);
          s << k;
          break;
        }
        case VariableType::real: {
          double x = 0;
          c.get_real(&v.reference, 1, &x);
          s << x;
          break;
        }
      }
      start = s.str();
      std::string range;
      if (v.min || v.max) {
        std::ostringstream r;
        r << std::setprecision(6) << " [";
        if (v.min) r << *v.min; else r << "-inf";
        r << ", ";
        if (v.max) r << *v.max; else r << "inf";
        r << "]";
        range = r.str();
      }
      std::cout << "  " << std::left << std::setw(52) << v.name << std::setw(10) << to_string(v.causality) << std::setw(8)
                << to_string(v.type) << std::setw(9) << quote_if_needed(v.unit) << std::setw(14) << start
                << v.description << range << "\n";
    }
  }
  if (!scenario.operator_inputs.empty()) {
    std::cout << "\noperator inputs:";
    for (const auto& p : scenario.operator_inputs) std::cout << " " << p;
    std::cout << "\n";
  }
  if (!scenario.environment.empty()) {
    std::cout << "environment:";
    const char* separator = " ";
    for (const auto& b : scenario.environment) {
      std::cout << separator << b.field << " -> " << b.variable;
      separator = ", ";
    }
    std::cout << "\n";
  }
  if (!scenario.alarms.empty()) {
    std::cout << "alarms:";
    for (const auto& a : scenario.alarms) std::cout << " " << a.name;
    std::cout << "\n";
  }
  return 0;
}

template <class F>
int guarded(const char* command, F&& f) {
  try {
    return f();
  } catch (const Error& e) {
    std::cerr << "marops " << command << ": " << to_string(e.category()) << ": " << e.what() << "\n";
    return exit_code_for(e);
  } catch (const std::exception& e) {
    std::cerr << "marops " << command << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "Run a scenario as fast as possible (or paced) and write results");
  run->add_option("SCENARIO", options->scenario, "Scenario file (JSON)")->required();
  run->add_option("--duration", options->duration_s, "Simulated duration in s (overrides the scenario)")
      ->check(CLI::PositiveNumber);
  run->add_option("--step", options->step_s, "Base step in s (overrides the scenario)")->check(CLI::PositiveNumber);
  run->add_option("--seed", options->seed, "Random seed of the environment (overrides the scenario)");
  run->add_option("--set", options->sets,
                  "instance.variable=VALUE: set a parameter or input before initialization (repeatable)");
  run->add_option("--record", options->record,
                  "Variables to record: names or glob patterns (crane.*), comma-separated or repeated; "
                  "replaces the scenario's recording list");
  run->add_option("--out", options->out, "Output folder for results.csv and scenario.json")->capture_default_str();
  auto* rt = run->add_option("--realtime", options->realtime,
                             "Pace to the wall clock at this real-time factor (default 1 when given without a value; 0 = "
                             "as fast as possible)");
  rt->expected(0, 1);
  run->add_flag("--quiet", options->quiet, "Print nothing but errors");
  run->add_flag("--plot", options->plot, "Also write DIR/plot.svg with the recorded variables (up to 16 panels)");
  run->callback([options, rt, &exit_code] {
    options->realtime_given = rt->count() > 0;
    exit_code = guarded("run", [&] { return run_scenario(*options); });
  });
}

void add_inspect_command(CLI::App& app, int& exit_code) {
  auto path = std::make_shared<std::string>();
  CLI::App* inspect = app.add_subcommand("inspect", "List every instance of a scenario with its variables");
  inspect->add_option("SCENARIO", *path, "Scenario file (JSON)")->required();
  inspect->callback([path, &exit_code] { exit_code = guarded("inspect", [&] { return inspect_scenario(*path); }); });
}

}  // namespace marops::app
