// HTTP on the WebSocket's port: /healthz, /hull.json, the static files of the web folder, refused paths.
#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>

#include <fstream>

#include "marops/config/scenario.hpp"
#include "marops/models/register.hpp"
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

TEST(Http, HullJsonServesTheScenariosSceneHull) {
  // Without a scene hull: 200 with "hull": null (the panel keeps its box).
  {
    TestServer s;
    const std::string r = http_get(s.port(), "/hull.json");
    EXPECT_EQ(status_of(r), 200);
    EXPECT_NE(r.find("application/json"), std::string::npos);
    const json body = json::parse(r.substr(r.find("\r\n\r\n") + 4));
    EXPECT_TRUE(body["hull"].is_null());
    EXPECT_EQ(body["scenario"], s.host().scenario()->info.name);
  }
  // gunnerus_dp.json declares one (paused: the test needs no stepping).
  TestServer s({}, std::string(MAROPS_SOURCE_DIR) + "/scenarios/gunnerus_dp.json", true);
  const std::string r = http_get(s.port(), "/hull.json?x=1");
  ASSERT_EQ(status_of(r), 200);
  EXPECT_NE(r.find("Cache-Control: no-cache"), std::string::npos);
  const json body = json::parse(r.substr(r.find("\r\n\r\n") + 4));
  EXPECT_EQ(body["scenario"], "gunnerus_dp");
  const json& hull = body["hull"];
  ASSERT_TRUE(hull.is_object());
  EXPECT_EQ(hull["instance"], "vesselModel");
  EXPECT_EQ(hull["offsets"], "data/gunnerus_hull_offsets.csv");
  EXPECT_EQ(hull["scaling"], "proportional");
  EXPECT_NEAR(hull["draught_m"].get<double>(), 2.786, 1e-12);
  EXPECT_NEAR(hull["waterline_z_m"].get<double>(), 2.79 - 2.786, 1e-12);  // KG - T in body axes (z down)
  const std::size_t n_v = hull["vertex_count"], n_t = hull["triangle_count"];
  EXPECT_EQ(n_v, 1514u);  // as tests/config/scene_test.cpp counts them
  EXPECT_EQ(n_t, 3026u);
  ASSERT_EQ(hull["vertices"].size(), 3 * n_v);
  ASSERT_EQ(hull["triangles"].size(), 3 * n_t);
  for (const auto& i : hull["triangles"]) {
    ASSERT_TRUE(i.is_number_integer());
    ASSERT_LT(i.get<std::size_t>(), n_v);
  }
  // The served numbers are the scenario loader's, to the last bit (JSON numbers round-trip).
  const marops::Scenario loaded = marops::load_scenario(std::string(MAROPS_SOURCE_DIR) + "/scenarios/gunnerus_dp.json",
                                                       marops::models::builtin_registry());
  ASSERT_TRUE(loaded.hull.has_value());
  ASSERT_EQ(loaded.hull->vertices.size(), n_v);
  for (std::size_t i = 0; i < n_v; ++i) {
    for (std::size_t k = 0; k < 3; ++k) {
      ASSERT_EQ(hull["vertices"][3 * i + k].get<double>(), loaded.hull->vertices[i][k]);
    }
  }
}
