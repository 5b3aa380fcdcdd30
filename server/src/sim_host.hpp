#pragma once
// The simulation side of the server: one thread that owns the Execution, paced to the wall clock by the core's
// RealTimePacer. The network thread reaches it only through
//   - inbox(): the one command inbox every execution of this host drains at its step boundaries; pushes are tagged
//     with the scenario generation they were validated against (stale ones are refused);
//   - request(): simulation control (pause, resume, step, reset, set_rtf, load), answered by a callback on the
//     simulation thread;
// and it reads back the frames the host publishes into its frame ring (frame_ring.hpp: all catalogue values after a
// step, with the alarm events of that step), the loaded scenario (catalogue, info) and a status snapshot. Once a run
// is loaded, the stepping loop neither allocates nor waits for a lock per step: it reads the values straight into a
// ring slot, wakes the network thread through an eventfd, checks for requests with an atomic flag, and drains the
// command inbox with a try-lock (docs/pacing.md). Each loaded
// scenario, and each reset, is one run recorded by the run record (run_record.hpp). A model fault puts the host in the
// failed state (visible in the status) until a reset or a load; the host itself keeps running.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "alarms.hpp"
#include "frame_ring.hpp"
#include "marops/core/command.hpp"
#include "marops/core/observer.hpp"
#include "marops/core/pacer.hpp"
#include "marops/config/scenario.hpp"
#include "marops/protocol/catalogue.hpp"
#include "marops/protocol/client_messages.hpp"
#include "marops/protocol/server_messages.hpp"

namespace marops::server {

// What the network thread knows of a loaded scenario. Immutable once published.
struct LoadedScenario {
  std::uint64_t generation = 0;
  protocol::ScenarioInfo info;
  protocol::Catalogue catalogue;
  std::string hull_json;  // the body of GET /hull.json (hull_json.hpp), encoded once at load
  std::optional<SceneHull> hull;  // the same hull (scene.hull), for the Foxglove scene (foxglove_scene.hpp)
  std::optional<SceneCrane> crane;  // scene.crane: the crane the Foxglove frames and scene draw
};


struct HostOptions {
  std::string scenarios_dir;     // `sim load NAME` resolves NAME(.json) inside it, never outside
  std::string runs_dir = "runs";  // empty: record nothing
  double rtf = 1.0;
  std::chrono::nanoseconds spin{0};  // the pacer's spin budget (pacer.hpp)
  int rt_priority = 0;               // SCHED_FIFO priority of the stepping thread (realtime.hpp); 0: normal
  std::function<void(const std::string&)> log;  // where the one real-time scheduling line goes; empty: std::cerr
  const ComponentRegistry* registry = nullptr;  // component types; nullptr: models::builtin_registry()
};

struct HostStatus {
  protocol::SimState state = protocol::SimState::running;
  time_ns time = 0;
  std::int64_t step = 0;
  std::string scenario, run_id;
  PacerStatistics pacer;
  std::uint64_t frames_dropped = 0;  // frames not published because the network thread was a whole ring behind
  std::int64_t contended_drains = 0;  // step boundaries whose inbox drain found the lock held (commands waited a step)
  bool realtime = false;             // the stepping thread runs SCHED_FIFO
  std::optional<std::string> failure;
};

class SimulationHost {
 public:
  using Done = std::function<void(const std::optional<protocol::ProtocolError>&)>;

  explicit SimulationHost(HostOptions options);
  ~SimulationHost();
  SimulationHost(const SimulationHost&) = delete;
  SimulationHost& operator=(const SimulationHost&) = delete;

  // Loads the first scenario (a file path) before start(); throws marops::Error like load_scenario.
  void load_initial(const std::string& path);
  // Called on the simulation thread after each load/reset with the scenario; after each change of state. Set before
  // start(). Each step's frame goes to frames() instead.
  void set_scenario_listener(std::function<void(std::shared_ptr<const LoadedScenario>)> f) { on_scenario_ = std::move(f); }
  void set_state_listener(std::function<void()> f) { on_state_ = std::move(f); }

  void start(bool paused = false);
  // Stops the thread, finishes the run (flushes results, writes run.json). Idempotent.
  void stop();

  std::shared_ptr<const LoadedScenario> scenario() const;
  HostStatus status() const;
  // The frames of every step, for one consumer (the network thread).
  FrameRing& frames() { return frames_; }

  // Where set-points go (thread-safe); its generation is the current scenario's.
  CommandInbox& inbox() { return *inbox_; }
  void request(const protocol::SimCommand& command, Done done);

  // The path `name` designates inside scenarios_dir, or nullopt when unsafe or missing.
  std::optional<std::string> resolve_scenario_name(const std::string& name) const;

 private:
  struct Run;  // one execution and its run folder
  void thread_main(bool paused);
  void handle(const protocol::SimCommand& command, const Done& done);
  std::optional<protocol::ProtocolError> apply(const protocol::SimCommand& command);
  void step_once();
  void begin_run(Scenario scenario, const std::string& file);
  void end_run();
  void publish_frame();
  void publish_state();
  const ComponentRegistry& registry() const;

  HostOptions options_;
  std::function<void(std::shared_ptr<const LoadedScenario>)> on_scenario_;
  std::function<void()> on_state_;

  // Simulation-thread state.
  std::unique_ptr<Run> run_;
  std::string scenario_file_;
  RealTimePacer pacer_;
  bool paused_ = false;
  std::uint64_t generation_ = 0;
  std::shared_ptr<CommandInbox> inbox_ = std::make_shared<CommandInbox>();
  FrameRing frames_;

  // Shared with other threads.
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_requested_ = false;
  std::vector<std::pair<protocol::SimCommand, Done>> requests_;
  std::shared_ptr<const LoadedScenario> scenario_;
  std::atomic<bool> attention_{false};  // a request or a stop is pending (set under mutex_, read without it)
  std::atomic<bool> realtime_{false};
  HostStatus status_;  // but time and step:
  std::atomic<time_ns> time_{0};
  std::atomic<std::int64_t> step_{0};
  std::thread thread_;
  bool started_ = false;
};

}  // namespace marops::server
