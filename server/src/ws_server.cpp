#include "ws_server.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <chrono>
#include <condition_variable>
#include <iostream>

#include <boost/asio/ip/address.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include "foxglove_session.hpp"
#include "marops/core/version.hpp"
#include "origin.hpp"
#include "realtime.hpp"
#include "session.hpp"
#include "telemetry.hpp"

namespace marops::server {

bool is_loopback_address(const std::string& address) {
  if (address == "localhost") return true;
  boost::system::error_code ec;
  const auto a = boost::asio::ip::make_address(address, ec);
  return !ec && a.is_loopback();
}

namespace {
using Endpoint = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;

std::string request_path(const Endpoint::connection_ptr& con) {
  const std::string resource = con->get_resource();
  return resource.substr(0, resource.find('?'));
}
}  // namespace

class WsServer::Impl {
 public:
  Impl(SimulationHost& host, ServerOptions options)
      : host_(host),
        options_(std::move(options)),
        session_(SessionConfig{std::string("marops ") + version_string, options_.token, options_.limits}, clock_,
                 host.inbox(), [&host] { return host.status(); }),
        foxglove_(foxglove::Config{std::string("marops ") + version_string, options_.foxglove_rate_hz,
                                   std::to_string(std::chrono::system_clock::now().time_since_epoch().count())},
                  session_),
        origins_(options_.bind_address, options_.port, options_.allowed_origins) {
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

    host_.set_scenario_listener([this](std::shared_ptr<const LoadedScenario> s) {
      boost::asio::post(io_, [this, s] {
        deliver([&](SessionOutput& out) { session_.set_scenario(s, out); });
        foxglove::Output fox;
        foxglove_.set_scenario(s, fox);
        send_foxglove(fox);
      });
    });
    host_.set_state_listener([this] { boost::asio::post(io_, [this] { broadcast_status(); }); });
  }

  ~Impl() { stop(); }

  void start() {
    SessionOutput none;
    session_.set_scenario(host_.scenario(), none);  // no client yet
    foxglove::Output no_client;
    foxglove_.set_scenario(host_.scenario(), no_client);
    boost::system::error_code ec;
    const auto address = boost::asio::ip::make_address(
        options_.bind_address == "localhost" ? std::string("127.0.0.1") : options_.bind_address, ec);
    if (ec) throw std::runtime_error("--bind " + options_.bind_address + ": not an IP address");
    websocketpp::lib::error_code wec;
    endpoint_.listen(boost::asio::ip::tcp::endpoint(address, options_.port), wec);
    if (wec) {
      throw std::runtime_error("cannot listen on " + options_.bind_address + ":" + std::to_string(options_.port) +
                               ": " + wec.message());
    }
    endpoint_.start_accept(wec);
    if (wec) throw std::runtime_error("cannot accept: " + wec.message());
    boost::system::error_code local_ec;
    port_ = endpoint_.get_local_endpoint(local_ec).port();
    origins_ = OriginPolicy(options_.bind_address, port_, options_.allowed_origins);
    status_timer_ = std::make_unique<boost::asio::steady_timer>(io_);
    deadman_timer_ = std::make_unique<boost::asio::steady_timer>(io_);
    arm_status_timer();
    arm_deadman_timer();
    // The host's frames: its eventfd, duplicated (the descriptor object closes its own), wakes this thread.
    const int fd = dup(host_.frames().wake_fd());
    if (fd < 0) throw std::runtime_error(std::string("cannot watch the frame ring: ") + std::strerror(errno));
    frame_wake_ = std::make_unique<boost::asio::posix::stream_descriptor>(io_, fd);
    arm_frame_wake();
    thread_ = std::thread([this] {
      set_thread_name("marops-net");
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
      if (frame_wake_) {
        boost::system::error_code cancel_ec;
        frame_wake_->cancel(cancel_ec);
      }
      if (signals_) signals_->cancel();
      for (auto& [hdl, id] : connections_) endpoint_.close(hdl, websocketpp::close::status::going_away, "server stopping", ec);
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

  // Runs one session call and carries out what it produced.
  template <class F>
  void deliver(F&& call) {
    SessionOutput out;
    call(out);
    foxglove::Output fox;
    for (const auto& m : out.messages) {
      if (foxglove_.has(m.to)) {
        foxglove_.from_session(m.to, m.text, fox);
        continue;
      }
      const auto it = handles_.find(m.to);
      if (it != handles_.end()) send(it->second, m.text);
    }
    send_foxglove(fox);
    for (const auto& c : out.close) {
      const auto it = handles_.find(c.client);
      websocketpp::lib::error_code ec;
      if (it != handles_.end()) endpoint_.close(it->second, websocketpp::close::status::policy_violation, c.reason, ec);
    }
    for (const auto& r : out.sim) forward(r);
  }

  // A sim command to the simulation thread; its answer comes back to this thread.
  void forward(const SimRequest& r) {
    host_.request(r.command, [this, client = r.client, id = r.id](const std::optional<protocol::ProtocolError>& error) {
      std::string text = error ? protocol::encode_error(id, error->code(), error->what(), error->field())
                               : protocol::encode_ack(id, "sim");
      boost::asio::post(io_, [this, client, text = std::move(text)] {
        if (foxglove_.has(client)) {
          foxglove::Output fox;
          foxglove_.from_session(client, text, fox);
          send_foxglove(fox);
          return;
        }
        const auto it = handles_.find(client);
        if (it != handles_.end()) send(it->second, text);
      });
    });
  }

  // Foxglove frames; message data and time frames are skipped for a client whose send buffer is full.
  void send_foxglove(const foxglove::Output& fox) {
    for (const auto& m : fox.messages) {
      const auto it = handles_.find(m.to);
      if (it == handles_.end()) continue;
      websocketpp::lib::error_code ec;
      auto con = endpoint_.get_con_from_hdl(it->second, ec);
      if (ec || !con) continue;
      if (m.droppable && con->get_buffered_amount() > options_.limits.max_send_buffer_bytes) continue;
      con->send(m.data, m.binary ? websocketpp::frame::opcode::binary : websocketpp::frame::opcode::text);
    }
  }

  void broadcast_status() {
    deliver([&](SessionOutput& out) { session_.broadcast(session_.status_message(nullptr), out); });
  }

  // ---- HTTP and the handshake ----
  // The Host rule (DNS rebinding) for every request; origin.hpp.
  bool host_refused(const Endpoint::connection_ptr& con) {
    if (origins_.host_allowed(con->get_request_header("Host"))) return false;
    con->set_status(static_cast<websocketpp::http::status_code::value>(421));
    con->replace_header("Content-Type", "text/plain; charset=utf-8");
    con->set_body("misdirected request: the Host header does not name this server\n");
    return true;
  }

  bool on_validate(Hdl h) {
    auto con = endpoint_.get_con_from_hdl(h);
    if (host_refused(con)) return false;
    if (!origins_.origin_allowed(con->get_request_header("Origin"), con->get_request_header("Host"))) {
      con->set_status(websocketpp::http::status_code::forbidden);
      con->replace_header("Content-Type", "text/plain; charset=utf-8");
      con->set_body("forbidden: the page's origin may not open this server's WebSocket (marops serve --allow-origin)\n");
      return false;
    }
    // marops.v1 (also without a subprotocol) at /ws; foxglove.websocket.v1 at / and /ws (docs/foxglove.md).
    const auto& offered = con->get_requested_subprotocols();
    const auto offers = [&](const char* name) { return std::find(offered.begin(), offered.end(), name) != offered.end(); };
    const bool foxglove = !offers(protocol::protocol_version) && offers(foxglove::subprotocol);
    const std::string path = request_path(con);
    if (path != "/ws" && !(foxglove && path == "/")) {
      con->set_status(websocketpp::http::status_code::not_found);
      return false;
    }
    if (offered.empty()) return true;
    if (!foxglove && !offers(protocol::protocol_version)) {
      con->set_status(websocketpp::http::status_code::bad_request, "subprotocol marops.v1 or foxglove.websocket.v1 required");
      return false;
    }
    if (foxglove) {
      // No message of that protocol carries a token: it comes in the URL's query, and a wrong one is refused here.
      const auto token = foxglove::query_parameter(con->get_resource(), "token");
      if (token && !options_.token.empty() && *token != options_.token) {
        con->set_status(websocketpp::http::status_code::unauthorized);
        con->replace_header("Content-Type", "text/plain; charset=utf-8");
        con->set_body("unauthorized: wrong token\n");
        return false;
      }
    }
    con->select_subprotocol(foxglove ? foxglove::subprotocol : protocol::protocol_version);
    return true;
  }

  void on_http(Hdl h) {
    auto con = endpoint_.get_con_from_hdl(h);
    if (host_refused(con)) return;
    static const std::string no_hull;
    const auto scenario = host_.scenario();
    const HttpResponse r = http_response(request_path(con), options_.web_dir, host_.status(), session_.clients(),
                                         scenario ? scenario->hull_json : no_hull);
    con->set_status(static_cast<websocketpp::http::status_code::value>(r.status));
    con->replace_header("Content-Type", r.content_type);
    if (r.no_cache) con->replace_header("Cache-Control", "no-cache");
    con->set_body(r.body);
  }

  // ---- connections ----
  void on_open(Hdl h) {
    if (closing_) return;
    std::string refusal;
    websocketpp::lib::error_code con_ec;
    auto con = endpoint_.get_con_from_hdl(h, con_ec);
    if (!con_ec && con && con->get_subprotocol() == foxglove::subprotocol) {
      open_foxglove(h, *con);
      return;
    }
    const auto id = session_.open(refusal);
    admit(h, id, refusal, "");
  }

  // Registers the connection of a client its session took (id), or sends a refused one the refusal and closes it.
  // kind: "" or " (foxglove)", for the log line.
  bool admit(Hdl h, const std::optional<ClientId>& id, const std::string& refusal, const char* kind) {
    if (!id) {
      send(h, refusal);
      websocketpp::lib::error_code ec;
      endpoint_.close(h, websocketpp::close::status::try_again_later, "too many clients", ec);
      return false;
    }
    if (!options_.quiet) std::cerr << "marops serve: client " << session_.client_name(*id) << kind << " connected\n";
    connections_.emplace(h, *id);
    handles_.emplace(*id, h);
    return true;
  }

  void open_foxglove(Hdl h, Endpoint::connection_type& con) {
    std::string refusal;
    SessionOutput session_out;
    foxglove::Output fox;
    const auto id = foxglove_.open(foxglove::query_parameter(con.get_resource(), "token"), refusal, session_out, fox);
    if (!admit(h, id, refusal, " (foxglove)")) return;
    send_foxglove(fox);
    deliver([&](SessionOutput& out) { out = std::move(session_out); });
  }

  void on_close(Hdl h) {
    const auto it = connections_.find(h);
    if (it == connections_.end()) return;
    const ClientId id = it->second;
    if (!options_.quiet) std::cerr << "marops serve: client " << session_.client_name(id) << " disconnected\n";
    connections_.erase(it);
    handles_.erase(id);
    const bool foxglove = foxglove_.has(id);
    if (closing_) {
      SessionOutput ignored;
      if (foxglove) foxglove_.close(id, ignored);
      else session_.close(id, ignored);
      return;
    }
    deliver([&](SessionOutput& out) {
      if (foxglove) foxglove_.close(id, out);
      else session_.close(id, out);
    });
  }

  void on_message(Hdl h, Endpoint::message_ptr m) {
    const auto it = connections_.find(h);
    if (it == connections_.end() || closing_) return;
    const bool binary = m->get_opcode() != websocketpp::frame::opcode::text;
    if (foxglove_.has(it->second)) {
      foxglove::Output fox;
      deliver([&](SessionOutput& out) { foxglove_.receive(it->second, m->get_payload(), binary, out, fox); });
      send_foxglove(fox);
      return;
    }
    deliver([&](SessionOutput& out) { session_.receive(it->second, m->get_payload(), binary, out); });
  }

  // ---- simulation events (network thread) ----
  // Each wake-up takes every frame the stepping thread has committed since the last one.
  void arm_frame_wake() {
    frame_wake_->async_read_some(boost::asio::buffer(&frame_wake_count_, sizeof frame_wake_count_),
                                 [this](const boost::system::error_code& ec, std::size_t) {
                                   if (ec || closing_) return;
                                   FrameRing& ring = host_.frames();
                                   while (const Frame* f = ring.front()) {
                                     on_frame(*f);
                                     ring.pop();
                                   }
                                   arm_frame_wake();
                                 });
  }

  void on_frame(const Frame& frame) {
    const LoadedScenario* scenario = session_.scenario();
    if (closing_ || !scenario || frame.generation != scenario->generation) return;
    for (const auto& a : frame.alarms) {
      deliver([&](SessionOutput& out) {
        session_.alarm(protocol::AlarmInfo{a.name, a.raised, a.t, a.value, a.threshold, a.message}, out);
      });
    }
    foxglove::Output fox;
    foxglove_.frame(frame, fox);
    send_foxglove(fox);
    telemetry_.begin(frame);
    for (auto& [hdl, id] : connections_) {
      Subscription* s = session_.due(id, frame.generation, frame.step);
      if (!s) continue;
      websocketpp::lib::error_code ec;
      auto con = endpoint_.get_con_from_hdl(hdl, ec);
      if (ec || !con) continue;
      if (con->get_buffered_amount() > options_.limits.max_send_buffer_bytes) {
        ++s->dropped;
        continue;
      }
      con->send(telemetry_.message(*s), websocketpp::frame::opcode::text);
    }
  }

  // ---- timers ----
  void arm_status_timer() {
    status_timer_->expires_after(std::chrono::seconds(1));
    status_timer_->async_wait([this](const boost::system::error_code& ec) {
      if (ec || closing_) return;
      broadcast_status();
      arm_status_timer();
    });
  }

  void arm_deadman_timer() {
    deadman_timer_->expires_after(std::chrono::milliseconds(20));
    deadman_timer_->async_wait([this](const boost::system::error_code& ec) {
      if (ec || closing_) return;
      deliver([&](SessionOutput& out) { session_.tick(out); });
      arm_deadman_timer();
    });
  }

  SimulationHost& host_;
  ServerOptions options_;
  SteadyClock clock_;
  Session session_;
  foxglove::FoxgloveSession foxglove_;
  OriginPolicy origins_;
  TelemetryEncoder telemetry_;
  boost::asio::io_context io_;
  Endpoint endpoint_;
  std::thread thread_;
  unsigned short port_ = 0;
  bool stopped_ = false;
  bool closing_ = false;
  std::map<Hdl, ClientId, std::owner_less<Hdl>> connections_;
  std::map<ClientId, Hdl> handles_;
  std::unique_ptr<boost::asio::steady_timer> status_timer_, deadman_timer_;
  std::unique_ptr<boost::asio::signal_set> signals_;
  std::unique_ptr<boost::asio::posix::stream_descriptor> frame_wake_;
  std::uint64_t frame_wake_count_ = 0;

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
