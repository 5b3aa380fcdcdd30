#pragma once
// The network side of `marops serve`: one Asio thread running a websocketpp server. HTTP on the same port serves the
// panel's static files and /healthz; the WebSocket at /ws speaks marops.v1 (docs/protocol.md). Sessions, the control
// lease, the dead-man, telemetry fan-out (a frame serialized once per selection, slow clients drop frames), alarms,
// limits (message size, rate, clients). It talks to the SimulationHost only through its command queue, its requests
// and its published frames.
#include <cstdint>
#include <memory>
#include <string>

#include "sim_host.hpp"

namespace marops::server {

struct ServerOptions {
  std::string bind_address = "127.0.0.1";
  unsigned short port = 8080;  // 0: an ephemeral port (see WsServer::port)
  std::string token;           // required to control when not empty (and to bind a non-loopback address)
  std::string web_dir;         // static files; empty or missing: a built-in page
  protocol::Limits limits;
  double roll_limit_rad = 5.0 * 3.14159265358979323846 / 180.0;
  double dp_drift_limit_m = 2.0;
  double power_limit_w = 1.0e6;
  bool quiet = false;  // no connection log lines on stderr
};

class WsServer {
 public:
  // The host must outlive the server, and its simulation thread must be stopped (SimulationHost::stop) before the
  // server is destroyed: the host's listeners post into the server's event loop. Throws std::runtime_error when a non-loopback bind has no token.
  WsServer(SimulationHost& host, ServerOptions options);
  ~WsServer();
  WsServer(const WsServer&) = delete;
  WsServer& operator=(const WsServer&) = delete;

  // Binds and listens (throws on failure), then runs the network thread.
  void start();
  // Blocks until SIGINT or SIGTERM (or stop()).
  void wait_for_signal();
  // Closes every connection, stops the network thread. Idempotent.
  void stop();
  unsigned short port() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// True for 127.0.0.0/8, ::1 and "localhost".
bool is_loopback_address(const std::string& address);

// Maps a request path to a file in web_dir: "/" -> index.html. Refuses (nullopt) "..", '%', '\\', "//", NUL and
// anything that is not an absolute request path; the result stays inside web_dir.
std::optional<std::string> static_file_path(const std::string& web_dir, const std::string& request_path);

}  // namespace marops::server
