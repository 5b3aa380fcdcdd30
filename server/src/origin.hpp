#pragma once
// Which browsers may talk to the server. Two attacks from a web page the operator happens to open:
//   - cross-site WebSocket hijacking: the page opens ws://127.0.0.1:PORT/ws itself (browsers allow that across
//     origins) and, with the defaults (loopback, no token), takes the lease and drives the simulation. Browsers always
//     send the page's Origin with the handshake, so a handshake whose Origin is not the server's own page
//     (http://127.0.0.1:PORT, http://localhost:PORT, http://[::1]:PORT, http://BIND:PORT, or http://HOST where HOST is
//     the request's accepted Host) nor one given with --allow-origin is refused (403). A handshake without Origin
//     comes from a program, not a page (scripts, the console): accepted.
//   - DNS rebinding: the attacker's name is re-pointed at 127.0.0.1, so the page is same-origin with the server under
//     the attacker's name. The browser still sends that name as Host, so every request (WebSocket and HTTP: /healthz,
//     the panel's files) whose Host does not name the server is refused (421): loopback names and addresses, the bound
//     address (any IP address when bound to 0.0.0.0 or ::), the hosts of --allow-origin entries, each with the port.
// No sockets: header values in, a decision out (tests/server/origin_test.cpp).
#include <optional>
#include <string>
#include <vector>

namespace marops::server {

class OriginPolicy {
 public:
  OriginPolicy() = default;
  // allowed_origins: "scheme://host[:port]" each (normalise_origin); throws std::invalid_argument naming a bad one.
  OriginPolicy(std::string bind_address, unsigned short port, const std::vector<std::string>& allowed_origins);

  // The Host header of a request (empty: none) names this server.
  bool host_allowed(const std::string& host) const;
  // The Origin header of a WebSocket handshake (empty: none, accepted) is this server's own page or an allowed origin;
  // host is the request's Host header (already checked with host_allowed).
  bool origin_allowed(const std::string& origin, const std::string& host) const;

  // "HTTP://Name:80/" -> "http://name"; nullopt when it is not scheme://host[:port] with scheme http or https.
  static std::optional<std::string> normalise_origin(const std::string& origin);

 private:
  struct HostPort {
    std::string host;  // lower case; IPv6 without brackets
    unsigned port = 0;
  };
  static std::optional<HostPort> parse_host(const std::string& text, unsigned default_port);
  bool own_host(const HostPort& h) const;

  std::string bind_;
  unsigned port_ = 0;
  bool wildcard_ = false;
  std::vector<std::string> allowed_origins_;  // normalised
  std::vector<HostPort> allowed_hosts_;       // of the allowed origins
};

}  // namespace marops::server
