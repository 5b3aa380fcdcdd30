// The server side of the `marops` CLI: serve, console, replay.
#include "server_commands.hpp"

#include <unistd.h>

#include <csignal>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "console.hpp"
#include "foxglove_session.hpp"
#include "marops/core/pacer.hpp"
#include "realtime.hpp"
#include "marops/core/error.hpp"
#include "marops/core/math/constants.hpp"
#include "replay.hpp"
#include "sim_host.hpp"
#include "ws_server.hpp"

namespace marops::app {

namespace fs = std::filesystem;

namespace {

fs::path executable_dir() {
  std::error_code ec;
  const auto p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : p.parent_path();
}

// scenarios/ in the working directory when present, else the source tree's.
fs::path default_scenarios_dir() {
  std::error_code ec;
  if (fs::is_directory("scenarios", ec)) return fs::absolute("scenarios");
  return fs::path(MAROPS_SOURCE_DIR) / "scenarios";
}

std::string default_web_dir() {
  std::error_code ec;
  for (const fs::path& p : {fs::path(MAROPS_SOURCE_DIR) / "web_client" / "dist", executable_dir() / "web_client" / "dist",
                            executable_dir() / "web"}) {
    if (fs::is_directory(p, ec)) return p.string();
  }
  return (fs::path(MAROPS_SOURCE_DIR) / "web_client" / "dist").string();
}

struct ServeArgs {
  std::string scenario;
  std::string bind = "127.0.0.1";
  int port = 8080;
  double rtf = 1.0;
  std::string token;
  std::vector<std::string> allow_origins;
  std::string web;
  std::string scenarios_dir;
  std::string runs_dir = "runs";
  bool paused = false;
  double deadman_s = 0.5;
  double lease_timeout_s = 10.0;
  std::size_t max_clients = 64;
  std::size_t max_message_bytes = 64 * 1024;
  double max_rate = 200.0;
  double foxglove_rate_hz = server::foxglove::default_rate_hz;
  int rt_priority = 0;  // 0: normal scheduling
  int spin_us = 0;
};

int run_serve(const ServeArgs& a) {
  // A shell that starts us in the background ignores SIGINT; take the default dispositions back so the server's
  // signal handling (stop, flush, exit 0) sees SIGINT and SIGTERM however it was started.
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  const fs::path scenarios = a.scenarios_dir.empty() ? default_scenarios_dir() : fs::path(a.scenarios_dir);
  std::string scenario = a.scenario;
  if (scenario.empty()) {
    for (const char* candidate : {"gunnerus_crane.json", "gunnerus_dp.json", "examples/mass_spring_damper.json"}) {
      if (fs::exists(scenarios / candidate)) {
        scenario = (scenarios / candidate).string();
        break;
      }
    }
    if (scenario.empty()) {
      std::cerr << "marops serve: no default scenario in " << scenarios << "\n";
      return 1;
    }
    std::cerr << "marops serve: no scenario given, loading the default " << scenario << "\n";
  }
  server::HostOptions host_options;
  host_options.scenarios_dir = scenarios.string();
  host_options.runs_dir = a.runs_dir;
  host_options.rtf = a.rtf;
  host_options.spin = std::chrono::microseconds(a.spin_us);
  host_options.rt_priority = a.rt_priority;
  server::SimulationHost host(host_options);
  try {
    host.load_initial(scenario);
  } catch (const Error& e) {
    std::cerr << "marops serve: " << e.what() << "\n";
    return 1;
  }
  server::ServerOptions options;
  options.bind_address = a.bind;
  options.port = static_cast<unsigned short>(a.port);
  options.token = a.token;
  options.allowed_origins = a.allow_origins;
  options.web_dir = a.web.empty() ? default_web_dir() : a.web;
  options.limits.deadman_timeout_s = a.deadman_s;
  options.limits.lease_timeout_s = a.lease_timeout_s;
  options.limits.max_clients = a.max_clients;
  options.limits.max_message_bytes = a.max_message_bytes;
  options.limits.max_messages_per_s = a.max_rate;
  options.limits.message_burst = 2 * a.max_rate;
  options.foxglove_rate_hz = a.foxglove_rate_hz;
  try {
    server::WsServer server(host, options);
    server.start();
    host.start(a.paused);
    const auto s = host.scenario();
    std::cerr << "marops serve: scenario '" << s->info.name << "' (step " << s->info.base_step_s << " s, rtf " << a.rtf
              << "), run " << s->info.run_id << " in " << a.runs_dir << "/\n"
              << "marops serve: http://" << a.bind << ":" << server.port() << "/ (panel: " << options.web_dir
              << "), WebSocket ws://" << a.bind << ":" << server.port() << "/ws (marops.v1); Ctrl-C stops\n";
    server.wait_for_signal();
    std::cerr << "marops serve: stopping\n";
    server.stop();
    host.stop();
  } catch (const std::exception& e) {
    std::cerr << "marops serve: " << e.what() << "\n";
    host.stop();
    return 1;
  }
  return 0;
}

}  // namespace

void add_server_commands(CLI::App& app, int& exit_code) {
  // ---- serve ----
  auto serve_args = std::make_shared<ServeArgs>();
  CLI::App* serve = app.add_subcommand("serve", "Run a scenario in real time behind a WebSocket/JSON API (docs/protocol.md)");
  serve->add_option("scenario", serve_args->scenario,
                    "Scenario file: .json, .ssd, .ssp or OspSystemStructure.xml (default: scenarios/gunnerus_crane.json, else gunnerus_dp.json, else examples/mass_spring_damper.json)");
  serve->add_option("--bind", serve_args->bind, "Address to bind (anything but loopback needs --token)")->capture_default_str();
  serve->add_option("--port", serve_args->port, "TCP port (0: any free port)")->check(CLI::Range(0, 65535))->capture_default_str();
  serve->add_option("--rtf", serve_args->rtf, "Real-time factor (simulated s per wall s; 0: as fast as possible)")
      ->check(CLI::Range(0.0, 1000.0))->capture_default_str();
  serve->add_option("--token", serve_args->token, "Token clients present (hello/control_acquire) to take control");
  serve->add_option("--allow-origin", serve_args->allow_origins,
                    "A browser origin (scheme://host[:port]) besides the server's own whose pages may open the WebSocket; "
                    "repeatable. Others are refused (403), as is any request whose Host is not this server (421)")
      ->allow_extra_args(false);
  serve->add_option("--web", serve_args->web, "Folder of the operator panel's static files (default: web_client/dist)");
  serve->add_option("--scenarios", serve_args->scenarios_dir, "Folder `sim load NAME` loads from (default: scenarios/)");
  serve->add_option("--runs", serve_args->runs_dir, "Folder of the run records (runs/<id>/)")->capture_default_str();
  serve->add_flag("--paused", serve_args->paused, "Start paused");
  serve->add_option("--rt-priority", serve_args->rt_priority,
                    "Run the stepping thread SCHED_FIFO at this priority and lock the process's memory, where the "
                    "process may (root or CAP_SYS_NICE; the network thread stays at normal scheduling); without the "
                    "privilege it keeps normal scheduling and logs one line saying why. Off unless given; given without a "
                    "value: 10 (docs/pacing.md)")
      ->expected(0, 1)
      ->default_str("10")
      ->check(CLI::Range(server::min_rt_priority, server::max_rt_priority));
  serve->add_option("--spin-us", serve_args->spin_us,
                    "Busy-wait the last N microseconds before each step's due time instead of sleeping through "
                    "them (absorbs the scheduler's wake-up latency; costs up to N us of one core per step); 0: sleep only")
      ->check(CLI::Range(0, static_cast<int>(max_pacer_spin.count())))
      ->capture_default_str();
  serve->add_option("--deadman", serve_args->deadman_s, "Dead-man timeout for set-points, s")->check(CLI::Range(0.01, 60.0))->capture_default_str();
  serve->add_option("--lease-timeout", serve_args->lease_timeout_s,
                    "The control lease lapses after this long without a message from its holder, s")
      ->check(CLI::Range(0.1, 86400.0))
      ->capture_default_str();
  serve->add_option("--max-clients", serve_args->max_clients, "Maximum clients")->check(CLI::Range(1, 10000))->capture_default_str();
  serve->add_option("--max-message", serve_args->max_message_bytes, "Maximum message size, bytes")->check(CLI::Range(1024, 16 * 1024 * 1024))->capture_default_str();
  serve->add_option("--max-rate", serve_args->max_rate, "Maximum messages per second per client")->check(CLI::Range(1.0, 100000.0))->capture_default_str();
  serve->add_option("--foxglove-rate-hz", serve_args->foxglove_rate_hz,
                    "Publication rate of the Foxglove channels (foxglove.websocket.v1, docs/foxglove.md), Hz: every "
                    "round(step rate / rate)-th step; at or above the step rate, every step")
      ->check(CLI::Range(server::foxglove::min_rate_hz, server::foxglove::max_rate_hz))
      ->capture_default_str();
  serve->callback([serve_args, &exit_code] { exit_code = run_serve(*serve_args); });

  // ---- console ----
  auto console_args = std::make_shared<ConsoleOptions>();
  CLI::App* console = app.add_subcommand("console", "Simulated joystick console for HIL tests: drives set-points, measures round trips");
  console->add_option("--url", console_args->url, "Server WebSocket URL")->capture_default_str();
  auto* profile = console->add_option("--profile", console_args->profile, "Time-stamped set-point profile (e.g. scenarios/consoles/slew_and_extend.json)")
                      ->check(CLI::ExistingFile);
  auto* keys = console->add_flag("--keys", console_args->keys, "Drive from the keyboard (a/d w/s i/k j/l u/o, space, q) with a live status line: set-points in force, slew angle and strokes, round trip, alarms, refused values");
  profile->excludes(keys);
  console->add_option("--rate", console_args->rate_hz, "Set-point rate, Hz (default: the profile's, else 50)")->check(CLI::Range(0.1, 1000.0));
  console->add_option("--instance", console_args->instance, "Crane instance the profile's short names belong to")->capture_default_str();
  console->add_option("--token", console_args->token, "Token, when the server needs one");
  console->add_option("--name", console_args->name, "Client name shown to others")->capture_default_str();
  console->add_option("--duration", console_args->keys_duration_s, "Keyboard mode: stop after this many seconds");
  console->add_option("--observers", console_args->observers, "Benchmark load: this many extra observer connections")
      ->check(CLI::Range(0, 1000));
  console->add_option("--observe", console_args->observe_patterns, "Variables/patterns the observers subscribe to (default: the profile's)");
  console->callback([console_args, &exit_code] {
    if (console_args->profile.empty() && !console_args->keys) {
      std::cerr << "marops console: give --profile FILE or --keys\n";
      exit_code = 2;
      return;
    }
    try {
      const ConsoleReport report = run_console(*console_args, std::cerr);
      print_console_report(report, std::cout);
      exit_code = report.errors ? 1 : 0;
    } catch (const std::exception& e) {
      std::cerr << "marops console: " << e.what() << "\n";
      exit_code = 1;
    }
  });

  // ---- replay ----
  auto replay_args = std::make_shared<ReplayOptions>();
  CLI::App* replay = app.add_subcommand("replay", "Re-run a recorded server session unpaced (runs/<id>/): same commands at the same steps");
  replay->add_option("run_dir", replay_args->run_dir, "Run folder with scenario.json, commands.jsonl, run.json")->required()->check(CLI::ExistingDirectory);
  replay->add_option("--out", replay_args->output, "CSV to write (default RUN_DIR/replay.csv)");
  replay->add_option("--steps", replay_args->steps, "Number of steps (default: run.json)");
  replay->callback([replay_args, &exit_code] {
    try {
      const ReplayResult r = replay_run(*replay_args);
      std::cout << "replay: " << r.steps << " steps, " << r.commands << " commands -> " << r.output << "\n";
      if (r.failed) std::cout << "replay: the model failed, as recorded\n";
      if (r.identical) {
        std::cout << (*r.identical ? "replay: identical to results.csv\n" : "replay: DIFFERS from results.csv at " + r.difference + "\n");
        exit_code = *r.identical ? 0 : 1;
      } else {
        exit_code = 0;
      }
    } catch (const std::exception& e) {
      std::cerr << "marops replay: " << e.what() << "\n";
      exit_code = 1;
    }
  });
}

}  // namespace marops::app
