#include "origin.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include <boost/asio/ip/address.hpp>

namespace marops::server {

namespace {
std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool is_ip(const std::string& host) {
  boost::system::error_code ec;
  boost::asio::ip::make_address(host, ec);
  return !ec;
}

bool is_loopback_name(const std::string& host) {
  if (host == "localhost") return true;
  boost::system::error_code ec;
  const auto a = boost::asio::ip::make_address(host, ec);
  return !ec && a.is_loopback();
}

std::string host_text(const std::string& host) { return host.find(':') != std::string::npos ? "[" + host + "]" : host; }
}  // namespace

std::optional<OriginPolicy::HostPort> OriginPolicy::parse_host(const std::string& text, unsigned default_port) {
  if (text.empty()) return std::nullopt;
  HostPort h;
  std::string port_text;
  if (text.front() == '[') {
    const auto close = text.find(']');
    if (close == std::string::npos) return std::nullopt;
    h.host = text.substr(1, close - 1);
    const std::string rest = text.substr(close + 1);
    if (!rest.empty()) {
      if (rest.front() != ':') return std::nullopt;
      port_text = rest.substr(1);
      if (port_text.empty()) return std::nullopt;
    }
  } else {
    const auto colon = text.find(':');
    h.host = text.substr(0, colon);
    if (colon != std::string::npos) {
      port_text = text.substr(colon + 1);
      if (port_text.empty()) return std::nullopt;
    }
  }
  if (h.host.empty()) return std::nullopt;
  for (const char c : h.host) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == ':' || c == '_')) return std::nullopt;
  }
  h.host = lower(h.host);
  h.port = default_port;
  if (!port_text.empty()) {
    if (port_text.size() > 5 || !std::all_of(port_text.begin(), port_text.end(), [](unsigned char c) { return std::isdigit(c); })) {
      return std::nullopt;
    }
    h.port = static_cast<unsigned>(std::stoul(port_text));
    if (h.port == 0 || h.port > 65535) return std::nullopt;
  }
  return h;
}

std::optional<std::string> OriginPolicy::normalise_origin(const std::string& origin) {
  const std::string o = lower(origin);
  const auto sep = o.find("://");
  if (sep == std::string::npos) return std::nullopt;
  const std::string scheme = o.substr(0, sep);
  if (scheme != "http" && scheme != "https") return std::nullopt;
  std::string rest = o.substr(sep + 3);
  if (!rest.empty() && rest.back() == '/') rest.pop_back();
  if (rest.find_first_of("/?#@") != std::string::npos) return std::nullopt;
  const unsigned default_port = scheme == "http" ? 80 : 443;
  const auto h = parse_host(rest, default_port);
  if (!h) return std::nullopt;
  return scheme + "://" + host_text(h->host) + (h->port == default_port ? "" : ":" + std::to_string(h->port));
}

OriginPolicy::OriginPolicy(std::string bind_address, unsigned short port, const std::vector<std::string>& allowed_origins)
    : bind_(lower(std::move(bind_address))), port_(port) {
  boost::system::error_code ec;
  const auto a = boost::asio::ip::make_address(bind_, ec);
  wildcard_ = !ec && a.is_unspecified();
  for (const auto& o : allowed_origins) {
    const auto n = normalise_origin(o);
    if (!n) throw std::invalid_argument("--allow-origin " + o + ": expected scheme://host[:port] (http or https, no path)");
    allowed_origins_.push_back(*n);
    const auto sep = n->find("://");
    allowed_hosts_.push_back(*parse_host(n->substr(sep + 3), n->substr(0, sep) == "http" ? 80u : 443u));
  }
}

bool OriginPolicy::own_host(const HostPort& h) const {
  if (h.port != port_) return false;
  return is_loopback_name(h.host) || h.host == bind_ || (wildcard_ && is_ip(h.host));
}

bool OriginPolicy::host_allowed(const std::string& host) const {
  const auto h = parse_host(host, 80);
  if (!h) return false;
  if (own_host(*h)) return true;
  return std::any_of(allowed_hosts_.begin(), allowed_hosts_.end(),
                     [&](const HostPort& a) { return a.host == h->host && a.port == h->port; });
}

bool OriginPolicy::origin_allowed(const std::string& origin, const std::string& host) const {
  if (origin.empty()) return true;
  const auto n = normalise_origin(origin);
  if (!n) return false;  // "null" (sandboxed frames, files) and anything else unparsable
  if (std::find(allowed_origins_.begin(), allowed_origins_.end(), *n) != allowed_origins_.end()) return true;
  if (n->rfind("http://", 0) != 0) return false;  // the server itself serves plain HTTP only
  const auto o = parse_host(n->substr(7), 80);
  if (!o || o->port != port_) return false;
  // The page the server itself served under the name the browser used (Host), or under a loopback/bound name.
  const auto h = parse_host(host, 80);
  if (h && host_allowed(host) && h->host == o->host && h->port == o->port) return true;
  return is_loopback_name(o->host) || o->host == bind_;
}

}  // namespace marops::server
