#include "ws_server.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>
#include <unordered_map>

#include <boost/asio/ip/address.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include "marops/core/version.hpp"

namespace marops::server {

namespace fs = std::filesystem;
using nlohmann::json;
using protocol::ErrorCode;
using protocol::ProtocolError;
using steady = std::chrono::steady_clock;

bool is_loopback_address(const std::string& address) {
  if (address == "localhost") return true;
  boost::system::error_code ec;
  const auto a = boost::asio::ip::make_address(address, ec);
  return !ec && a.is_loopback();
}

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

using Endpoint = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;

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

struct Held {
  std::string name;
  VariableHandle handle;
  double value = 0.0;
  steady::time_point refreshed;
};

struct Session {
  std::string id;
  std::string name;
  bool hello = false;
  bool authorized = false;
  // telemetry
  bool subscribed = false;
  std::uint64_t generation = 0;
  std::vector<std::size_t> selection;
  std::string selection_key;
  int decimation = 1;
  std::uint64_t dropped = 0;
  // rate limit (token bucket) and flood detection
  double tokens = 0.0;
  steady::time_point refilled;
  steady::time_point last_rate_error{};
  steady::time_point window_start;
  std::size_t window_count = 0;
  // set-points this session holds as the controller (dead-man)
  std::uint64_t held_generation = 0;
  std::map<std::size_t, Held> held;
};

struct AlarmDef {
  std::string name;
  std::vector<std::size_t> indices;
  double limit = 0.0;
  bool active = false;
};

}  // namespace

class WsServer::Impl {
 public:
  Impl(SimulationHost& host, ServerOptions options) : host_(host), options_(std::move(options)) {
    if (!is_loopback_address(options_.bind_address) && options_.token.empty()) {
      throw std::runtime_error("binding " + options_.bind_address +
                               " (not loopback) needs --token: clients must present it to take control");
    }
    endpoint_.clear_access_channels(websocketpp::log::alevel::all);
    endpoint_.clear_error_channels(websocketpp::log::elevel::all);
    if (!options_.quiet) endpoint_.set_error_channels(websocketpp::log::elevel::fatal);
    endpoint_.init_asio(&io_);
    endpoint_.set_reuse_addr(true);
    endpoint_.set_max_message_size(options_.limits.max_message_bytes);
    endpoint_.set_validate_handler([this](Hdl h) { return on_validate(h); });
    endpoint_.set_open_handler([this](Hdl h) { on_open(h); });
    endpoint_.set_close_handler([this](Hdl h) { on_close(h); });
    endpoint_.set_fail_handler([this](Hdl h) { on_close(h); });
    endpoint_.set_http_handler([this](Hdl h) { on_http(h); });
    // Small frames both ways (set-points in, telemetry out): no Nagle delay. Set once the TCP connection exists (the
    // socket-init handler runs before the socket is open).
    endpoint_.set_tcp_post_init_handler([this](Hdl h) {
      websocketpp::lib::error_code ec;
      auto con = endpoint_.get_con_from_hdl(h, ec);
      if (ec || !con) return;
      boost::system::error_code option_ec;
      con->get_socket().set_option(boost::asio::ip::tcp::no_delay(true), option_ec);
    });
    endpoint_.set_message_handler([this](Hdl h, Endpoint::message_ptr m) { on_message(h, m); });

    host_.set_frame_listener([this](std::shared_ptr<const Frame> f) {
      boost::asio::post(io_, [this, f] { on_frame(*f); });
    });
    host_.set_scenario_listener([this](std::shared_ptr<const LoadedScenario> s) {
      boost::asio::post(io_, [this, s] { on_scenario(s); });
    });
    host_.set_state_listener([this] { boost::asio::post(io_, [this] { broadcast(status_text(nullptr)); }); });
  }

  ~Impl() { stop(); }

  void start() {
    scenario_ = host_.scenario();
    setup_alarms();
    boost::system::error_code ec;
    const auto address = boost::asio::ip::make_address(
        options_.bind_address == "localhost" ? std::string("127.0.0.1") : options_.bind_address, ec);
    if (ec) throw std::runtime_error("--bind " + options_.bind_address + ": not an IP address");
    websocketpp::lib::error_code wec;
    endpoint_.listen(boost::asio::ip::tcp::endpoint(address, options_.port), wec);
    if (wec) throw std::runtime_error("cannot listen on " + options_.bind_address + ":" + std::to_string(options_.port) + ": " + wec.message());
    endpoint_.start_accept(wec);
    if (wec) throw std::runtime_error("cannot accept: " + wec.message());
    boost::system::error_code local_ec;
    const boost::asio::ip::tcp::endpoint local = endpoint_.get_local_endpoint(local_ec);
    port_ = local.port();
    status_timer_ = std::make_unique<boost::asio::steady_timer>(io_);
    deadman_timer_ = std::make_unique<boost::asio::steady_timer>(io_);
    arm_status_timer();
    arm_deadman_timer();
    thread_ = std::thread([this] {
      try {
        io_.run();
      } catch (const std::exception& e) {
        std::cerr << "marops serve: network thread stopped: " << e.what() << "\n";
      }
    });
  }

  void wait_for_signal() {
    boost::asio::post(io_, [this] {
      signals_ = std::make_unique<boost::asio::signal_set>(io_, SIGINT, SIGTERM);
      signals_->async_wait([this](const boost::system::error_code& ec, int) {
        if (ec) return;
        std::lock_guard<std::mutex> lock(signal_mutex_);
        signalled_ = true;
        signal_cv_.notify_all();
      });
    });
    std::unique_lock<std::mutex> lock(signal_mutex_);
    signal_cv_.wait(lock, [this] { return signalled_; });
  }

  void stop() {
    if (stopped_) return;
    stopped_ = true;
    {
      std::lock_guard<std::mutex> lock(signal_mutex_);
      signalled_ = true;
      signal_cv_.notify_all();
    }
    if (!thread_.joinable()) return;
    boost::asio::post(io_, [this] {
      closing_ = true;
      websocketpp::lib::error_code ec;
      endpoint_.stop_listening(ec);
      if (status_timer_) status_timer_->cancel();
      if (deadman_timer_) deadman_timer_->cancel();
      if (signals_) signals_->cancel();
      for (auto& [hdl, session] : sessions_) endpoint_.close(hdl, websocketpp::close::status::going_away, "server stopping", ec);
      // Give the closing handshakes a moment, then stop the loop.
      auto timer = std::make_shared<boost::asio::steady_timer>(io_, std::chrono::milliseconds(200));
      timer->async_wait([this, timer](const boost::system::error_code&) { io_.stop(); });
    });
    thread_.join();
  }

  unsigned short port() const { return port_; }

 private:
  // ---- sending ----
  void send(Hdl h, const std::string& text) {
    websocketpp::lib::error_code ec;
    endpoint_.send(h, text, websocketpp::frame::opcode::text, ec);
  }
  void send_error(Hdl h, const json& id, ErrorCode code, const std::string& message, const std::string& field = {}) {
    send(h, protocol::encode_error(id, code, message, field));
  }
  void broadcast(const std::string& text) {
    for (auto& [hdl, s] : sessions_) {
      if (s.hello) send(hdl, text);
    }
  }

  std::optional<std::string> controller_id() const {
    if (!controller_) return std::nullopt;
    const auto it = sessions_.find(*controller_);
    if (it == sessions_.end()) return std::nullopt;
    return it->second.id;
  }

  std::string status_text(const json& id) {
    const HostStatus h = host_.status();
    protocol::StatusInfo s;
    s.state = h.state;
    s.t = to_seconds(h.time);
    s.step = h.step;
    s.scenario = h.scenario;
    s.run_id = h.run_id;
    s.rtf_target = h.pacer.target_factor;
    s.rtf_total = h.pacer.total_factor;
    s.rtf_rolling = h.pacer.rolling_factor;
    s.lateness_p50_s = h.pacer.lateness_p50_s;
    s.lateness_p99_s = h.pacer.lateness_p99_s;
    s.lateness_max_s = h.pacer.lateness_max_s;
    s.overruns = h.pacer.overruns;
    s.clients = sessions_.size();
    s.controller = controller_id();
    s.failure = h.failure;
    return protocol::encode_status(id, s);
  }

  void broadcast_control() {
    const auto holder = controller_id();
    std::string holder_name;
    if (controller_) holder_name = sessions_.at(*controller_).name;
    for (auto& [hdl, s] : sessions_) {
      if (!s.hello) continue;
      const bool you = controller_ && !controller_->owner_before(hdl) && !hdl.owner_before(*controller_);
      send(hdl, protocol::encode_control(nullptr, holder, holder_name, you));
    }
  }

  // ---- HTTP ----
  bool on_validate(Hdl h) {
    auto con = endpoint_.get_con_from_hdl(h);
    std::string resource = con->get_resource();
    resource = resource.substr(0, resource.find('?'));
    if (resource != "/ws") {
      con->set_status(websocketpp::http::status_code::not_found);
      return false;
    }
    const auto& offered = con->get_requested_subprotocols();
    if (offered.empty()) return true;
    if (std::find(offered.begin(), offered.end(), protocol::protocol_version) == offered.end()) {
      con->set_status(websocketpp::http::status_code::bad_request, "subprotocol marops.v1 required");
      return false;
    }
    con->select_subprotocol(protocol::protocol_version);
    return true;
  }

  void on_http(Hdl h) {
    auto con = endpoint_.get_con_from_hdl(h);
    std::string resource = con->get_resource();
    resource = resource.substr(0, resource.find('?'));
    if (resource == "/healthz") {
      const HostStatus s = host_.status();
      json body{{"status", "ok"}, {"state", protocol::to_string(s.state)}, {"t", to_seconds(s.time)}, {"step", s.step},
                {"clients", sessions_.size()}, {"scenario", s.scenario},
                {"rtf", json{{"target", s.pacer.target_factor}, {"total", std::isfinite(s.pacer.total_factor) ? s.pacer.total_factor : 0.0}}},
                {"lateness_s", json{{"p50", s.pacer.lateness_p50_s}, {"p99", s.pacer.lateness_p99_s}, {"max", s.pacer.lateness_max_s}}},
                {"overruns", s.pacer.overruns}, {"paced_steps", s.pacer.paced_steps}};
      con->set_status(websocketpp::http::status_code::ok);
      con->replace_header("Content-Type", "application/json");
      con->set_body(body.dump());
      return;
    }
    std::error_code ec;
    const bool have_web = !options_.web_dir.empty() && fs::is_directory(options_.web_dir, ec);
    if (!have_web) {
      if (resource == "/" || resource == "/index.html") {
        con->set_status(websocketpp::http::status_code::ok);
        con->replace_header("Content-Type", "text/html; charset=utf-8");
        con->set_body(builtin_page);
      } else {
        con->set_status(websocketpp::http::status_code::not_found);
        con->set_body("not found\n");
      }
      return;
    }
    const auto path = static_file_path(options_.web_dir, resource);
    if (!path) {
      con->set_status(websocketpp::http::status_code::forbidden);
      con->set_body("forbidden\n");
      return;
    }
    std::ifstream in(*path, std::ios::binary);
    if (!in || !fs::is_regular_file(*path, ec)) {
      con->set_status(websocketpp::http::status_code::not_found);
      con->set_body("not found\n");
      return;
    }
    std::ostringstream body;
    body << in.rdbuf();
    con->set_status(websocketpp::http::status_code::ok);
    con->replace_header("Content-Type", content_type(*path));
    con->replace_header("Cache-Control", "no-cache");
    con->set_body(body.str());
  }

  // ---- connections ----
  void on_open(Hdl h) {
    if (closing_) return;
    if (sessions_.size() >= options_.limits.max_clients) {
      send_error(h, nullptr, ErrorCode::too_many_clients,
                 "the server has " + std::to_string(options_.limits.max_clients) + " clients already");
      websocketpp::lib::error_code ec;
      endpoint_.close(h, websocketpp::close::status::try_again_later, "too many clients", ec);
      return;
    }
    Session s;
    s.id = "c" + std::to_string(++session_counter_);
    s.tokens = options_.limits.message_burst;
    s.refilled = s.window_start = steady::now();
    s.authorized = options_.token.empty();
    if (!options_.quiet) std::cerr << "marops serve: client " << s.id << " connected\n";
    sessions_.emplace(h, std::move(s));
  }

  void on_close(Hdl h) {
    const auto it = sessions_.find(h);
    if (it == sessions_.end()) return;
    const bool was_controller = controller_ && !controller_->owner_before(h) && !h.owner_before(*controller_);
    if (was_controller) release_control(it->second);
    if (!options_.quiet) std::cerr << "marops serve: client " << it->second.id << " disconnected\n";
    sessions_.erase(it);
    if (was_controller && !closing_) broadcast_control();
  }

  bool is_controller(Hdl h) const {
    return controller_ && !controller_->owner_before(h) && !h.owner_before(*controller_);
  }

  // Sets every set-point the controller touched back to zero and gives the lease up.
  void release_control(Session& s) {
    zero_held(s, "release");
    controller_.reset();
  }

  void zero_held(Session& s, const std::string& why) {
    std::vector<Command> commands;
    for (auto& [index, held] : s.held) {
      Command c;
      c.variable = held.name;
      c.target = held.handle;
      c.real_value = 0.0;
      c.source = s.id + ":" + why;
      commands.push_back(std::move(c));
    }
    if (!commands.empty()) host_.push_commands(s.held_generation, std::move(commands));
    s.held.clear();
  }

  // ---- messages ----
  bool admit(Hdl h, Session& s) {
    const auto now = steady::now();
    const double elapsed = std::chrono::duration<double>(now - s.refilled).count();
    s.refilled = now;
    s.tokens = std::min(options_.limits.message_burst, s.tokens + elapsed * options_.limits.max_messages_per_s);
    if (now - s.window_start > std::chrono::seconds(2)) {
      s.window_start = now;
      s.window_count = 0;
    }
    ++s.window_count;
    if (static_cast<double>(s.window_count) > 10.0 * options_.limits.max_messages_per_s + options_.limits.message_burst) {
      websocketpp::lib::error_code ec;
      endpoint_.close(h, websocketpp::close::status::policy_violation, "message flood", ec);
      return false;
    }
    if (s.tokens < 1.0) {
      if (now - s.last_rate_error >= std::chrono::seconds(1)) {
        s.last_rate_error = now;
        send_error(h, nullptr, ErrorCode::rate_limited,
                   "more than " + std::to_string(static_cast<int>(options_.limits.max_messages_per_s)) +
                       " messages per second: messages are being dropped");
      }
      return false;
    }
    s.tokens -= 1.0;
    return true;
  }

  void on_message(Hdl h, Endpoint::message_ptr m) {
    const auto it = sessions_.find(h);
    if (it == sessions_.end() || closing_) return;
    Session& s = it->second;
    if (!admit(h, s)) return;
    if (m->get_opcode() != websocketpp::frame::opcode::text) {
      send_error(h, nullptr, ErrorCode::bad_message, "binary frames are not part of marops.v1; send JSON text");
      return;
    }
    protocol::DecodedMessage decoded;
    try {
      decoded = protocol::decode_client_message(m->get_payload());
    } catch (const ProtocolError& e) {
      send(h, protocol::encode_error(e));
      return;
    }
    try {
      dispatch(h, s, decoded);
    } catch (const ProtocolError& e) {
      send_error(h, decoded.id, e.code(), e.what(), e.field());
    } catch (const std::exception& e) {
      send_error(h, decoded.id, ErrorCode::internal, e.what());
    }
  }

  void require_control(Hdl h, const Session& s, const char* what) {
    if (!is_controller(h)) {
      const auto holder = controller_id();
      throw ProtocolError(ErrorCode::not_controller,
                          std::string(what) + " needs the control lease (control_acquire)" +
                              (holder ? "; it is held by " + *holder : std::string()) + (s.hello ? "" : ""));
    }
  }

  void dispatch(Hdl h, Session& s, const protocol::DecodedMessage& d) {
    const auto& msg = d.message;
    if (!s.hello && !std::holds_alternative<protocol::Hello>(msg)) {
      throw ProtocolError(ErrorCode::hello_required, "send hello (protocol marops.v1) first");
    }
    if (const auto* hello = std::get_if<protocol::Hello>(&msg)) {
      if (hello->token && !options_.token.empty()) {
        if (*hello->token != options_.token) throw ProtocolError(ErrorCode::unauthorized, "wrong token", "token");
        s.authorized = true;
      }
      s.hello = true;
      s.name = hello->client;
      const auto holder = controller_id();
      send(h, protocol::encode_welcome(d.id, std::string("marops ") + version_string, s.id, scenario_->info,
                                       scenario_->catalogue, options_.limits, holder, is_controller(h), host_.status().state));
    } else if (const auto* sub = std::get_if<protocol::Subscribe>(&msg)) {
      if (sub->variables.size() > options_.limits.max_subscription_variables) {
        throw ProtocolError(ErrorCode::out_of_range, "too many variables in one subscription", "variables");
      }
      auto selection = scenario_->catalogue.resolve_selection(sub->variables);
      if (selection.size() > options_.limits.max_subscription_variables) {
        throw ProtocolError(ErrorCode::out_of_range,
                            "the patterns match " + std::to_string(selection.size()) + " variables; at most " +
                                std::to_string(options_.limits.max_subscription_variables),
                            "variables");
      }
      const double step_rate = scenario_->info.step_rate_hz();
      const double rate = sub->rate_hz ? std::min(*sub->rate_hz, step_rate) : step_rate;
      s.decimation = std::max(1, static_cast<int>(std::lround(step_rate / rate)));
      s.selection = std::move(selection);
      s.selection_key.clear();
      for (const auto i : s.selection) s.selection_key += std::to_string(i) + ",";
      s.generation = scenario_->generation;
      s.subscribed = true;
      std::vector<std::string> names;
      for (const auto i : s.selection) names.push_back(scenario_->catalogue.variables()[i].name);
      send(h, protocol::encode_subscribed(d.id, names, step_rate / s.decimation, s.decimation));
    } else if (std::holds_alternative<protocol::Unsubscribe>(msg)) {
      s.subscribed = false;
      send(h, protocol::encode_ack(d.id, "unsubscribe"));
    } else if (const auto* sp = std::get_if<protocol::Setpoint>(&msg)) {
      require_control(h, s, "setpoint");
      const auto& catalogue = scenario_->catalogue;
      std::vector<std::size_t> indices;
      for (const auto& v : sp->values) indices.push_back(catalogue.check_setpoint(v));  // all or nothing
      if (s.held_generation != scenario_->generation) {
        s.held.clear();
        s.held_generation = scenario_->generation;
      }
      std::vector<Command> commands;
      const auto now = steady::now();
      for (std::size_t k = 0; k < indices.size(); ++k) {
        const auto& info = catalogue.variables()[indices[k]];
        Command c;
        c.variable = info.name;
        c.target = info.handle;
        c.real_value = sp->values[k].value;
        c.source = s.id;
        c.received_wall_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(now.time_since_epoch()).count();
        commands.push_back(std::move(c));
        Held& held = s.held[indices[k]];
        held.name = info.name;
        held.handle = info.handle;
        held.value = sp->values[k].value;
        held.refreshed = now;
      }
      if (!host_.push_commands(scenario_->generation, std::move(commands))) {
        throw ProtocolError(ErrorCode::unknown_variable, "the scenario changed; the set-points were not applied", "values");
      }
      if (!d.id.is_null()) send(h, protocol::encode_ack(d.id, "setpoint"));
    } else if (const auto* env = std::get_if<protocol::Environment>(&msg)) {
      require_control(h, s, "environment");
      const auto assignments = scenario_->catalogue.environment_assignments(*env);
      std::vector<Command> commands;
      for (const auto& [index, value] : assignments) {
        const auto& info = scenario_->catalogue.variables()[index];
        Command c;
        c.variable = info.name;
        c.target = info.handle;
        c.real_value = value;
        c.source = s.id + ":environment";
        commands.push_back(std::move(c));
      }
      host_.push_commands(scenario_->generation, std::move(commands));
      if (!d.id.is_null()) send(h, protocol::encode_ack(d.id, "environment"));
    } else if (const auto* acquire = std::get_if<protocol::ControlAcquire>(&msg)) {
      if (!options_.token.empty() && !s.authorized) {
        if (!acquire->token || *acquire->token != options_.token) {
          throw ProtocolError(ErrorCode::unauthorized, "this server needs a token to take control", "token");
        }
        s.authorized = true;
      }
      if (controller_ && !is_controller(h)) {
        throw ProtocolError(ErrorCode::lease_held, "control is held by " + *controller_id() +
                                                       (sessions_.at(*controller_).name.empty() ? "" : " (" + sessions_.at(*controller_).name + ")"));
      }
      const bool changed = !controller_;
      controller_ = h;
      send(h, protocol::encode_control(d.id, s.id, s.name, true));
      if (changed) broadcast_control_except(h);
    } else if (std::holds_alternative<protocol::ControlRelease>(msg)) {
      require_control(h, s, "control_release");
      release_control(s);
      send(h, protocol::encode_control(d.id, std::nullopt, "", false));
      broadcast_control_except(h);
    } else if (const auto* sim = std::get_if<protocol::SimCommand>(&msg)) {
      require_control(h, s, "sim");
      const json id = d.id;
      const std::string of = "sim";
      host_.request(*sim, [this, h, id](const std::optional<ProtocolError>& error) {
        // On the simulation thread: hand the answer to the network thread.
        std::string text = error ? protocol::encode_error(id, error->code(), error->what(), error->field())
                                 : protocol::encode_ack(id, "sim");
        boost::asio::post(io_, [this, h, text = std::move(text)] {
          if (sessions_.count(h)) send(h, text);
        });
      });
    } else if (std::holds_alternative<protocol::StatusRequest>(msg)) {
      send(h, status_text(d.id));
    } else if (const auto* ping = std::get_if<protocol::Ping>(&msg)) {
      send(h, protocol::encode_pong(d.id, ping->payload));
    }
  }

  void broadcast_control_except(Hdl except) {
    const auto holder = controller_id();
    std::string holder_name;
    if (controller_) holder_name = sessions_.at(*controller_).name;
    for (auto& [hdl, s] : sessions_) {
      if (!s.hello || (!hdl.owner_before(except) && !except.owner_before(hdl))) continue;
      send(hdl, protocol::encode_control(nullptr, holder, holder_name, is_controller(hdl)));
    }
  }

  // ---- simulation events (network thread) ----
  void on_frame(const Frame& frame) {
    if (closing_ || !scenario_ || frame.generation != scenario_->generation) return;
    evaluate_alarms(frame);
    prefixes_.clear();
    for (auto& [hdl, s] : sessions_) {
      if (!s.subscribed || s.generation != frame.generation || frame.step % s.decimation != 0) continue;
      websocketpp::lib::error_code ec;
      auto con = endpoint_.get_con_from_hdl(hdl, ec);
      if (ec || !con) continue;
      if (con->get_buffered_amount() > options_.limits.max_send_buffer_bytes) {
        ++s.dropped;
        continue;
      }
      auto pit = prefixes_.find(s.selection_key);
      if (pit == prefixes_.end()) {
        scratch_.resize(s.selection.size());
        for (std::size_t k = 0; k < s.selection.size(); ++k) scratch_[k] = frame.values[s.selection[k]];
        std::string prefix;
        protocol::telemetry_prefix(prefix, to_seconds(frame.time), frame.step, scratch_.data(), scratch_.size());
        pit = prefixes_.emplace(s.selection_key, std::move(prefix)).first;
      }
      std::string text = pit->second;
      protocol::finish_telemetry(text, s.dropped);
      con->send(text, websocketpp::frame::opcode::text);
    }
  }

  void on_scenario(std::shared_ptr<const LoadedScenario> scenario) {
    scenario_ = std::move(scenario);
    setup_alarms();
    const std::string text = protocol::encode_scenario(scenario_->info, scenario_->catalogue);
    for (auto& [hdl, s] : sessions_) {
      s.subscribed = false;
      s.held.clear();
      if (s.hello) send(hdl, text);
    }
  }

  void setup_alarms() {
    alarms_.clear();
    const auto& c = scenario_->catalogue;
    const auto find_suffix = [&c](const std::string& suffix) -> long {
      for (std::size_t i = 0; i < c.variables().size(); ++i) {
        const auto& n = c.variables()[i].name;
        if (n.size() >= suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0) return static_cast<long>(i);
      }
      return -1;
    };
    const auto add = [this](const std::string& name, std::vector<long> indices, double limit) {
      AlarmDef a;
      a.name = name;
      a.limit = limit;
      for (long i : indices) {
        if (i < 0) return;  // a variable is missing: this scenario has no such alarm
        a.indices.push_back(static_cast<std::size_t>(i));
      }
      alarms_.push_back(a);
    };
    add("overload", {c.find("crane.overload")}, 0.5);
    add("roll_limit", {c.find("vesselModel.cgShipMotion.angularDisplacement.roll")}, options_.roll_limit_rad);
    add("dp_drift", {c.find("vesselModel.cgShipMotion.ned.north"), c.find("vesselModel.cgShipMotion.ned.east"),
                     find_suffix(".ref.north"), find_suffix(".ref.east")},
        options_.dp_drift_limit_m);
    // Power: the plant's thrust-limiting factor when it has one (< 1: power management is limiting), else Ptot.
    if (find_suffix(".power_limit_factor") >= 0) {
      add("power_limit", {find_suffix(".power_limit_factor")}, 1.0);
    } else {
      add("power_limit", {find_suffix(".Ptot")}, options_.power_limit_w);
    }
    power_by_factor_ = find_suffix(".power_limit_factor") >= 0;
  }

  void evaluate_alarms(const Frame& frame) {
    for (auto& a : alarms_) {
      double value = 0.0;
      bool active = false;
      std::string message;
      const auto v = [&](std::size_t k) { return frame.values[a.indices[k]]; };
      if (a.name == "overload") {
        value = v(0);
        active = value >= a.limit;
        message = active ? "crane overload" : "crane load back within limits";
      } else if (a.name == "roll_limit") {
        value = std::fabs(v(0));
        active = value > a.limit;
        std::ostringstream m;
        m.precision(3);
        m << "roll " << value * 180.0 / M_PI << " deg, limit " << a.limit * 180.0 / M_PI << " deg";
        message = m.str();
      } else if (a.name == "dp_drift") {
        value = std::hypot(v(0) - v(2), v(1) - v(3));
        active = value > a.limit;
        std::ostringstream m;
        m.precision(3);
        m << "position " << value << " m from the DP reference, limit " << a.limit << " m";
        message = m.str();
      } else if (a.name == "power_limit" && power_by_factor_) {
        value = v(0);
        active = value < a.limit - 1e-3;
        std::ostringstream m;
        m.precision(3);
        m << "power management limits thrust to " << value * 100.0 << " %";
        message = m.str();
      } else if (a.name == "power_limit") {
        value = v(0);
        active = value > a.limit;
        std::ostringstream m;
        m.precision(4);
        m << "power " << value / 1000.0 << " kW, limit " << a.limit / 1000.0 << " kW";
        message = m.str();
      }
      if (active == a.active) continue;
      a.active = active;
      broadcast(protocol::encode_alarm(protocol::AlarmInfo{a.name, active, to_seconds(frame.time), value, a.limit, message}));
    }
  }

  // ---- timers ----
  void arm_status_timer() {
    status_timer_->expires_after(std::chrono::seconds(1));
    status_timer_->async_wait([this](const boost::system::error_code& ec) {
      if (ec || closing_) return;
      broadcast(status_text(nullptr));
      arm_status_timer();
    });
  }

  void arm_deadman_timer() {
    deadman_timer_->expires_after(std::chrono::milliseconds(20));
    deadman_timer_->async_wait([this](const boost::system::error_code& ec) {
      if (ec || closing_) return;
      check_deadman();
      arm_deadman_timer();
    });
  }

  void check_deadman() {
    if (!controller_) return;
    const auto it = sessions_.find(*controller_);
    if (it == sessions_.end()) return;
    Session& s = it->second;
    const auto timeout = std::chrono::duration<double>(options_.limits.deadman_timeout_s);
    const auto now = steady::now();
    std::vector<Command> commands;
    std::string names;
    for (auto& [index, held] : s.held) {
      if (held.value == 0.0 || now - held.refreshed <= timeout) continue;
      held.value = 0.0;
      Command c;
      c.variable = held.name;
      c.target = held.handle;
      c.real_value = 0.0;
      c.source = s.id + ":deadman";
      commands.push_back(std::move(c));
      names += (names.empty() ? "" : ", ") + held.name;
    }
    if (commands.empty()) return;
    host_.push_commands(s.held_generation, std::move(commands));
    const HostStatus st = host_.status();
    send(it->first, protocol::encode_alarm(protocol::AlarmInfo{
                        "deadman", true, to_seconds(st.time), std::nullopt, options_.limits.deadman_timeout_s,
                        "set-points not refreshed within the dead-man timeout fell back to zero: " + names}));
  }

  SimulationHost& host_;
  ServerOptions options_;
  boost::asio::io_context io_;
  Endpoint endpoint_;
  std::thread thread_;
  unsigned short port_ = 0;
  bool stopped_ = false;
  bool closing_ = false;

  std::map<Hdl, Session, std::owner_less<Hdl>> sessions_;
  std::optional<Hdl> controller_;
  std::uint64_t session_counter_ = 0;
  std::shared_ptr<const LoadedScenario> scenario_;
  std::vector<AlarmDef> alarms_;
  bool power_by_factor_ = false;
  std::unordered_map<std::string, std::string> prefixes_;
  std::vector<double> scratch_;
  std::unique_ptr<boost::asio::steady_timer> status_timer_, deadman_timer_;
  std::unique_ptr<boost::asio::signal_set> signals_;

  std::mutex signal_mutex_;
  std::condition_variable signal_cv_;
  bool signalled_ = false;
};

WsServer::WsServer(SimulationHost& host, ServerOptions options) : impl_(std::make_unique<Impl>(host, std::move(options))) {}
WsServer::~WsServer() = default;
void WsServer::start() { impl_->start(); }
void WsServer::wait_for_signal() { impl_->wait_for_signal(); }
void WsServer::stop() { impl_->stop(); }
unsigned short WsServer::port() const { return impl_->port(); }

}  // namespace marops::server
