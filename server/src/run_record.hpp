#pragma once
// The run record: one folder runs/<id>/ per run, written by the server (one per loaded scenario and reset) and read
// back by `marops replay`. This module is the only one that knows its layout, so writer and reader agree:
//   scenario.json   the resolved scenario (loadable as it is by load_scenario_json)
//   results.csv     the recorder's output (the scenario's recording variables)
//   commands.jsonl  one line per applied command: {"step":N,"variable":"a.b","value":x,"source":"c1"}, in application
//                   order; step is the step at whose start the command took effect
//   run.json        {"steps","time_s","scenario","scenario_file","failed","failure"} written when the run ends
#include <cstdint>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "marops/core/observer.hpp"
#include "marops/core/system.hpp"

namespace marops::server {

struct RunInfo {
  std::int64_t steps = 0;
  double time_s = 0.0;
  std::string scenario, scenario_file;
  bool failed = false;
  std::optional<std::string> failure;
};

struct LoggedCommand {
  std::int64_t step = 0;
  std::string variable;
  double value = 0.0;
  std::string source;
};

// A fresh run id: UTC time and a counter, e.g. 20261214T041500Z-3.
std::string make_run_id();

// The command log: an observer that writes the commands each step applied (Execution::applied_commands), and those
// of a failed step when the run stops, so a replay reproduces the failure.
class CommandLog : public Observer {
 public:
  explicit CommandLog(const std::string& path);
  void on_start(const Execution&) override {}
  void on_step(const Execution& execution) override;
  void on_stop(const Execution& execution) override;

 private:
  void write(std::int64_t step, const Execution& execution);
  std::ofstream out_;
};

class RunRecordWriter {
 public:
  // Creates runs_dir/<fresh id>/ and writes scenario.json. Throws Error(io) when the folder cannot be made.
  RunRecordWriter(const std::string& runs_dir, const nlohmann::json& resolved_scenario);
  const std::string& id() const { return id_; }
  const std::string& directory() const { return directory_; }
  // The observers that write results.csv and commands.jsonl.
  std::shared_ptr<Observer> results_recorder(const std::vector<std::string>& patterns, int decimation) const;
  std::shared_ptr<Observer> command_log() const;
  // Writes variables.json (the recorded columns' causality and unit, marops/config/column_infos.hpp) for marops plot.
  void write_column_infos(const System& system, const std::vector<std::string>& patterns) const;
  void finish(const RunInfo& info) const;  // writes run.json

 private:
  std::string id_, directory_;
};

// Readers (throw Error(io) for a missing file, Error(config) naming file and line for a malformed one).
nlohmann::json read_run_scenario(const std::string& directory);
RunInfo read_run_info(const std::string& directory);
std::vector<LoggedCommand> read_run_commands(const std::string& directory);  // in application order
std::string run_results_path(const std::string& directory);
std::string run_scenario_path(const std::string& directory);

}  // namespace marops::server
