#include "sim_host.hpp"

#include <chrono>
#include <filesystem>

#include "hull_json.hpp"
#include "marops/core/error.hpp"
#include "marops/models/register.hpp"
#include "run_record.hpp"

namespace marops::server {

namespace fs = std::filesystem;
using protocol::ErrorCode;
using protocol::ProtocolError;
using protocol::SimCommand;
using protocol::SimState;

// One execution with its observers (last values, alarms) and its run record.
struct SimulationHost::Run {
  Scenario scenario;
  std::shared_ptr<const LoadedScenario> loaded;
  std::shared_ptr<LastValueObserver> values;
  std::shared_ptr<AlarmMonitor> alarms;
  std::unique_ptr<RunRecordWriter> record;
  bool failed = false;
  std::string failure;
};

SimulationHost::SimulationHost(HostOptions options) : options_(std::move(options)), pacer_(options_.rtf) {}

SimulationHost::~SimulationHost() { stop(); }

const ComponentRegistry& SimulationHost::registry() const {
  return options_.registry ? *options_.registry : models::builtin_registry();
}

std::optional<std::string> SimulationHost::resolve_scenario_name(const std::string& name) const {
  if (!protocol::is_safe_scenario_name(name) || options_.scenarios_dir.empty()) return std::nullopt;
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(options_.scenarios_dir, ec);
  if (ec) return std::nullopt;
  for (const std::string& candidate : {name, name + ".json"}) {
    const fs::path p = fs::weakly_canonical(root / candidate, ec);
    if (ec || !fs::is_regular_file(p, ec)) continue;
    // Still inside the folder after resolving symbolic links.
    const auto rel = p.lexically_relative(root);
    if (rel.empty() || *rel.begin() == "..") continue;
    if (p.extension() != ".json") continue;
    return p.string();
  }
  return std::nullopt;
}

void SimulationHost::begin_run(Scenario scenario, const std::string& file) {
  auto run = std::make_unique<Run>();
  run->scenario = std::move(scenario);
  Execution& execution = *run->scenario.execution;
  auto loaded = std::make_shared<LoadedScenario>();
  loaded->generation = generation_ + 1;
  try {
    loaded->catalogue = protocol::Catalogue(execution.system(), run->scenario.operator_inputs, run->scenario.environment);
  } catch (const protocol::ProtocolError& e) {
    throw_config(file + ": /environment/" + e.field() + ": " + e.what());  // the loader checks names first
  }
  loaded->info.name = run->scenario.name;
  loaded->info.file = file;
  loaded->info.description = run->scenario.description;
  loaded->info.base_step_s = to_seconds(execution.base_step());
  loaded->hull_json = encode_hull_json(run->scenario.hull, run->scenario.name);
  std::vector<std::string> names;
  names.reserve(loaded->catalogue.variables().size());
  for (const auto& v : loaded->catalogue.variables()) names.push_back(v.name);
  run->values = std::make_shared<LastValueObserver>(std::move(names));
  run->alarms = std::make_shared<AlarmMonitor>(run->scenario.alarms);
  execution.add_observer(run->values);
  execution.add_observer(run->alarms);
  if (!options_.runs_dir.empty()) {
    run->record = std::make_unique<RunRecordWriter>(options_.runs_dir, run->scenario.resolved);
    loaded->info.run_id = run->record->id();
    execution.add_observer(run->record->results_recorder(run->scenario.record_patterns, run->scenario.record_decimation));
    run->record->write_column_infos(execution.system(), run->scenario.record_patterns);
    execution.add_observer(run->record->command_log());
  }
  execution.use_inbox(inbox_);
  initialize_scenario(run->scenario);  // throws: the caller keeps the previous run
  generation_ = loaded->generation;
  inbox_->open(generation_);  // set-points checked against the previous scenario are refused from here on
  run->loaded = loaded;
  run_ = std::move(run);
  scenario_file_ = file;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    scenario_ = loaded;
    values_ = run_->values;
  }
  if (on_scenario_) on_scenario_(loaded);
}

void SimulationHost::end_run() {
  if (!run_) return;
  Execution& execution = *run_->scenario.execution;
  execution.terminate();  // flushes the recorder and the command log
  if (run_->record) {
    RunInfo info;
    info.steps = execution.step_count();
    info.time_s = to_seconds(execution.time());
    info.scenario = run_->loaded->info.name;
    info.scenario_file = run_->loaded->info.file;
    info.failed = run_->failed;
    if (run_->failed) info.failure = run_->failure;
    run_->record->finish(info);
  }
  run_.reset();
}

void SimulationHost::load_initial(const std::string& path) {
  if (started_) throw_usage("load_initial after start");
  begin_run(load_scenario(path, registry()), path);
  publish_state();
}

std::shared_ptr<const LoadedScenario> SimulationHost::scenario() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return scenario_;
}

std::shared_ptr<const LastValueObserver::Snapshot> SimulationHost::latest_frame() const {
  std::shared_ptr<const LastValueObserver> values;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    values = values_;
  }
  return values ? values->latest() : nullptr;
}

HostStatus SimulationHost::status() const {
  HostStatus s;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    s = status_;
  }
  s.time = time_.load(std::memory_order_relaxed);
  s.step = step_.load(std::memory_order_relaxed);
  s.pacer = pacer_.statistics();  // thread-safe in the pacer
  return s;
}

void SimulationHost::request(const SimCommand& command, Done done) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    requests_.emplace_back(command, std::move(done));
  }
  wake_.notify_one();
}

void SimulationHost::publish_state() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (run_) {
      const Execution& e = *run_->scenario.execution;
      time_.store(e.time(), std::memory_order_relaxed);
      step_.store(e.step_count(), std::memory_order_relaxed);
      status_.scenario = run_->loaded->info.name;
      status_.run_id = run_->loaded->info.run_id;
      status_.state = run_->failed ? SimState::failed : (paused_ ? SimState::paused : SimState::running);
      status_.failure = run_->failed ? std::optional<std::string>(run_->failure) : std::nullopt;
    }
  }
  if (on_state_) on_state_();
}

void SimulationHost::start(bool paused) {
  if (started_) return;
  if (!run_) throw_usage("SimulationHost::start without a scenario");
  started_ = true;
  paused_ = paused;
  publish_state();
  thread_ = std::thread([this, paused] { thread_main(paused); });
}

void SimulationHost::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_requested_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  end_run();
}

void SimulationHost::step_once() {
  Execution& execution = *run_->scenario.execution;
  try {
    execution.step();  // drains the inbox: set-points take effect at this step boundary
  } catch (const std::exception& e) {
    run_->failed = true;
    run_->failure = execution.failure_message().empty() ? e.what() : execution.failure_message();
    publish_state();
    return;
  }
  publish_frame();
}

void SimulationHost::publish_frame() {
  auto frame = std::make_shared<Frame>();
  frame->generation = run_->loaded->generation;
  frame->values = run_->values->latest();
  run_->alarms->take_events(frame->alarms);
  time_.store(frame->values->time, std::memory_order_relaxed);  // the status' clock, without a lock per step
  step_.store(frame->values->step, std::memory_order_relaxed);
  if (on_frame_) on_frame_(frame);
}

void SimulationHost::handle(const SimCommand& command, const Done& done) {
  const std::optional<ProtocolError> result = apply(command);
  publish_state();  // before the answer: a client that asks for the status after the ack sees the new state
  if (done) done(result);
}

std::optional<ProtocolError> SimulationHost::apply(const SimCommand& command) {
  Execution& execution = *run_->scenario.execution;
  switch (command.kind) {
    case SimCommand::Kind::pause:
      if (!paused_) {
        paused_ = true;
        pacer_.pause();
      }
      break;
    case SimCommand::Kind::resume:
      if (run_->failed) {
        return ProtocolError(ErrorCode::sim_failed, "the run failed: " + run_->failure + "; reset or load a scenario");
      }
      if (paused_) {
        paused_ = false;
        pacer_.resume(execution.time());
      }
      break;
    case SimCommand::Kind::step:
      if (run_->failed) {
        return ProtocolError(ErrorCode::sim_failed, "the run failed: " + run_->failure + "; reset or load a scenario");
      }
      if (!paused_) {
        return ProtocolError(ErrorCode::bad_message, "single steps are only possible while paused", "command");
      }
      for (std::int64_t i = 0; i < command.steps && !run_->failed; ++i) step_once();
      break;
    case SimCommand::Kind::set_rtf:
      pacer_.set_target_factor(command.rtf, execution.time());
      if (paused_) pacer_.pause();
      break;
    case SimCommand::Kind::reset:
    case SimCommand::Kind::load: {
      std::string file = scenario_file_;
      if (command.kind == SimCommand::Kind::load) {
        const auto resolved = resolve_scenario_name(command.scenario);
        if (!resolved) {
          return ProtocolError(ErrorCode::scenario_not_found,
                               "no scenario '" + command.scenario + "' in the scenarios folder", "scenario");
        }
        file = *resolved;
      }
      Scenario next;
      try {
        next = load_scenario(file, registry());
      } catch (const std::exception& e) {
        return ProtocolError(ErrorCode::scenario_invalid, e.what(), command.kind == SimCommand::Kind::load ? "scenario" : "");
      }
      end_run();
      try {
        begin_run(std::move(next), file);
      } catch (const std::exception& e) {
        // Initialization failed: try to come back to the previous scenario so the server always has a run.
        std::string message = e.what();
        try {
          begin_run(load_scenario(scenario_file_, registry()), scenario_file_);
        } catch (const std::exception&) {
        }
        if (!run_) throw;  // nothing to run at all: the thread ends (reported by the caller)
        return ProtocolError(ErrorCode::scenario_invalid, message, "scenario");
      }
      pacer_.start(run_->scenario.execution->time());
      if (paused_) pacer_.pause();
      break;
    }
  }
  return std::nullopt;
}

void SimulationHost::thread_main(bool paused) {
  pacer_.start(run_->scenario.execution->time());
  if (paused) pacer_.pause();
  std::vector<std::pair<SimCommand, Done>> requests;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      if (stop_requested_) break;
      if (paused_ || run_->failed) {
        wake_.wait_for(lock, std::chrono::milliseconds(50), [&] { return stop_requested_ || !requests_.empty(); });
        if (stop_requested_) break;
      }
      requests.swap(requests_);
    }
    for (const auto& [command, done] : requests) handle(command, done);
    requests.clear();
    if (paused_ || run_->failed) continue;
    step_once();
    if (!run_->failed) pacer_.wait_until(run_->scenario.execution->time());
  }
}

}  // namespace marops::server
