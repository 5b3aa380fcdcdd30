// HTTP on the WebSocket's port: /healthz, the static files of the web folder, refused paths.
#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>

#include <fstream>

#include "server_fixture.hpp"

using namespace marops::testing;

namespace {
// One HTTP/1.1 GET; returns the whole response (status line, headers, body).
std::string http_get(unsigned short port, const std::string& target) {
  boost::asio::io_context io;
  boost::asio::ip::tcp::socket socket(io);
  socket.connect(boost::asio::ip::tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), port));
  // Host names the server with its port (origin.hpp refuses any other: DNS rebinding).
  const std::string request =
      "GET " + target + " HTTP/1.1\r\nHost: localhost:" + std::to_string(port) + "\r\nConnection: close\r\n\r\n";
  boost::asio::write(socket, boost::asio::buffer(request));
  std::string response;
  boost::system::error_code ec;
  char buffer[4096];
  for (;;) {
    const std::size_t n = socket.read_some(boost::asio::buffer(buffer), ec);
    response.append(buffer, n);
    if (ec) break;
  }
  return response;
}
int status_of(const std::string& response) { return std::stoi(response.substr(9, 3)); }
}  // namespace

TEST(Http, HealthzAndBuiltinPage) {
  marops::server::ServerOptions options;
  options.web_dir = "/nonexistent/marops/web";
  TestServer s(options);
  const std::string health = http_get(s.port(), "/healthz");
  EXPECT_EQ(status_of(health), 200);
  const json body = json::parse(health.substr(health.find("\r\n\r\n") + 4));
  EXPECT_EQ(body["status"], "ok");
  EXPECT_EQ(body["state"], "running");
  const std::string page = http_get(s.port(), "/");
  EXPECT_EQ(status_of(page), 200);
  EXPECT_NE(page.find("npm run build"), std::string::npos);
  EXPECT_EQ(status_of(http_get(s.port(), "/app.js")), 404);
}

TEST(Http, StaticFilesOnlyFromTheWebFolder) {
  const auto web = fresh_temp_dir("web");
  std::ofstream(web / "index.html") << "<html>panel</html>";
  std::filesystem::create_directories(web / "assets");
  std::ofstream(web / "assets" / "app.js") << "console.log(1)";
  marops::server::ServerOptions options;
  options.web_dir = web.string();
  TestServer s(options);
  std::string r = http_get(s.port(), "/");
  EXPECT_EQ(status_of(r), 200);
  EXPECT_NE(r.find("panel"), std::string::npos);
  r = http_get(s.port(), "/assets/app.js?v=3");
  EXPECT_EQ(status_of(r), 200);
  EXPECT_NE(r.find("text/javascript"), std::string::npos);
  EXPECT_EQ(status_of(http_get(s.port(), "/missing.css")), 404);
  for (const char* bad : {"/../CMakeLists.txt", "/assets/../../x", "/%2e%2e/etc/passwd", "//etc/passwd", "/assets\\app.js"}) {
    EXPECT_EQ(status_of(http_get(s.port(), bad)), 403) << bad;
  }
  std::filesystem::remove_all(web);
}

TEST(Http, StaticFilePathMapping) {
  using marops::server::static_file_path;
  EXPECT_EQ(*static_file_path("/srv/web", "/"), "/srv/web/index.html");
  EXPECT_EQ(*static_file_path("/srv/web", "/a/b.js"), "/srv/web/a/b.js");
  EXPECT_EQ(*static_file_path("/srv/web", "/docs/"), "/srv/web/docs/index.html");
  EXPECT_FALSE(static_file_path("/srv/web", "relative"));
  EXPECT_FALSE(static_file_path("/srv/web", "/../x"));
  EXPECT_FALSE(static_file_path("/srv/web", "/a/%2e%2e/x"));
  EXPECT_FALSE(static_file_path("/srv/web", std::string("/a\0b", 4)));
}
