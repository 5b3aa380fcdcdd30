#include "replay.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "marops/core/error.hpp"
#include "marops/core/observer.hpp"
#include "marops/config/scenario.hpp"
#include "marops/models/register.hpp"

namespace marops::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json read_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw Error(ErrorCategory::io, "cannot open '" + path.string() + "'");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw_config(path.string() + ": invalid JSON: " + e.what());
  }
}

struct LoggedCommand {
  std::int64_t step;
  std::string variable;
  double value;
};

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
  json document = read_json(dir / "scenario.json");
  // The resolved scenario has its parameter sets merged in; the loader does not know the provenance key.
  if (document.contains("components") && document["components"].is_array()) {
    for (auto& c : document["components"]) c.erase("parameter_set_resolved_from");
  }
  Scenario scenario = load_scenario_json(document, (dir / "scenario.json").string(), models::builtin_registry());
  Execution& execution = *scenario.execution;

  ReplayResult result;
  bool session_failed = false;
  if (options.steps) {
    result.steps = *options.steps;
  } else {
    const json run = read_json(dir / "run.json");
    if (!run.contains("steps") || !run["steps"].is_number_integer()) throw_config((dir / "run.json").string() + ": missing \"steps\"");
    result.steps = run["steps"].get<std::int64_t>();
    session_failed = run.value("failed", false);
  }

  std::vector<LoggedCommand> commands;
  {
    std::ifstream in(dir / "commands.jsonl");
    if (!in) throw Error(ErrorCategory::io, "cannot open '" + (dir / "commands.jsonl").string() + "'");
    std::string line;
    std::size_t number = 0;
    while (std::getline(in, line)) {
      ++number;
      if (line.empty()) continue;
      try {
        const json c = json::parse(line);
        commands.push_back({c.at("step").get<std::int64_t>(), c.at("variable").get<std::string>(), c.at("value").get<double>()});
      } catch (const json::exception& e) {
        throw_config((dir / "commands.jsonl").string() + ":" + std::to_string(number) + ": " + e.what());
      }
    }
  }
  // The log is in application order already; keep that order within a step.
  std::stable_sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.step < b.step; });
  result.commands = commands.size();

  result.output = options.output.empty() ? (dir / "replay.csv").string() : options.output;
  execution.add_observer(std::make_shared<CsvRecorder>(result.output, scenario.record_patterns, scenario.record_decimation));
  execution.initialize();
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
  if (options.compare && fs::exists(dir / "results.csv")) {
    result.difference = first_difference(dir / "results.csv", result.output);
    result.identical = result.difference.empty();
  }
  return result;
}

}  // namespace marops::app
