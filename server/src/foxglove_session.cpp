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

}  // namespace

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
  if (scenario_) {
    const auto& catalogue = scenario_->catalogue;
    const double step_rate = scenario_->info.step_rate_hz();
    decimation_ = std::max(1, static_cast<int>(std::lround(step_rate / std::max(config_.rate_hz, 1e-3))));
    for (const auto& instance : instance_outputs(catalogue)) {
      Channel c;
      c.kind = ChannelKind::component;
      c.component.emplace(catalogue, instance.indices, instance.instance);
      c.advert = ChannelAdvert{next_channel_id_++, "/marops/" + instance.instance, "json", "marops." + instance.instance,
                               c.component->schema()};
      channels_.push_back(std::move(c));
    }
    tree_ = FrameTree(catalogue, scenario_->hull ? scenario_->hull->instance : std::string());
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
  out.messages.push_back({*id, server_info(config_.server_name, {"time"}, config_.session_id), false, false});
  std::vector<ChannelAdvert> adverts;
  for (const auto& c : channels_) adverts.push_back(c.advert);
  out.messages.push_back({*id, advertise(adverts), false, false});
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

void FoxgloveSession::subscribe(ClientId id, Client& c, const json& message, Output& out) {
  const auto list = message.find("subscriptions");
  if (list == message.end() || !list->is_array()) {
    status_to(id, Level::error, "subscribe: expected \"subscriptions\": [{\"id\", \"channelId\"}, ..]", out);
    return;
  }
  for (const auto& s : *list) {
    const auto sub = s.is_object() && s.contains("id") ? id_of(s["id"]) : std::nullopt;
    const auto ch = s.is_object() && s.contains("channelId") ? id_of(s["channelId"]) : std::nullopt;
    if (!sub || !ch) {
      status_to(id, Level::error, "subscribe: each subscription needs an integer id and channelId in [0, 2^32)", out);
      continue;
    }
    if (!channel(*ch)) {
      status_to(id, Level::warning, "subscribe: no channel " + std::to_string(*ch) + " is advertised", out);
      continue;
    }
    if (c.subscriptions.count(*sub)) {
      status_to(id, Level::error, "subscribe: subscription id " + std::to_string(*sub) + " is in use", out);
      continue;
    }
    const bool taken = std::any_of(c.subscriptions.begin(), c.subscriptions.end(),
                                   [&](const auto& kv) { return kv.second == *ch; });
    if (taken) {
      status_to(id, Level::error, "subscribe: channel " + std::to_string(*ch) + " is subscribed already", out);
      continue;
    }
    c.subscriptions.emplace(*sub, *ch);
  }
}

void FoxgloveSession::unsubscribe(Client& c, const json& message, Output& out, ClientId id) {
  const auto list = message.find("subscriptionIds");
  if (list == message.end() || !list->is_array()) {
    status_to(id, Level::error, "unsubscribe: expected \"subscriptionIds\": [..]", out);
    return;
  }
  for (const auto& s : *list) {
    const auto sub = id_of(s);
    if (!sub) continue;
    c.subscriptions.erase(*sub);
    c.hull_sent.erase(*sub);
  }
}

void FoxgloveSession::receive(ClientId id, std::string_view data, bool binary, SessionOutput& session_out, Output& out) {
  const auto it = clients_.find(id);
  if (it == clients_.end()) return;
  if (!session_.admit_message(id, session_out)) return;
  if (binary) {
    try {
      decode_client_binary(data);
      status_to(id, Level::error, "client publishing and services are not offered yet (capabilities: time)", out);
    } catch (const std::invalid_argument& e) {
      status_to(id, Level::error, e.what(), out);
    }
    return;
  }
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
  else if (op == "unsubscribe") unsubscribe(it->second, message, out, id);
  else status_to(id, Level::warning, "op \"" + op + "\" is not offered (capabilities: time)", out);
}

void FoxgloveSession::from_session(ClientId id, const std::string& text, Output& out) {
  const auto it = clients_.find(id);
  if (it == clients_.end()) return;
  json m = json::parse(text, nullptr, false);
  if (!m.is_object()) return;
  const std::string type = m.value("type", "");
  if (type == "error") {
    std::string what = m.value("code", "error") + ": " + m.value("message", "");
    if (m.contains("field") && m["field"].is_string() && !m["field"].get<std::string>().empty()) {
      what += " (" + m["field"].get<std::string>() + ")";
    }
    status_to(id, Level::error, what, out);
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
  if (!scenario_ || frame.generation != scenario_->generation || frame.step % decimation_ != 0) return;
  if (clients_.empty()) return;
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
