// Browser origins (origin.hpp): the Origin rule of the WebSocket handshake (cross-site WebSocket hijacking) and the
// Host rule of every request (DNS rebinding); the policy alone, then through a real socket with raw HTTP requests.
#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>

#include "origin.hpp"
#include "server_fixture.hpp"

using namespace marops::testing;
using marops::server::OriginPolicy;

TEST(OriginPolicy, HostMustNameTheServerWithItsPort) {
  const OriginPolicy p("127.0.0.1", 8080, {"http://panel.example:5173"});
  for (const char* ok : {"127.0.0.1:8080", "localhost:8080", "LOCALHOST:8080", "[::1]:8080", "127.0.0.5:8080",
                         "panel.example:5173"}) {
    EXPECT_TRUE(p.host_allowed(ok)) << ok;
  }
  for (const char* bad : {"", "evil.example:8080", "127.0.0.1:8081", "127.0.0.1", "localhost", "192.168.1.5:8080",
                          "localhost:", "localhost:8080/x", "[::1", "127.0.0.1:99999", "panel.example:8080"}) {
    EXPECT_FALSE(p.host_allowed(bad)) << bad;
  }
  // Bound to every interface: any IP address with the port (a name is still refused: rebinding).
  const OriginPolicy any("0.0.0.0", 8080, {});
  EXPECT_TRUE(any.host_allowed("10.1.2.3:8080"));
  EXPECT_FALSE(any.host_allowed("rebind.example:8080"));
  // Port 80 may be left out, as browsers do.
  EXPECT_TRUE(OriginPolicy("127.0.0.1", 80, {}).host_allowed("localhost"));
}

TEST(OriginPolicy, OriginMustBeTheServersOwnPageOrAllowed) {
  const OriginPolicy p("127.0.0.1", 8080, {"https://Panel.Example:5173/"});
  const std::string host = "127.0.0.1:8080";
  EXPECT_TRUE(p.origin_allowed("", host));  // a program, not a page
  for (const char* ok : {"http://127.0.0.1:8080", "http://localhost:8080", "http://[::1]:8080", "https://panel.example:5173"}) {
    EXPECT_TRUE(p.origin_allowed(ok, host)) << ok;
  }
  for (const char* bad : {"null", "http://evil.example", "http://evil.example:8080", "http://127.0.0.1:8081",
                          "https://127.0.0.1:8080", "http://panel.example:5173", "file://", "http://localhost:8080/x",
                          "javascript:alert(1)"}) {
    EXPECT_FALSE(p.origin_allowed(bad, host)) << bad;
  }
  // Bound to every interface and reached at an address of this machine: the page served there is same-origin; the
  // same port on another machine is not.
  const OriginPolicy any("0.0.0.0", 8080, {});
  EXPECT_TRUE(any.origin_allowed("http://10.1.2.3:8080", "10.1.2.3:8080"));
  EXPECT_FALSE(any.origin_allowed("http://10.9.9.9:8080", "10.1.2.3:8080"));
  EXPECT_THROW(OriginPolicy("127.0.0.1", 8080, {"panel.example"}), std::invalid_argument);
  EXPECT_EQ(OriginPolicy::normalise_origin("HTTP://Name:80/"), std::optional<std::string>("http://name"));
}

namespace {
// One raw HTTP/1.1 request; returns the status code of the response.
int http_status(unsigned short port, const std::string& path, const std::vector<std::string>& headers, bool upgrade) {
  boost::asio::io_context io;
  boost::asio::ip::tcp::socket socket(io);
  socket.connect(boost::asio::ip::tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), port));
  std::string request = "GET " + path + " HTTP/1.1\r\n";
  for (const auto& h : headers) request += h + "\r\n";
  if (upgrade) {
    request += "Upgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Version: 13\r\n"
               "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Protocol: marops.v1\r\n";
  } else {
    request += "Connection: close\r\n";
  }
  request += "\r\n";
  boost::asio::write(socket, boost::asio::buffer(request));
  std::string response;
  char buffer[512];
  boost::system::error_code ec;
  while (response.find("\r\n") == std::string::npos) {
    const std::size_t n = socket.read_some(boost::asio::buffer(buffer), ec);
    if (ec) break;
    response.append(buffer, n);
  }
  // "HTTP/1.1 403 Forbidden"
  if (response.size() < 12) return -1;
  return std::stoi(response.substr(9, 3));
}
}  // namespace

TEST(Origins, HandshakesFromForeignPagesAreRefused) {
  marops::server::ServerOptions options;
  options.allowed_origins = {"http://localhost:5173"};
  TestServer s(options);
  const std::string port = std::to_string(s.port());
  const std::string host = "Host: 127.0.0.1:" + port;
  EXPECT_EQ(http_status(s.port(), "/ws", {host}, true), 101);  // no Origin: a program
  EXPECT_EQ(http_status(s.port(), "/ws", {host, "Origin: http://127.0.0.1:" + port}, true), 101);
  EXPECT_EQ(http_status(s.port(), "/ws", {"Host: localhost:" + port, "Origin: http://localhost:" + port}, true), 101);
  EXPECT_EQ(http_status(s.port(), "/ws", {host, "Origin: http://localhost:5173"}, true), 101);  // --allow-origin
  EXPECT_EQ(http_status(s.port(), "/ws", {host, "Origin: http://evil.example"}, true), 403);
  EXPECT_EQ(http_status(s.port(), "/ws", {host, "Origin: null"}, true), 403);
  EXPECT_EQ(http_status(s.port(), "/ws", {host, "Origin: http://127.0.0.1:1"}, true), 403);
  // DNS rebinding: the attacker's name in Host, with the matching Origin.
  EXPECT_EQ(http_status(s.port(), "/ws", {"Host: evil.example:" + port, "Origin: http://evil.example:" + port}, true), 421);
  // The refused handshakes took no client slot, and programs still connect and work.
  auto c = connect(s, "after");
  expect_alive(*c);
}

TEST(Origins, HttpRequestsMustNameTheServer) {
  TestServer s;
  const std::string port = std::to_string(s.port());
  EXPECT_EQ(http_status(s.port(), "/healthz", {"Host: 127.0.0.1:" + port}, false), 200);
  EXPECT_EQ(http_status(s.port(), "/healthz", {"Host: localhost:" + port}, false), 200);
  EXPECT_EQ(http_status(s.port(), "/healthz", {"Host: evil.example:" + port}, false), 421);
  EXPECT_EQ(http_status(s.port(), "/", {"Host: evil.example:" + port}, false), 421);
  const int no_host = http_status(s.port(), "/healthz", {}, false);  // no Host at all (websocketpp may refuse it first)
  EXPECT_TRUE(no_host == 421 || no_host == 400) << no_host;
}
