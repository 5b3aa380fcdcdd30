#pragma once
// A small marops.v1 client (protocol library + websocketpp client) for the console, the tests and the benchmarks.
// Each Client runs its own network thread; every received message is time-stamped on arrival and queued. Sends are
// handed to the network thread, so any thread may call send().
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace marops::client {

struct Received {
  nlohmann::json message;  // parsed; {"type":"<unparsable>","text":...} when the server sent something unparsable
  std::chrono::steady_clock::time_point at;
};

class Client {
 public:
  using clock = std::chrono::steady_clock;
  Client();
  ~Client();
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  // Connects (ws://host:port/path) offering the given subprotocols; throws std::runtime_error on failure/timeout.
  void connect(const std::string& url, std::chrono::milliseconds timeout = std::chrono::seconds(5),
               std::vector<std::string> subprotocols = {"marops.v1"});
  // hello + welcome; returns the welcome (throws std::runtime_error when the reply is an error or missing).
  nlohmann::json hello(const std::string& client_name = "marops-client", const std::string& token = {},
                       std::chrono::milliseconds timeout = std::chrono::seconds(5));
  void send(const std::string& text);
  void send(const nlohmann::json& message) { send(message.dump()); }
  void send_binary(const std::string& bytes);
  void close();

  // Pops messages until one satisfies pred (others are discarded, except that they are counted); nullopt on timeout.
  std::optional<Received> wait_for(const std::function<bool(const nlohmann::json&)>& pred, std::chrono::milliseconds timeout);
  std::optional<Received> wait_type(const std::string& type, std::chrono::milliseconds timeout);
  // Waits for a reply with this id (an ack, an error or a specific reply).
  std::optional<Received> wait_reply(const nlohmann::json& id, std::chrono::milliseconds timeout);
  // Pops one message if any arrives within timeout.
  std::optional<Received> next(std::chrono::milliseconds timeout);
  // Optional: called on the network thread for every message before it is queued; return false to not queue it.
  void set_observer(std::function<bool(const Received&)> observer);

  bool is_open() const;
  // True once the connection closed; then close_code() is the code the server sent (0 when none).
  bool closed() const;
  bool wait_closed(std::chrono::milliseconds timeout);
  int close_code() const;
  std::string selected_subprotocol() const;
  std::uint64_t received_count(const std::string& type) const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace marops::client
