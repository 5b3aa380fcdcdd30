#include "ws_client.hpp"

#include <map>
#include <stdexcept>
#include <thread>

#include <boost/asio/post.hpp>
#include <websocketpp/client.hpp>
#include <websocketpp/config/asio_no_tls_client.hpp>

#include "marops/config/json_reader.hpp"

namespace marops::client {

using nlohmann::json;
using WsClient = websocketpp::client<websocketpp::config::asio_client>;

class Client::Impl {
 public:
  Impl() {
    endpoint_.clear_access_channels(websocketpp::log::alevel::all);
    endpoint_.clear_error_channels(websocketpp::log::elevel::all);
    endpoint_.init_asio(&io_);
    // Set-points are small frames sent at a fixed rate: no Nagle delay (set once the TCP connection exists).
    endpoint_.set_tcp_post_init_handler([this](websocketpp::connection_hdl h) {
      websocketpp::lib::error_code ec;
      auto con = endpoint_.get_con_from_hdl(h, ec);
      if (ec || !con) return;
      boost::system::error_code option_ec;
      con->get_socket().set_option(boost::asio::ip::tcp::no_delay(true), option_ec);
    });
    endpoint_.set_open_handler([this](websocketpp::connection_hdl h) {
      auto con = endpoint_.get_con_from_hdl(h);
      std::lock_guard<std::mutex> lock(mutex_);
      open_ = true;
      opened_ = true;
      subprotocol_ = con->get_response_header("Sec-WebSocket-Protocol");
      cv_.notify_all();
    });
    const auto closed = [this](websocketpp::connection_hdl h) {
      auto con = endpoint_.get_con_from_hdl(h);
      std::lock_guard<std::mutex> lock(mutex_);
      open_ = false;
      closed_ = true;
      close_code_ = con->get_remote_close_code();
      failed_reason_ = con->get_ec().message();
      cv_.notify_all();
    };
    endpoint_.set_close_handler(closed);
    endpoint_.set_fail_handler(closed);
    endpoint_.set_message_handler([this](websocketpp::connection_hdl, WsClient::message_ptr m) {
      Received r;
      r.at = clock::now();
      try {
        r.message = config::parse_json(m->get_payload(), "server message");
      } catch (const config::JsonError&) {
        r.message = json{{"type", "<unparsable>"}, {"text", m->get_payload()}};
      }
      std::function<bool(const Received&)> observer;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        observer = observer_;
      }
      if (observer && !observer(r)) return;
      std::lock_guard<std::mutex> lock(mutex_);
      if (r.message.contains("type") && r.message["type"].is_string()) ++counts_[r.message["type"].get<std::string>()];
      queue_.push_back(std::move(r));
      cv_.notify_all();
    });
  }

  ~Impl() {
    close();
    io_.stop();
    if (thread_.joinable()) thread_.join();
  }

  void connect(const std::string& url, std::chrono::milliseconds timeout, const std::vector<std::string>& subprotocols) {
    websocketpp::lib::error_code ec;
    auto con = endpoint_.get_connection(url, ec);
    if (ec) throw std::runtime_error("cannot connect to " + url + ": " + ec.message());
    for (const auto& p : subprotocols) con->add_subprotocol(p);
    hdl_ = con->get_handle();
    endpoint_.connect(con);
    guard_ = std::make_unique<Guard>(io_.get_executor());
    thread_ = std::thread([this] { io_.run(); });
    std::unique_lock<std::mutex> lock(mutex_);
    if (!cv_.wait_for(lock, timeout, [this] { return open_ || closed_; })) {
      throw std::runtime_error("timeout connecting to " + url);
    }
    // A connection that opened and was closed at once by the server (e.g. too many clients: an error message, then a
    // close) did connect: its messages are queued for wait_*; only a handshake that never opened is a failure.
    if (!opened_) throw std::runtime_error("connection to " + url + " failed: " + failed_reason_);
  }

  void send(const std::string& text, websocketpp::frame::opcode::value op) {
    boost::asio::post(io_, [this, text, op] {
      websocketpp::lib::error_code ec;
      endpoint_.send(hdl_, text, op, ec);
    });
  }

  void close() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!open_) return;
    }
    boost::asio::post(io_, [this] {
      websocketpp::lib::error_code ec;
      endpoint_.close(hdl_, websocketpp::close::status::normal, "bye", ec);
    });
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, std::chrono::seconds(2), [this] { return closed_; });
  }

  std::optional<Received> wait_for(const std::function<bool(const json&)>& pred, std::chrono::milliseconds timeout) {
    const auto deadline = clock::now() + timeout;
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      while (!queue_.empty()) {
        Received r = std::move(queue_.front());
        queue_.pop_front();
        if (pred(r.message)) return r;
      }
      if (cv_.wait_until(lock, deadline, [this] { return !queue_.empty(); })) continue;
      return std::nullopt;
    }
  }

  using Guard = boost::asio::executor_work_guard<boost::asio::io_context::executor_type>;
  boost::asio::io_context io_;
  WsClient endpoint_;
  websocketpp::connection_hdl hdl_;
  std::unique_ptr<Guard> guard_;
  std::thread thread_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Received> queue_;
  std::map<std::string, std::uint64_t> counts_;
  std::function<bool(const Received&)> observer_;
  bool open_ = false, closed_ = false;
  bool opened_ = false;  // the handshake completed at some point (open_ goes false again on close)
  int close_code_ = 0;
  std::string subprotocol_, failed_reason_;
};

Client::Client() : impl_(std::make_unique<Impl>()) {}
Client::~Client() = default;

void Client::connect(const std::string& url, std::chrono::milliseconds timeout, std::vector<std::string> subprotocols) {
  impl_->connect(url, timeout, subprotocols);
}

json Client::hello(const std::string& client_name, const std::string& token, std::chrono::milliseconds timeout) {
  json m{{"type", "hello"}, {"id", "hello"}, {"protocol", "marops.v1"}, {"client", client_name}};
  if (!token.empty()) m["token"] = token;
  send(m);
  const auto r = wait_reply("hello", timeout);
  if (!r) throw std::runtime_error("no reply to hello");
  if (r->message["type"] != "welcome") throw std::runtime_error("hello refused: " + r->message.dump());
  return r->message;
}

void Client::send(const std::string& text) { impl_->send(text, websocketpp::frame::opcode::text); }
void Client::send_binary(const std::string& bytes) { impl_->send(bytes, websocketpp::frame::opcode::binary); }
void Client::close() { impl_->close(); }

std::optional<Received> Client::wait_for(const std::function<bool(const json&)>& pred, std::chrono::milliseconds timeout) {
  return impl_->wait_for(pred, timeout);
}
std::optional<Received> Client::wait_type(const std::string& type, std::chrono::milliseconds timeout) {
  return impl_->wait_for([&](const json& m) { return m.value("type", "") == type; }, timeout);
}
std::optional<Received> Client::wait_reply(const json& id, std::chrono::milliseconds timeout) {
  return impl_->wait_for([&](const json& m) { return m.contains("id") && m["id"] == id; }, timeout);
}
std::optional<Received> Client::next(std::chrono::milliseconds timeout) {
  return impl_->wait_for([](const json&) { return true; }, timeout);
}
void Client::set_observer(std::function<bool(const Received&)> observer) {
  std::lock_guard<std::mutex> lock(impl_->mutex_);
  impl_->observer_ = std::move(observer);
}
bool Client::is_open() const {
  std::lock_guard<std::mutex> lock(impl_->mutex_);
  return impl_->open_;
}
bool Client::closed() const {
  std::lock_guard<std::mutex> lock(impl_->mutex_);
  return impl_->closed_;
}
bool Client::wait_closed(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(impl_->mutex_);
  return impl_->cv_.wait_for(lock, timeout, [this] { return impl_->closed_; });
}
int Client::close_code() const {
  std::lock_guard<std::mutex> lock(impl_->mutex_);
  return impl_->close_code_;
}
std::string Client::selected_subprotocol() const {
  std::lock_guard<std::mutex> lock(impl_->mutex_);
  return impl_->subprotocol_;
}
std::uint64_t Client::received_count(const std::string& type) const {
  std::lock_guard<std::mutex> lock(impl_->mutex_);
  const auto it = impl_->counts_.find(type);
  return it == impl_->counts_.end() ? 0 : it->second;
}

}  // namespace marops::client
