#include "sim_host.hpp"

#include <pthread.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "hull_json.hpp"
#include "marops/core/error.hpp"
#include "marops/models/register.hpp"
#include "realtime.hpp"
#include "run_record.hpp"

namespace marops::server {

namespace fs = std::filesystem;
using protocol::ErrorCode;
using protocol::ProtocolError;
using protocol::SimCommand;
using protocol::SimState;

namespace {

// The server outlives every client, model and FMU: an FMU component that names no "isolation" runs in a child
// process here (docs/fmi.md), so that its crash or hang fails the run and not the server.
Scenario load_served(const std::string& path, const ComponentRegistry& registry) {
  ScenarioOverrides overrides;
  overrides.isolate_fmus = true;
  return load_scenario(path, registry, overrides);
}

}  // namespace

// One execution with its alarm observer, its run record and the reader of the catalogue values each frame carries.
struct SimulationHost::Run {
  Scenario scenario;
  std::shared_ptr<const LoadedScenario> loaded;
  std::vector<std::string> names;  // the catalogue's variables, in order
  VariableReader values;
  std::shared_ptr<AlarmMonitor> alarms;
  std::unique_ptr<RunRecordWriter> record;
  bool failed = false;
  std::string failure;
};

SimulationHost::SimulationHost(HostOptions options)
    : options_(std::move(options)), pacer_(PacerOptions{options_.rtf, std::chrono::milliseconds(1), options_.spin, nullptr}) {}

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
  loaded->hull = run->scenario.hull;
  loaded->crane = run->scenario.crane;
  run->names.reserve(loaded->catalogue.variables().size());
  for (const auto& v : loaded->catalogue.variables()) run->names.push_back(v.name);
  run->alarms = std::make_shared<AlarmMonitor>(run->scenario.alarms);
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
  run->values = VariableReader(execution.system(), run->names);
  frames_.reserve(run->names.size());
  generation_ = loaded->generation;
  inbox_->open(generation_);  // set-points checked against the previous scenario are refused from here on
  run->loaded = loaded;
  run_ = std::move(run);
  scenario_file_ = file;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    scenario_ = loaded;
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
  begin_run(load_served(path, registry()), path);
  publish_state();
}

std::shared_ptr<const LoadedScenario> SimulationHost::scenario() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return scenario_;
}

HostStatus SimulationHost::status() const {
  HostStatus s;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    s = status_;
  }
  s.time = time_.load(std::memory_order_relaxed);
  s.step = step_.load(std::memory_order_relaxed);
  s.pacer = pacer_.statistics();  // lock-free in the pacer
  s.frames_dropped = frames_.dropped();
  s.contended_drains = inbox_->contended_drains();
  s.realtime = realtime_.load(std::memory_order_relaxed);
  return s;
}

void SimulationHost::request(const SimCommand& command, Done done) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    requests_.emplace_back(command, std::move(done));
    attention_.store(true, std::memory_order_release);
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
    attention_.store(true, std::memory_order_release);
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
  const Execution& execution = *run_->scenario.execution;
  time_.store(execution.time(), std::memory_order_relaxed);  // the status' clock, without a lock per step
  step_.store(execution.step_count(), std::memory_order_relaxed);
  Frame* frame = frames_.begin_write();
  if (!frame) return;  // the network thread is a ring behind: dropped (the alarm events wait for the next frame)
  frame->generation = run_->loaded->generation;
  frame->time = execution.time();
  frame->step = execution.step_count();
  frame->values.resize(run_->values.size());  // within the capacity reserved at the load: no allocation
  run_->values.read(execution.system(), frame->values.data());
  run_->alarms->take_events(frame->alarms);   // swaps buffers: no allocation without events
  frames_.commit();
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
        next = load_served(file, registry());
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
          begin_run(load_served(scenario_file_, registry()), scenario_file_);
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
  set_thread_name("marops-step");
  if (options_.rt_priority != 0) {
    const RealtimeOutcome rt = apply_realtime(options_.rt_priority, system_realtime_calls());
    realtime_.store(rt.fifo, std::memory_order_relaxed);
    if (options_.log) {
      options_.log(rt.message);
    } else {
      std::cerr << rt.message << "\n";
    }
  }
  pacer_.start(run_->scenario.execution->time());
  if (paused) pacer_.pause();
  std::vector<std::pair<SimCommand, Done>> requests;
  for (;;) {
    // The lock only when something asked for attention (a request, a stop) or nothing runs: a running step takes none.
    if (paused_ || run_->failed || attention_.load(std::memory_order_acquire)) {
      std::unique_lock<std::mutex> lock(mutex_);
      if (stop_requested_) break;
      if (paused_ || run_->failed) {
        wake_.wait_for(lock, std::chrono::milliseconds(50), [&] { return stop_requested_ || !requests_.empty(); });
        if (stop_requested_) break;
      }
      requests.swap(requests_);
      attention_.store(false, std::memory_order_relaxed);  // set again under this lock by the next request
    }
    for (const auto& [command, done] : requests) handle(command, done);
    requests.clear();
    if (paused_ || run_->failed) continue;
    step_once();
    if (!run_->failed) pacer_.wait_until(run_->scenario.execution->time());
  }
}

}  // namespace marops::server
