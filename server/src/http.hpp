#pragma once
// HTTP on the server's port: the panel's static files from a folder (or a built-in page when there is none),
// /healthz and /hull.json. No sockets here: a request path in, a response out.
#include <optional>
#include <string>

#include "sim_host.hpp"

namespace marops::server {

struct HttpResponse {
  int status = 200;
  std::string content_type = "text/plain; charset=utf-8";
  std::string body;
  bool no_cache = false;
};

// Maps a request path to a file in web_dir: "/" -> index.html. Refuses (nullopt) "..", '%', '\\', "//", NUL and
// anything that is not an absolute request path; the result stays inside web_dir.
std::optional<std::string> static_file_path(const std::string& web_dir, const std::string& request_path);

// The /healthz body.
std::string health_json(const HostStatus& status, std::size_t clients);

// A GET of `resource` (query removed): /healthz from health, /hull.json the loaded scenario's encoded hull
// (`hull_json`; 503 while it is empty: no scenario loaded), else a static file of web_dir.
HttpResponse http_response(const std::string& resource, const std::string& web_dir, const HostStatus& status,
                           std::size_t clients, const std::string& hull_json);

}  // namespace marops::server
