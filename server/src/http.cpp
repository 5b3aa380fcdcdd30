#include "http.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace marops::server {

namespace fs = std::filesystem;
using nlohmann::json;

std::optional<std::string> static_file_path(const std::string& web_dir, const std::string& request_path) {
  if (request_path.empty() || request_path.front() != '/') return std::nullopt;
  if (request_path.find("..") != std::string::npos || request_path.find('%') != std::string::npos ||
      request_path.find('\\') != std::string::npos || request_path.find("//") != std::string::npos ||
      request_path.find('\0') != std::string::npos) {
    return std::nullopt;
  }
  std::string relative = request_path.substr(1);
  if (relative.empty() || relative.back() == '/') relative += "index.html";
  const fs::path root = fs::path(web_dir).lexically_normal();
  const fs::path p = (root / relative).lexically_normal();
  const auto rel = p.lexically_relative(root);
  if (rel.empty() || *rel.begin() == "..") return std::nullopt;
  return p.string();
}

namespace {

const char* content_type(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json" || ext == ".map") return "application/json";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".png") return "image/png";
  if (ext == ".ico") return "image/x-icon";
  if (ext == ".wasm") return "application/wasm";
  if (ext == ".woff2") return "font/woff2";
  return "application/octet-stream";
}

const char* builtin_page = R"(<!doctype html>
<html><head><meta charset="utf-8"><title>marops server</title></head>
<body style="font-family: sans-serif; max-width: 40em; margin: 2em auto">
<h1>marops simulation server</h1>
<p>The simulation is running. The operator panel is not built, so there is nothing to show here yet.</p>
<p>Build it with <code>cd web_client &amp;&amp; npm ci &amp;&amp; npm run build</code> (output in
<code>web_client/dist</code>), or point the server at a folder with <code>marops serve --web DIR</code>.</p>
<p>The WebSocket API (subprotocol <code>marops.v1</code>) is at <code>/ws</code>, documented in
<code>docs/protocol.md</code>; <a href="/healthz">/healthz</a> reports the server's state.</p>
</body></html>
)";

HttpResponse text(int status, std::string body) {
  HttpResponse r;
  r.status = status;
  r.body = std::move(body);
  return r;
}

}  // namespace

std::string health_json(const HostStatus& s, std::size_t clients) {
  const json body{{"status", "ok"}, {"state", protocol::to_string(s.state)}, {"t", to_seconds(s.time)}, {"step", s.step},
                  {"clients", clients}, {"scenario", s.scenario},
                  {"rtf", json{{"target", s.pacer.target_factor},
                               {"total", std::isfinite(s.pacer.total_factor) ? s.pacer.total_factor : 0.0}}},
                  {"lateness_s", json{{"p50", s.pacer.lateness_p50_s}, {"p99", s.pacer.lateness_p99_s},
                                      {"max", s.pacer.lateness_max_s}}},
                  {"overruns", s.pacer.overruns}, {"paced_steps", s.pacer.paced_steps},
                  {"pacing", json{{"realtime", s.realtime}, {"spin_s", s.pacer.spin_s},
                                  {"frames_dropped", s.frames_dropped}, {"contended_drains", s.contended_drains}}}};
  return body.dump();
}

HttpResponse http_response(const std::string& resource, const std::string& web_dir, const HostStatus& status,
                           std::size_t clients, const std::string& hull_json) {
  if (resource == "/healthz") {
    HttpResponse r;
    r.content_type = "application/json";
    r.body = health_json(status, clients);
    return r;
  }
  if (resource == "/hull.json") {
    if (hull_json.empty()) return text(503, "no scenario loaded\n");
    HttpResponse r;
    r.content_type = "application/json";
    r.body = hull_json;
    r.no_cache = true;  // another scenario may be loaded
    return r;
  }
  std::error_code ec;
  if (web_dir.empty() || !fs::is_directory(web_dir, ec)) {
    if (resource != "/" && resource != "/index.html") return text(404, "not found\n");
    HttpResponse r;
    r.content_type = "text/html; charset=utf-8";
    r.body = builtin_page;
    return r;
  }
  const auto path = static_file_path(web_dir, resource);
  if (!path) return text(403, "forbidden\n");
  std::ifstream in(*path, std::ios::binary);
  if (!in || !fs::is_regular_file(*path, ec)) return text(404, "not found\n");
  std::ostringstream body;
  body << in.rdbuf();
  HttpResponse r;
  r.content_type = content_type(*path);
  r.body = body.str();
  r.no_cache = true;
  return r;
}

}  // namespace marops::server
