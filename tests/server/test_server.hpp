#pragma once
// An in-process server (SimulationHost + WsServer) on an ephemeral port, recording into a temporary folder, with no
// test framework: the server tests (server_fixture.hpp), the served FMU test and the protocol transcript start it.
#include <filesystem>
#include <memory>
#include <random>
#include <string>

#include "sim_host.hpp"
#include "ws_server.hpp"

namespace marops::testing {

inline std::string test_data(const std::string& name) { return std::string(MAROPS_SOURCE_DIR) + "/tests/server/data/" + name; }

inline std::filesystem::path fresh_temp_dir(const std::string& tag) {
  std::random_device rd;  // only names a temporary folder; never feeds a simulation
  const auto dir = std::filesystem::temp_directory_path() / ("marops-" + tag + "-" + std::to_string(rd()));
  std::filesystem::create_directories(dir);
  return dir;
}

class TestServer {
 public:
  // scenarios_dir: where `load` finds scenarios by name.
  explicit TestServer(server::ServerOptions options = {}, const std::string& scenario = test_data("server_test.json"),
                      bool paused = false, double rtf = 1.0, const std::string& scenarios_dir = test_data(""))
      : runs_(fresh_temp_dir("runs")) {
    server::HostOptions host_options;
    host_options.scenarios_dir = scenarios_dir;
    host_options.runs_dir = runs_.string();
    host_options.rtf = rtf;
    host_ = std::make_unique<server::SimulationHost>(host_options);
    host_->load_initial(scenario);
    options.port = 0;
    options.quiet = true;
    server_ = std::make_unique<server::WsServer>(*host_, options);
    server_->start();
    host_->start(paused);
  }
  ~TestServer() {
    stop();
    std::error_code ec;
    std::filesystem::remove_all(runs_, ec);
  }
  void stop() {
    if (host_) host_->stop();
    if (server_) server_->stop();
  }
  std::string url() const { return "ws://127.0.0.1:" + std::to_string(server_->port()) + "/ws"; }
  unsigned short port() const { return server_->port(); }
  server::SimulationHost& host() { return *host_; }
  const std::filesystem::path& runs() const { return runs_; }

 private:
  std::filesystem::path runs_;
  std::unique_ptr<server::SimulationHost> host_;
  std::unique_ptr<server::WsServer> server_;
};

}  // namespace marops::testing
