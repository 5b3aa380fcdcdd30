// A served run whose FMU crashes: an in-process server (SimulationHost and WsServer on an ephemeral port, as
// tests/server does) loads a scenario with the Segfault FMU, naming no isolation (the server's default is process
// isolation). The run fails with the message, the server (this process) stays up, answers, and serves the next
// run: a load of a scenario with the well-behaved Counter FMU, whose telemetry a new connection receives.
#include <chrono>
#include <fstream>
#include <thread>

#include "fmu_isolation_support.hpp"
#include "sim_host.hpp"
#include "ws_client.hpp"
#include "ws_server.hpp"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using nlohmann::json;

// A scenario of one FMU at a 10 ms base step: Segfault crashes from t = 0.2 s on, Counter never misbehaves.
void write_scenario(const fs::path& dir, const std::string& name, const std::string& fmu) {
  std::ofstream(dir / (name + ".json")) << json{
      {"name", name},
      {"base_step_s", 0.01},
      {"duration_s", 0},
      {"components", {{{"name", "drive"}, {"type", "fmu"}, {"fmu", fmu + ".fmu"},
                       {"parameters", {{"fail_at_s", 0.2}}}}}},
      {"connections", json::array()},
      {"recording", {{"variables", {"drive.x", "drive.steps"}}, {"decimation", 1}}}}.dump(2);
}

json request(marops::client::Client& c, json message, const std::string& id) {
  message["id"] = id;
  c.send(message);
  const auto r = c.wait_reply(id, 10s);
  EXPECT_TRUE(r.has_value()) << "no reply to " << message.dump();
  return r ? r->message : json{{"type", "<timeout>"}};
}

}  // namespace

TEST(FmuIsolationServed, CrashingFmuFailsItsRunAndTheServerServesTheNext) {
  const fs::path dir = fs::temp_directory_path() / ("marops_fmu_served_" + std::to_string(::getpid()));
  fs::create_directories(dir / "runs");
  for (const char* id : {"Segfault", "Counter"}) {
    fs::copy_file(fmu_test::test_fmu(id), dir / (std::string(id) + ".fmu"), fs::copy_options::overwrite_existing);
  }
  write_scenario(dir, "crash", "Segfault");
  write_scenario(dir, "count", "Counter");
  {
    marops::server::HostOptions host_options;
    host_options.scenarios_dir = dir.string();
    host_options.runs_dir = (dir / "runs").string();
    host_options.rtf = 4.0;  // the crash comes after 0.05 s of wall-clock time
    marops::server::SimulationHost host(host_options);
    host.load_initial((dir / "crash.json").string());
    marops::server::ServerOptions options;
    options.port = 0;
    options.quiet = true;
    marops::server::WsServer server(host, options);
    server.start();
    host.start(false);
    const std::string url = "ws://127.0.0.1:" + std::to_string(server.port()) + "/ws";

    marops::client::Client c;
    c.connect(url);
    c.hello("isolation");
    // The run may have failed before this client connected: ask for the status until it tells (a bounded wait).
    json status;
    for (int i = 0; i < 300; ++i) {
      status = request(c, json{{"type", "status"}}, "st" + std::to_string(i));
      if (status["state"] == "failed") break;
      std::this_thread::sleep_for(100ms);
    }
    ASSERT_EQ(status["state"], "failed") << status.dump();
    const std::string failure = status["failure"].get<std::string>();
    EXPECT_NE(failure.find("drive (FMU Segfault"), std::string::npos) << failure;
    EXPECT_NE(failure.find("was killed by signal SIGSEGV"), std::string::npos) << failure;
    EXPECT_NE(failure.find("during doStep at t = 0.2 s"), std::string::npos) << failure;
    EXPECT_EQ(request(c, json{{"type", "ping"}, {"payload", 7}}, "alive")["type"], "pong");

    // The next run: another scenario, served to a new connection.
    ASSERT_EQ(request(c, json{{"type", "control_acquire"}}, "acq")["type"], "control");
    ASSERT_EQ(request(c, json{{"type", "sim"}, {"command", "load"}, {"scenario", "count"}}, "load")["type"], "ack");
    marops::client::Client next;
    next.connect(url);
    next.hello("next");
    ASSERT_EQ(request(next, json{{"type", "subscribe"}, {"variables", {"drive.steps"}}}, "sub")["type"], "subscribed");
    const auto frame = next.wait_for([](const json& m) { return m["type"] == "telemetry"; }, 10s);
    EXPECT_TRUE(frame) << "no telemetry from the next run";
    host.stop();
    server.stop();
  }
  EXPECT_TRUE(fmu_test::no_child_left());
  fs::remove_all(dir);
}
