#include "run_record.hpp"

#include <atomic>
#include <ctime>
#include <filesystem>

#include "marops/config/column_infos.hpp"
#include "marops/config/json_reader.hpp"
#include "marops/core/error.hpp"
#include "marops/core/execution.hpp"

namespace marops::server {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
constexpr const char* scenario_file = "scenario.json";
constexpr const char* results_file = "results.csv";
constexpr const char* commands_file = "commands.jsonl";
constexpr const char* info_file = "run.json";

json read_json(const fs::path& path) { return config::read_json_file(path.string()); }
}  // namespace

std::string make_run_id() {
  static std::atomic<int> counter{0};
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y%m%dT%H%M%SZ", &utc);
  return std::string(text) + "-" + std::to_string(++counter);
}

CommandLog::CommandLog(const std::string& path) : out_(path) {
  if (!out_) throw Error(ErrorCategory::io, "cannot write '" + path + "'");
}

void CommandLog::write(std::int64_t step, const Execution& execution) {
  for (const auto& c : execution.applied_commands()) {
    const json line{{"step", step}, {"variable", c.variable}, {"value", c.real_value}, {"source", c.source}};
    out_ << line.dump() << '\n';
  }
}

void CommandLog::on_step(const Execution& execution) { write(execution.step_count() - 1, execution); }

void CommandLog::on_stop(const Execution& execution) {
  if (execution.failed()) write(execution.step_count(), execution);  // the failed step did not count
  out_.flush();
}

RunRecordWriter::RunRecordWriter(const std::string& runs_dir, const json& resolved_scenario) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    id_ = make_run_id();
    if (!fs::exists(fs::path(runs_dir) / id_)) break;
  }
  directory_ = (fs::path(runs_dir) / id_).string();
  std::error_code ec;
  fs::create_directories(directory_, ec);
  if (ec) throw Error(ErrorCategory::io, "cannot create '" + directory_ + "': " + ec.message());
  std::ofstream(fs::path(directory_) / scenario_file) << resolved_scenario.dump(2) << "\n";
}

std::shared_ptr<Observer> RunRecordWriter::results_recorder(const std::vector<std::string>& patterns, int decimation) const {
  return std::make_shared<CsvRecorder>(run_results_path(directory_), patterns, decimation);
}

void RunRecordWriter::write_column_infos(const System& system, const std::vector<std::string>& patterns) const {
  config::write_column_infos(system, expand_patterns(system, patterns),
                             (fs::path(directory_) / config::column_infos_file).string());
}

std::shared_ptr<Observer> RunRecordWriter::command_log() const {
  return std::make_shared<CommandLog>((fs::path(directory_) / commands_file).string());
}

void RunRecordWriter::finish(const RunInfo& info) const {
  const json j{{"steps", info.steps},
               {"time_s", info.time_s},
               {"scenario", info.scenario},
               {"scenario_file", info.scenario_file},
               {"failed", info.failed},
               {"failure", info.failure ? json(*info.failure) : json(nullptr)}};
  std::ofstream(fs::path(directory_) / info_file) << j.dump(2) << "\n";
}

json read_run_scenario(const std::string& directory) { return read_json(run_scenario_path(directory)); }

std::string run_scenario_path(const std::string& directory) { return (fs::path(directory) / scenario_file).string(); }

RunInfo read_run_info(const std::string& directory) {
  const fs::path path = fs::path(directory) / info_file;
  const json j = read_json(path);
  RunInfo info;
  try {
    info.steps = j.at("steps").get<std::int64_t>();
    info.time_s = j.value("time_s", 0.0);
    info.scenario = j.value("scenario", "");
    info.scenario_file = j.value("scenario_file", "");
    info.failed = j.value("failed", false);
    if (j.contains("failure") && j["failure"].is_string()) info.failure = j["failure"].get<std::string>();
  } catch (const json::exception& e) {
    throw_config(path.string() + ": " + e.what());
  }
  return info;
}

std::vector<LoggedCommand> read_run_commands(const std::string& directory) {
  const fs::path path = fs::path(directory) / commands_file;
  std::ifstream in(path);
  if (!in) throw Error(ErrorCategory::io, "cannot open '" + path.string() + "'");
  std::vector<LoggedCommand> out;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    try {
      const json c = config::parse_json(line, path.string() + ":" + std::to_string(number));
      out.push_back({c.at("step").get<std::int64_t>(), c.at("variable").get<std::string>(), c.at("value").get<double>(),
                     c.value("source", "")});
    } catch (const json::exception& e) {
      throw_config(path.string() + ":" + std::to_string(number) + ": " + e.what());
    }
  }
  return out;
}

std::string run_results_path(const std::string& directory) { return (fs::path(directory) / results_file).string(); }

}  // namespace marops::server
