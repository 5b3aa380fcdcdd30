#pragma once
// The foxglove.websocket.v1 side of `marops serve` (docs/foxglove.md), without sockets: what a Foxglove client sends in,
// the frames and alarms of the simulation in; JSON text and binary frames for the transport to send out.
//   - Each Foxglove connection is also a client of the marops.v1 Session (session.hpp), which it greets in its name
//     (hello, with the token of the URL's query when there is one): the same client limit, rate limit, lease, dead-man,
//     alarms and status as any marops.v1 client, by the same code. What that session addresses to a Foxglove client
//     (marops.v1 text) comes back through from_session and is translated: errors and lease changes to status
//     messages, alarms to foxglove.Log messages.
//   - Channels: one per component (foxglove_component.hpp), the frame tree (foxglove_transforms.hpp), the scene
//     (foxglove_scene.hpp), the log.
//   - On connecting: serverInfo (capabilities()), then one advertise of every channel of the scenario; a new
//     scenario unadvertises the old channels and advertises the new ones (fresh ids; subscriptions end).
//   - clientPublish: a client channel on /marops/setpoint or /marops/environment carries the body of the marops.v1
//     setpoint or environment message; each message goes to the Session as that message (lease, dead-man, operator
//     inputs, range checks: the one path). services: /marops/control_acquire, /marops/control_release and /marops/sim
//     take the body of the marops.v1 message of that type; the Session's reply is the response (an error: a
//     serviceCallFailure).
//   - parameters (foxglove_parameters.hpp): getParameters answers parameterValues (with the request's id);
//     setParameters becomes the marops.v1 setpoint and environment messages it carries, handled by the Session (the
//     one path); a refusal is a status message naming the parameter, the value and the range; the answer, when the
//     request has an id, is parameterValues of the parameters named.
//   - subscribe / unsubscribe by subscription id (one subscription per channel and client); a subscribed channel's
//     message goes out as binary message data, and a time frame precedes each published step, both at the
//     publication rate (a decimation of the step rate) with the simulation time as the timestamp.
// Runs on the network thread; not thread-safe itself.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foxglove_component.hpp"
#include "foxglove_parameters.hpp"
#include "foxglove_scene.hpp"
#include "foxglove_transforms.hpp"
#include "foxglove_wire.hpp"
#include "session.hpp"

namespace marops::server::foxglove {

// The publication rate's default and range (marops serve --foxglove-rate-hz): the messages of a step go out every
// round(step rate / rate) steps, so a rate at or above the step rate publishes every step.
inline constexpr double default_rate_hz = 50.0;
inline constexpr double min_rate_hz = 0.1;
inline constexpr double max_rate_hz = 1000.0;

struct Config {
  std::string server_name;          // serverInfo.name
  double rate_hz = default_rate_hz;  // publication rate, in [min_rate_hz, max_rate_hz]
  std::string session_id;           // serverInfo.sessionId: tells a reconnecting client whether the server restarted
};

// serverInfo.capabilities.
const std::vector<std::string>& capabilities();

struct Output {
  struct Message {
    ClientId to = 0;
    std::string data;
    bool binary = false;
    bool droppable = false;  // message data and time: skipped when the client's send buffer is full
  };
  std::vector<Message> messages;
};

enum class ChannelKind { component, transforms, scene, log };

struct Channel {
  ChannelAdvert advert;
  ChannelKind kind = ChannelKind::component;
  std::optional<ComponentMessage> component;
};

class FoxgloveSession {
 public:
  FoxgloveSession(Config config, Session& session);

  void set_scenario(std::shared_ptr<const LoadedScenario> scenario, Output& out);
  // A new connection: its id (also its marops.v1 session id), or nullopt and the status to send before closing it.
  std::optional<ClientId> open(const std::optional<std::string>& token, std::string& refusal, SessionOutput& session_out,
                               Output& out);
  bool has(ClientId client) const { return clients_.count(client) != 0; }
  void close(ClientId client, SessionOutput& session_out);
  void receive(ClientId client, std::string_view data, bool binary, SessionOutput& session_out, Output& out);
  // marops.v1 text the Session addressed to a Foxglove client.
  void from_session(ClientId client, const std::string& text, Output& out);
  // One published frame of the simulation.
  void frame(const Frame& frame, Output& out);

  const std::vector<Channel>& channels() const { return channels_; }
  int decimation() const { return decimation_; }

 private:
  struct Client {
    std::map<std::uint32_t, std::uint32_t> subscriptions;  // subscription id -> channel id
    std::map<std::uint32_t, bool> hull_sent;                 // scene subscriptions that have had the hull
    std::map<std::uint32_t, std::string> published;          // client channel id -> the marops.v1 message type
  };
  // The array `key` of a client operation, or nullptr after an error status naming the shape expected.
  const nlohmann::json* array_of(ClientId id, const nlohmann::json& message, const char* key, const char* shape,
                                 Output& out) const;
  void subscribe(ClientId id, Client& c, const nlohmann::json& message, Output& out);
  void unsubscribe(ClientId id, Client& c, const nlohmann::json& message, Output& out);
  void client_advertise(ClientId id, Client& c, const nlohmann::json& message, Output& out);
  void client_unadvertise(ClientId id, Client& c, const nlohmann::json& message, Output& out);
  void get_parameters(ClientId id, const nlohmann::json& message, Output& out);
  void set_parameters(ClientId id, const nlohmann::json& message, SessionOutput& session_out, Output& out);
  void publish(ClientId id, Client& c, const ClientBinary& frame, SessionOutput& session_out, Output& out);
  void call_service(ClientId id, const ClientBinary& frame, SessionOutput& session_out, Output& out);
  bool service_reply(ClientId id, const nlohmann::json& message, const std::string& text, Output& out);
  const Channel* channel(std::uint32_t id) const;
  void status_to(ClientId id, Level level, const std::string& text, Output& out) const;

  Config config_;
  Session& session_;
  std::shared_ptr<const LoadedScenario> scenario_;
  std::vector<Channel> channels_;
  FrameTree tree_;
  SceneBuilder scene_;  // refers to tree_
  ParameterTable parameters_;
  std::uint32_t next_channel_id_ = 1;
  int decimation_ = 1;
  std::map<ClientId, Client> clients_;
};

// The advertised topics: "/marops/<instance>" per component, "/tf", "/scene", "/log".
inline constexpr const char* transforms_topic = "/tf";
inline constexpr const char* scene_topic = "/scene";
// What clients may publish on (the marops.v1 message type each carries) and the services (likewise).
const std::vector<std::pair<std::string, std::string>>& publish_topics();
const std::vector<ServiceAdvert>& services();
inline constexpr const char* log_topic = "/log";
const std::string& log_schema();

}  // namespace marops::server::foxglove
