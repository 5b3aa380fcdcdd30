#include "foxglove_session.hpp"

#include <algorithm>
#include <cmath>

namespace marops::server::foxglove {

using nlohmann::json;

namespace {

std::uint64_t time_ns_of(double t_s) { return t_s > 0.0 ? static_cast<std::uint64_t>(std::llround(t_s * 1e9)) : 0u; }

// A subscription or channel id: a non-negative integer below 2^32.
std::optional<std::uint32_t> id_of(const json& value) {
  if (!value.is_number_integer()) return std::nullopt;
  if (value.is_number_unsigned()) {
    const auto v = value.get<std::uint64_t>();
    if (v > 0xffffffffu) return std::nullopt;
    return static_cast<std::uint32_t>(v);
  }
  const auto v = value.get<std::int64_t>();
  if (v < 0 || v > 0xffffffffLL) return std::nullopt;
  return static_cast<std::uint32_t>(v);
}

// The id at `key` of an object of a client operation, or nullopt (not an object, absent, not an id).
std::optional<std::uint32_t> id_field(const json& object, const char* key) {
  return object.is_object() && object.contains(key) ? id_of(object[key]) : std::nullopt;
}

// The string at `key` of an object, or "".
std::string string_field(const json& object, const char* key) {
  return object.is_object() && object.contains(key) && object[key].is_string() ? object[key].get<std::string>() : "";
}

// A marops.v1 error as the status text a Foxglove user reads: "code: message (field)".
std::string error_text(const std::string& code, const std::string& message, const std::string& field) {
  return code + ": " + message + (field.empty() ? "" : " (" + field + ")");
}

}  // namespace

const std::vector<std::string>& capabilities() {
  static const std::vector<std::string> list{"time", "clientPublish", "services", "parameters"};
  return list;
}

const std::string& log_schema() {
  static const std::string text =
      json{{"title", "foxglove.Log"},
           {"description", "alarms raised and cleared, and server events (marops serve, docs/foxglove.md)"},
           {"type", "object"},
           {"properties",
            {{"timestamp",
              {{"type", "object"},
               {"properties", {{"sec", {{"type", "integer"}, {"minimum", 0}}},
                               {"nsec", {{"type", "integer"}, {"minimum", 0}, {"maximum", 999999999}}}}},
               {"required", {"sec", "nsec"}}}},
             {"level", {{"type", "integer"}, {"minimum", 0}, {"maximum", 5},
                        {"description", "0 unknown, 1 debug, 2 info (a cleared alarm), 3 warning (a raised alarm), 4 error, 5 fatal"}}},
             {"message", {{"type", "string"}}},
             {"name", {{"type", "string"}, {"description", "alarm/<name> for an alarm of the scenario"}}},
             {"file", {{"type", "string"}}},
             {"line", {{"type", "integer"}, {"minimum", 0}}}}},
           {"required", {"timestamp", "level", "message", "name", "file", "line"}}}
          .dump();
  return text;
}

const std::vector<std::pair<std::string, std::string>>& publish_topics() {
  static const std::vector<std::pair<std::string, std::string>> topics{{"/marops/setpoint", "setpoint"},
                                                                       {"/marops/environment", "environment"}};
  return topics;
}

namespace {
const char* const service_types[] = {"control_acquire", "control_release", "sim"};
}  // namespace

const std::vector<ServiceAdvert>& services() {
  static const std::vector<ServiceAdvert> list = [] {
    const json response{{"type", "object"}, {"description", "the marops.v1 reply: control (the lease) or ack (sim)"}};
    const json acquire{{"type", "object"},
                       {"properties", {{"token", {{"type", "string"}}}, {"force", {{"type", "boolean"}}}}},
                       {"description", "take the control lease (marops.v1 control_acquire)"}};
    const json release{{"type", "object"}, {"description", "give the control lease up (marops.v1 control_release)"}};
    const json sim{{"type", "object"},
                   {"properties", {{"command", {{"type", "string"}, {"enum", {"pause", "resume", "step", "reset", "set_rtf", "load"}}}},
                                   {"rtf", {{"type", "number"}, {"minimum", 0}, {"maximum", 1000}}},
                                   {"steps", {{"type", "integer"}, {"minimum", 1}, {"maximum", 100000}}},
                                   {"scenario", {{"type", "string"}}}}},
                   {"required", {"command"}},
                   {"description", "simulation control (marops.v1 sim; needs the lease)"}};
    return std::vector<ServiceAdvert>{
        {1, "/marops/control_acquire", "marops.control_acquire", acquire.dump(), response.dump()},
        {2, "/marops/control_release", "marops.control_release", release.dump(), response.dump()},
        {3, "/marops/sim", "marops.sim", sim.dump(), response.dump()}};
  }();
  return list;
}

FoxgloveSession::FoxgloveSession(Config config, Session& session) : config_(std::move(config)), session_(session) {}

const Channel* FoxgloveSession::channel(std::uint32_t id) const {
  for (const auto& c : channels_) {
    if (c.advert.id == id) return &c;
  }
  return nullptr;
}

void FoxgloveSession::status_to(ClientId id, Level level, const std::string& text, Output& out) const {
  out.messages.push_back({id, status(level, text), false, false});
}

void FoxgloveSession::set_scenario(std::shared_ptr<const LoadedScenario> scenario, Output& out) {
  std::vector<std::uint32_t> old_ids;
  for (const auto& c : channels_) old_ids.push_back(c.advert.id);
  scenario_ = std::move(scenario);
  channels_.clear();
  tree_ = FrameTree();
  scene_ = SceneBuilder();
  parameters_ = ParameterTable();
  if (scenario_) {
    const auto& catalogue = scenario_->catalogue;
    const double step_rate = scenario_->info.step_rate_hz();
    decimation_ = std::max(1, static_cast<int>(std::lround(step_rate / std::max(config_.rate_hz, min_rate_hz))));
    for (const auto& instance : instance_outputs(catalogue)) {
      Channel c;
      c.kind = ChannelKind::component;
      c.component.emplace(catalogue, instance.indices, instance.instance);
      c.advert = ChannelAdvert{next_channel_id_++, "/marops/" + instance.instance, "json", "marops." + instance.instance,
                               c.component->schema()};
      channels_.push_back(std::move(c));
    }
    std::vector<std::string> cranes;
    if (scenario_->crane) cranes.push_back(scenario_->crane->instance);
    tree_ = FrameTree(catalogue, scenario_->hull ? scenario_->hull->instance : std::string(), cranes);
    parameters_ = ParameterTable(catalogue);
    if (!tree_.empty()) {
      Channel c;
      c.kind = ChannelKind::transforms;
      c.advert = ChannelAdvert{next_channel_id_++, transforms_topic, "json", "foxglove.FrameTransforms", FrameTree::schema()};
      channels_.push_back(std::move(c));
      scene_ = SceneBuilder(tree_, scenario_->hull);
      Channel scene;
      scene.kind = ChannelKind::scene;
      scene.advert = ChannelAdvert{next_channel_id_++, scene_topic, "json", "foxglove.SceneUpdate", SceneBuilder::schema()};
      channels_.push_back(std::move(scene));
    }
    Channel log;
    log.kind = ChannelKind::log;
    log.advert = ChannelAdvert{next_channel_id_++, log_topic, "json", "foxglove.Log", log_schema()};
    channels_.push_back(std::move(log));
  }
  std::vector<ChannelAdvert> adverts;
  for (const auto& c : channels_) adverts.push_back(c.advert);
  const std::string advertised = advertise(adverts);
  for (auto& [id, client] : clients_) {
    client.subscriptions.clear();
    client.hull_sent.clear();
    if (!old_ids.empty()) out.messages.push_back({id, unadvertise(old_ids), false, false});
    out.messages.push_back({id, advertised, false, false});
  }
}

std::optional<ClientId> FoxgloveSession::open(const std::optional<std::string>& token, std::string& refusal,
                                              SessionOutput& session_out, Output& out) {
  std::string marops_refusal;
  const auto id = session_.open(marops_refusal);
  if (!id) {
    refusal = status(Level::error, "the server has its maximum number of clients already");
    return std::nullopt;
  }
  clients_.emplace(*id, Client{});
  out.messages.push_back({*id, server_info(config_.server_name, capabilities(), config_.session_id), false, false});
  std::vector<ChannelAdvert> adverts;
  for (const auto& c : channels_) adverts.push_back(c.advert);
  out.messages.push_back({*id, advertise(adverts), false, false});
  out.messages.push_back({*id, advertise_services(services()), false, false});
  // The marops.v1 greeting in the client's name: from here on it is a session client like any other.
  json hello{{"type", "hello"}, {"protocol", protocol::protocol_version}, {"client", "foxglove"}};
  if (token) hello["token"] = *token;
  session_.receive(*id, hello.dump(), false, session_out);
  return id;
}

void FoxgloveSession::close(ClientId id, SessionOutput& session_out) {
  clients_.erase(id);
  session_.close(id, session_out);
}

const json* FoxgloveSession::array_of(ClientId id, const json& message, const char* key, const char* shape,
                                      Output& out) const {
  const auto list = message.find(key);
  if (list != message.end() && list->is_array()) return &*list;
  status_to(id, Level::error, message["op"].get<std::string>() + ": expected \"" + key + "\": " + shape, out);
  return nullptr;
}

void FoxgloveSession::subscribe(ClientId id, Client& c, const json& message, Output& out) {
  const json* list = array_of(id, message, "subscriptions", "[{\"id\", \"channelId\"}, ..]", out);
  if (!list) return;
  for (const auto& s : *list) {
    const auto sub = id_field(s, "id");
    const auto ch = id_field(s, "channelId");
    if (!sub || !ch) {
      status_to(id, Level::error, "subscribe: each subscription needs an integer id and channelId in [0, 2^32)", out);
      continue;
    }
    const std::uint32_t sub_id = sub.value_or(0), channel_id = ch.value_or(0);
    if (!channel(channel_id)) {
      status_to(id, Level::warning, "subscribe: no channel " + std::to_string(channel_id) + " is advertised", out);
      continue;
    }
    if (c.subscriptions.count(sub_id)) {
      status_to(id, Level::error, "subscribe: subscription id " + std::to_string(sub_id) + " is in use", out);
      continue;
    }
    const bool taken = std::any_of(c.subscriptions.begin(), c.subscriptions.end(),
                                   [&](const auto& kv) { return kv.second == channel_id; });
    if (taken) {
      status_to(id, Level::error, "subscribe: channel " + std::to_string(channel_id) + " is subscribed already", out);
      continue;
    }
    c.subscriptions.emplace(sub_id, channel_id);
  }
}

void FoxgloveSession::unsubscribe(ClientId id, Client& c, const json& message, Output& out) {
  const json* list = array_of(id, message, "subscriptionIds", "[..]", out);
  if (!list) return;
  for (const auto& s : *list) {
    const auto sub = id_of(s);
    if (!sub) continue;
    c.subscriptions.erase(*sub);
    c.hull_sent.erase(*sub);
  }
}

void FoxgloveSession::client_advertise(ClientId id, Client& c, const json& message, Output& out) {
  const json* list = array_of(id, message, "channels", "[{\"id\", \"topic\", \"encoding\"}, ..]", out);
  if (!list) return;
  for (const auto& ch : *list) {
    const auto cid = id_field(ch, "id");
    const std::string topic = string_field(ch, "topic"), encoding = string_field(ch, "encoding");
    const auto& topics = publish_topics();
    const auto known = std::find_if(topics.begin(), topics.end(), [&](const auto& t) { return t.first == topic; });
    const std::uint32_t channel_id = cid.value_or(0);
    if (!cid || known == topics.end() || encoding != "json") {
      status_to(id, Level::error,
                "advertise: a client channel needs an integer id, the json encoding and a topic of " +
                    topics[0].first + " or " + topics[1].first + " (got '" + topic + "', '" + encoding + "')",
                out);
      continue;
    }
    c.published[channel_id] = known->second;
  }
}

void FoxgloveSession::client_unadvertise(ClientId id, Client& c, const json& message, Output& out) {
  const json* list = array_of(id, message, "channelIds", "[..]", out);
  if (!list) return;
  for (const auto& ch : *list) {
    if (const auto cid = id_of(ch)) c.published.erase(*cid);
  }
}

void FoxgloveSession::get_parameters(ClientId id, const json& message, Output& out) {
  std::vector<std::string> names;
  if (message.contains("parameterNames")) {
    const json* list = array_of(id, message, "parameterNames", "[..] (empty: every parameter)", out);
    if (!list) return;
    for (const auto& n : *list) {
      if (!n.is_string()) continue;
      names.push_back(n);
      if (!parameters_.find(names.back())) {
        status_to(id, Level::warning,
                  "getParameters: no parameter '" + names.back() +
                      "' (the parameters are the scenario's operator inputs and environment fields)",
                  out);
      }
    }
    // Only unknown names: answer with none rather than with every parameter.
    if (!list->empty() && std::none_of(names.begin(), names.end(), [&](const auto& n) { return parameters_.find(n); })) {
      names.assign(1, std::string());
    }
  }
  out.messages.push_back({id, parameters_.values_message(names, message.contains("id") ? message["id"] : json()), false, false});
}

void FoxgloveSession::set_parameters(ClientId id, const json& message, SessionOutput& session_out, Output& out) {
  ParameterTable::Split split;
  try {
    split = parameters_.split(message);
  } catch (const std::invalid_argument& e) {
    status_to(id, Level::error, e.what(), out);
    return;
  }
  for (const auto& problem : split.problems) status_to(id, Level::error, problem, out);
  // Each part is one marops.v1 message, handled as a marops.v1 client's (the Foxglove message passed the rate limit
  // once already): decoded, then the session's rules; applied or refused as a whole.
  for (const json* part : {&split.setpoint, &split.environment}) {
    if (part->is_null()) continue;
    try {
      session_.handle(id, protocol::decode_client_message(part->dump()), session_out);
    } catch (const protocol::ProtocolError& e) {
      status_to(id, Level::error, "setParameters: " + error_text(protocol::to_string(e.code()), e.what(), e.field()), out);
      continue;
    }
    if (part == &split.setpoint) {
      for (const auto& [name, value] : (*part)["values"].items()) parameters_.assume(name, value);
    } else {
      for (const auto& p : parameters_.parameters()) {
        if (!p.environment_field.empty() && part->contains(p.environment_field)) {
          parameters_.assume(p.name, (*part)[p.environment_field]);
        }
      }
    }
  }
  // The answer (when asked for, by an id): each parameter named, with its value now (refused: the one in force).
  if (message.contains("id")) {
    if (split.names.empty()) split.names.assign(1, std::string());  // none named: an empty list, not every one
    out.messages.push_back({id, parameters_.values_message(split.names, message["id"]), false, false});
  }
}

void FoxgloveSession::publish(ClientId id, Client& c, const ClientBinary& frame, SessionOutput& session_out, Output& out) {
  const auto it = c.published.find(frame.channel_or_service_id);
  json body = json::parse(frame.payload, nullptr, false);
  if (it == c.published.end() || !body.is_object()) {
    if (!session_.admit_message(id, session_out)) return;
    status_to(id, Level::error,
              it == c.published.end() ? "client message data on channel " + std::to_string(frame.channel_or_service_id) +
                                            ", which this client has not advertised"
                                      : std::string("client message data: the payload must be a JSON object"),
              out);
    return;
  }
  body["type"] = it->second;
  session_.receive(id, body.dump(), false, session_out);  // the marops.v1 path: rate limit, lease, checks
}

void FoxgloveSession::call_service(ClientId id, const ClientBinary& frame, SessionOutput& session_out, Output& out) {
  const std::uint32_t sid = frame.channel_or_service_id;
  json body = frame.payload.empty() ? json::object() : json::parse(frame.payload, nullptr, false);
  if (sid < 1 || sid > services().size() || frame.encoding != "json" || !body.is_object()) {
    if (!session_.admit_message(id, session_out)) return;
    out.messages.push_back({id,
                            service_call_failure(sid, frame.call_id,
                                                 sid < 1 || sid > services().size()
                                                     ? "no service " + std::to_string(sid) + " is advertised"
                                                     : std::string("the request must be a JSON object in the json encoding")),
                            false, false});
    return;
  }
  body["type"] = service_types[sid - 1];
  body["id"] = "fg:" + std::to_string(sid) + ":" + std::to_string(frame.call_id);
  session_.receive(id, body.dump(), false, session_out);
}

// A Session reply to a service call (its id is "fg:<service>:<call>"): the response, or a failure.
bool FoxgloveSession::service_reply(ClientId id, const json& m, const std::string& text, Output& out) {
  const auto rid = m.find("id");
  if (rid == m.end() || !rid->is_string()) return false;
  const std::string tag = *rid;
  if (tag.compare(0, 3, "fg:") != 0) return false;
  const auto colon = tag.find(':', 3);
  if (colon == std::string::npos) return false;
  const auto sid = static_cast<std::uint32_t>(std::stoul(tag.substr(3, colon - 3)));
  const auto cid = static_cast<std::uint32_t>(std::stoul(tag.substr(colon + 1)));
  if (m.value("type", "") == "error") {
    out.messages.push_back({id, service_call_failure(sid, cid, m.value("code", "error") + ": " + m.value("message", "")), false, false});
  } else {
    out.messages.push_back({id, service_call_response(sid, cid, "json", text), true, false});
  }
  return true;
}

void FoxgloveSession::receive(ClientId id, std::string_view data, bool binary, SessionOutput& session_out, Output& out) {
  const auto it = clients_.find(id);
  if (it == clients_.end()) return;
  if (binary) {
    ClientBinary frame;
    try {
      frame = decode_client_binary(data);
    } catch (const std::invalid_argument& e) {
      if (session_.admit_message(id, session_out)) status_to(id, Level::error, e.what(), out);
      return;
    }
    // Forwarded messages pass the Session's own rate limit (once).
    if (frame.opcode == ClientOpcode::message_data) publish(id, it->second, frame, session_out, out);
    else call_service(id, frame, session_out, out);
    return;
  }
  if (!session_.admit_message(id, session_out)) return;
  json message;
  try {
    message = json::parse(data);
  } catch (const json::exception&) {
    status_to(id, Level::error, "not JSON: a text message must be a JSON object with an \"op\"", out);
    return;
  }
  if (!message.is_object() || !message.contains("op") || !message["op"].is_string()) {
    status_to(id, Level::error, "a text message must be a JSON object with a string \"op\"", out);
    return;
  }
  const std::string op = message["op"];
  if (op == "subscribe") subscribe(id, it->second, message, out);
  else if (op == "unsubscribe") unsubscribe(id, it->second, message, out);
  else if (op == "advertise") client_advertise(id, it->second, message, out);
  else if (op == "unadvertise") client_unadvertise(id, it->second, message, out);
  else if (op == "getParameters") get_parameters(id, message, out);
  else if (op == "setParameters") set_parameters(id, message, session_out, out);
  else {
    std::string offered;
    for (const auto& c : capabilities()) offered += (offered.empty() ? "" : ", ") + c;
    status_to(id, Level::warning, "op \"" + op + "\" is not offered (capabilities: " + offered + ")", out);
  }
}

void FoxgloveSession::from_session(ClientId id, const std::string& text, Output& out) {
  const auto it = clients_.find(id);
  if (it == clients_.end()) return;
  json m = json::parse(text, nullptr, false);
  if (!m.is_object()) return;
  if (service_reply(id, m, text, out)) return;
  const std::string type = m.value("type", "");
  if (type == "error") {
    const auto field = m.find("field");
    status_to(id, Level::error,
              error_text(m.value("code", "error"), m.value("message", ""),
                         field != m.end() && field->is_string() ? field->get<std::string>() : std::string()),
              out);
  } else if (type == "control") {
    const auto holder = m.find("holder");
    status_to(id, Level::info,
              holder != m.end() && holder->is_string() ? "the control lease is held by " + holder->get<std::string>()
                                                       : std::string("nobody holds the control lease"),
              out);
  } else if (type == "alarm") {
    const Channel* log = nullptr;
    for (const auto& c : channels_) {
      if (c.kind == ChannelKind::log) log = &c;
    }
    if (!log) return;
    const bool raised = m.value("active", false);
    const std::uint64_t t = time_ns_of(m.value("t", 0.0));
    const std::string name = m.value("name", "");
    const json entry{{"timestamp", time_json(t)},
                     {"level", raised ? 3 : 2},
                     {"message", (raised ? "raised: " : "cleared: ") + m.value("message", name)},
                     {"name", "alarm/" + name},
                     {"file", ""},
                     {"line", 0}};
    const std::string payload = entry.dump();
    for (const auto& [sub, ch] : it->second.subscriptions) {
      if (ch == log->advert.id) out.messages.push_back({id, message_data(sub, t, payload), true, false});
    }
  }
}

void FoxgloveSession::frame(const Frame& frame, Output& out) {
  if (!scenario_ || frame.generation != scenario_->generation) return;
  parameters_.update(frame.values);  // getParameters answers the last step's values
  if (frame.step % decimation_ != 0 || clients_.empty()) return;
  const std::uint64_t t = frame.time > 0 ? static_cast<std::uint64_t>(frame.time) : 0u;
  const std::string time_text = time_frame(t);
  for (const auto& [id, c] : clients_) out.messages.push_back({id, time_text, true, true});
  for (const auto& ch : channels_) {
    if (ch.kind == ChannelKind::log) continue;
    std::string payload, with_hull;  // each encoded once per frame, when some subscription needs it
    for (auto& [id, c] : clients_) {
      for (const auto& [sub, channel_id] : c.subscriptions) {
        if (channel_id != ch.advert.id) continue;
        if (ch.kind == ChannelKind::scene && !c.hull_sent[sub]) {
          // The hull's first message is not droppable: it is not sent again.
          if (with_hull.empty()) with_hull = scene_.encode(frame.values, t, true);
          out.messages.push_back({id, message_data(sub, t, with_hull), true, false});
          c.hull_sent[sub] = true;
          continue;
        }
        if (payload.empty()) {
          payload = ch.kind == ChannelKind::component ? ch.component->encode(frame.values, t)
                    : ch.kind == ChannelKind::scene   ? scene_.encode(frame.values, t, false)
                                                      : tree_.encode(frame.values, t);
        }
        out.messages.push_back({id, message_data(sub, t, payload), true, true});
      }
    }
  }
}

}  // namespace marops::server::foxglove
