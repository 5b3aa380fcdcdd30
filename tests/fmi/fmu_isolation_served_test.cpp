// A served run whose FMU crashes: an in-process server (tests/server's TestServer: SimulationHost and WsServer on an
// ephemeral port) loads a scenario with the Segfault FMU, naming no isolation (the server's default is process
// isolation). The run fails with the message, the server (this process) stays up, answers, and serves the next
// run: a load of a scenario with the well-behaved Counter FMU, whose telemetry a new connection receives.
#include <chrono>
#include <fstream>
#include <thread>

#include "../server/server_fixture.hpp"
#include "fmu_isolation_support.hpp"

namespace {

namespace fs = std::filesystem;
using marops::testing::request;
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

}  // namespace

TEST(FmuIsolationServed, CrashingFmuFailsItsRunAndTheServerServesTheNext) {
  const fs::path dir = fs::temp_directory_path() / ("marops_fmu_served_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const char* id : {"Segfault", "Counter"}) {
    fs::copy_file(fmu_test::test_fmu(id), dir / (std::string(id) + ".fmu"), fs::copy_options::overwrite_existing);
  }
  write_scenario(dir, "crash", "Segfault");
  write_scenario(dir, "count", "Counter");
  {
    // The crash comes after 0.05 s of wall-clock time.
    marops::testing::TestServer server({}, (dir / "crash.json").string(), false, 4.0, dir.string());
    const std::string url = server.url();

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
    server.stop();
  }
  EXPECT_TRUE(fmu_test::no_child_left());
  fs::remove_all(dir);
}
