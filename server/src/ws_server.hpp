#pragma once
// The transport of `marops serve`: one Asio thread running a websocketpp endpoint (TCP_NODELAY, message-size and
// client limits). HTTP on the same port goes to http.hpp (static files, /healthz); WebSocket messages at /ws go to
// the Session (session.hpp: the marops.v1 rules), whose replies and broadcasts it sends; each published frame fans out
// as telemetry (telemetry.hpp; slow clients drop frames) and its alarm events go to every client. It talks to the
// SimulationHost only through its inbox, its requests and its published frames.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "foxglove_session.hpp"
#include "http.hpp"
#include "sim_host.hpp"

namespace marops::server {

struct ServerOptions {
  std::string bind_address = "127.0.0.1";
  unsigned short port = 8080;  // 0: an ephemeral port (see WsServer::port)
  std::string token;           // required to control when not empty (and to bind a non-loopback address)
  std::string web_dir;         // static files; empty or missing: a built-in page
  // Browser origins besides the server's own that may open the WebSocket (origin.hpp: the Origin and Host rules).
  std::vector<std::string> allowed_origins;
  protocol::Limits limits;
  double foxglove_rate_hz = foxglove::default_rate_hz;  // the Foxglove channels' publication rate
  bool quiet = false;  // no connection log lines on stderr
};

class WsServer {
 public:
  // The host must outlive the server, and its simulation thread must be stopped (SimulationHost::stop) before the
  // server is destroyed: the host's listeners post into the server's event loop. Throws std::runtime_error when a
  // non-loopback bind has no token, std::invalid_argument for a malformed allowed origin.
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

}  // namespace marops::server
