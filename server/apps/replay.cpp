#include "replay.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "marops/core/error.hpp"
#include "marops/core/observer.hpp"
#include "marops/config/scenario.hpp"
#include "marops/models/register.hpp"
#include "run_record.hpp"

namespace marops::app {

namespace fs = std::filesystem;

namespace {

// First differing line of two files, or empty when identical.
std::string first_difference(const fs::path& a, const fs::path& b) {
  std::ifstream fa(a), fb(b);
  if (!fa) return "cannot open " + a.string();
  if (!fb) return "cannot open " + b.string();
  std::string la, lb;
  for (std::size_t line = 1;; ++line) {
    const bool ga = static_cast<bool>(std::getline(fa, la));
    const bool gb = static_cast<bool>(std::getline(fb, lb));
    if (!ga && !gb) return {};
    if (ga != gb || la != lb) {
      return "line " + std::to_string(line) + ": '" + (ga ? la : std::string("<end>")) + "' vs '" +
             (gb ? lb : std::string("<end>")) + "'";
    }
  }
}

}  // namespace

ReplayResult replay_run(const ReplayOptions& options) {
  const fs::path dir(options.run_dir);
  Scenario scenario = load_scenario_json(server::read_run_scenario(options.run_dir), server::run_scenario_path(options.run_dir),
                                         models::builtin_registry());
  Execution& execution = *scenario.execution;

  ReplayResult result;
  bool session_failed = false;
  if (options.steps) {
    result.steps = *options.steps;
  } else {
    const server::RunInfo run = server::read_run_info(options.run_dir);
    result.steps = run.steps;
    session_failed = run.failed;
  }

  std::vector<server::LoggedCommand> commands = server::read_run_commands(options.run_dir);
  // The log is in application order already; keep that order within a step.
  std::stable_sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.step < b.step; });
  result.commands = commands.size();

  result.output = options.output.empty() ? (dir / "replay.csv").string() : options.output;
  execution.add_observer(std::make_shared<CsvRecorder>(result.output, scenario.record_patterns, scenario.record_decimation));
  initialize_scenario(scenario);
  std::size_t next = 0;
  const auto push_due = [&] {
    while (next < commands.size() && commands[next].step == execution.step_count()) {
      Command c;
      c.variable = commands[next].variable;
      c.target = execution.system().resolve(c.variable);
      c.real_value = commands[next].value;
      c.source = "replay";
      execution.commands().push(std::move(c));
      ++next;
    }
  };
  try {
    while (execution.step_count() < result.steps) {
      push_due();
      execution.step();
    }
    if (session_failed) {
      // The session's run failed in the step after the last one counted: reproduce it.
      push_due();
      execution.step();
    }
  } catch (const Error&) {
    result.failed = true;
  }
  execution.terminate();
  const fs::path recorded = server::run_results_path(options.run_dir);
  if (options.compare && fs::exists(recorded)) {
    result.difference = first_difference(recorded, result.output);
    result.identical = result.difference.empty();
  }
  return result;
}

}  // namespace marops::app
