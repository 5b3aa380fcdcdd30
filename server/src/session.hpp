#pragma once
// The marops.v1 session rules (docs/protocol.md), without sockets: decoded client messages and a clock in; replies,
// broadcasts, connections to close, simulation requests and core commands (into the host's inbox) out.
//   - hello first (hello_required otherwise), with the token when the server has one;
//   - subscriptions: a selection of catalogue variables at a rate, as a decimation of the step rate;
//   - the control lease: one controller; acquired, released, refused while another holds it (lease_held); a client
//     holding it that goes away, or releases it, sets every set-point it held back to zero;
//   - the dead-man: a held set-point not refreshed within limits.deadman_timeout_s falls back to zero (with an alarm);
//   - the rate limit: a token bucket (max_messages_per_s, message_burst); a flood far beyond it closes the connection
//     (an error first, then a close with its reason);
//   - timeouts (tick): a connection without hello after limits.hello_timeout_s is closed; the lease lapses after
//     limits.lease_timeout_s without any message from its holder (its set-points go to zero, everybody is told);
//   - alarms: the active ones are kept (raise and clear events from the host, the dead-man's own) and listed in welcome.
// Runs on one thread (the network thread); not thread-safe itself.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "clock.hpp"
#include "marops/core/command.hpp"
#include "marops/protocol/client_messages.hpp"
#include "marops/protocol/server_messages.hpp"
#include "sim_host.hpp"

namespace marops::server {

using ClientId = std::uint64_t;

struct SessionConfig {
  std::string server_name;  // welcome.server
  std::string token;        // required to control when not empty
  protocol::Limits limits;
};

// A client's telemetry subscription.
struct Subscription {
  std::uint64_t generation = 0;
  std::vector<std::size_t> selection;  // catalogue indices
  std::string key;                     // identifies the selection (clients with the same one share a frame text)
  int decimation = 1;
  std::uint64_t dropped = 0;
};

struct SimRequest {
  ClientId client = 0;
  nlohmann::json id;
  protocol::SimCommand command;
};

// What one call produced, in order.
struct SessionOutput {
  struct Message {
    ClientId to;
    std::string text;
  };
  std::vector<Message> messages;
  // Connections to close with WebSocket code 1008 (policy violation) and this reason, after their messages.
  struct Close {
    ClientId client;
    std::string reason;
  };
  std::vector<Close> close;
  std::vector<SimRequest> sim;
};

class Session {
 public:
  using StatusSource = std::function<HostStatus()>;
  Session(SessionConfig config, const Clock& clock, CommandInbox& inbox, StatusSource status);

  // The scenario the messages are checked against; on a change every client is told, subscriptions end and held
  // set-points are forgotten (the new run starts from its own values).
  void set_scenario(std::shared_ptr<const LoadedScenario> scenario, SessionOutput& out);
  const LoadedScenario* scenario() const { return scenario_.get(); }

  // A new connection: its id, or nullopt and the error to send before closing it (too many clients).
  std::optional<ClientId> open(std::string& refusal);
  void close(ClientId client, SessionOutput& out);
  // One WebSocket message (rate limit, decoding, the rules).
  void receive(ClientId client, std::string_view text, bool binary, SessionOutput& out);
  void handle(ClientId client, const protocol::DecodedMessage& message, SessionOutput& out);
  // The rate limit alone, for a message of another protocol on the same connection (foxglove_session.hpp): true when
  // the message may be handled; counts as hearing from the client (the lease timeout).
  bool admit_message(ClientId client, SessionOutput& out);
  // Dead-man, hello and lease timeouts; call often (the server: every 20 ms).
  void tick(SessionOutput& out);
  // An alarm raised or cleared (by the host's alarm monitor): broadcast, and kept while active for welcome.
  void alarm(const protocol::AlarmInfo& alarm, SessionOutput& out);
  std::vector<protocol::AlarmInfo> active_alarms() const;

  // To every client that said hello.
  void broadcast(const std::string& text, SessionOutput& out) const;
  std::string status_message(const nlohmann::json& id) const;
  // The subscription due at this frame (same generation, step a multiple of its decimation), or nullptr.
  Subscription* due(ClientId client, std::uint64_t generation, std::int64_t step);
  std::size_t clients() const { return clients_.size(); }
  const std::string& client_name(ClientId client) const;  // its session id, "c1"

 private:
  struct Held {
    std::size_t index = 0;  // in the catalogue of held_generation
    double value = 0.0;
    Clock::time_point refreshed;
  };
  struct Client {
    std::string id, name;
    bool hello = false;
    bool authorized = false;
    bool closing = false;  // a close was asked for; ignore it until it happens
    Clock::time_point opened, heard;  // connected; the last message received
    std::optional<Subscription> subscription;
    double tokens = 0.0;
    Clock::time_point refilled, last_rate_error, window_start;
    std::size_t window_count = 0;
    std::uint64_t held_generation = 0;
    std::map<std::size_t, Held> held;
  };

  bool admit(ClientId id, Client& c, SessionOutput& out);
  bool is_controller(ClientId id) const { return controller_ && *controller_ == id; }
  void require_control(ClientId id, const char* what) const;
  std::optional<std::string> holder_id() const;
  void send_control(SessionOutput& out, std::optional<ClientId> except) const;
  void release_control(Client& c, SessionOutput& out);
  void clear_deadman(SessionOutput& out);
  Command command(std::size_t index, double value, const std::string& source) const;
  bool push(std::uint64_t generation, std::vector<Command>& commands);
  void subscribe(ClientId id, Client& c, const protocol::Subscribe& sub, const nlohmann::json& rid, SessionOutput& out);
  void setpoint(ClientId id, Client& c, const protocol::Setpoint& sp, const nlohmann::json& rid, SessionOutput& out);
  void acquire(ClientId id, Client& c, const protocol::ControlAcquire& a, const nlohmann::json& rid, SessionOutput& out);
  void deadman(SessionOutput& out);
  void timeouts(SessionOutput& out);

  SessionConfig config_;
  const Clock& clock_;
  CommandInbox& inbox_;
  StatusSource status_;
  std::shared_ptr<const LoadedScenario> scenario_;
  std::map<ClientId, Client> clients_;
  std::optional<ClientId> controller_;
  std::map<std::string, protocol::AlarmInfo> active_alarms_;  // by name
  ClientId next_id_ = 0;
};

}  // namespace marops::server
