#include "session.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace marops::server {

using nlohmann::json;
using protocol::ErrorCode;
using protocol::ProtocolError;
using seconds = std::chrono::duration<double>;

namespace {
std::string number_text(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}
}  // namespace

Session::Session(SessionConfig config, const Clock& clock, CommandInbox& inbox, StatusSource status)
    : config_(std::move(config)), clock_(clock), inbox_(inbox), status_(std::move(status)) {}

void Session::set_scenario(std::shared_ptr<const LoadedScenario> scenario, SessionOutput& out) {
  scenario_ = std::move(scenario);
  active_alarms_.clear();  // a new run: its alarms start afresh
  const std::string text = protocol::encode_scenario(scenario_->info, scenario_->catalogue);
  for (auto& [id, c] : clients_) {
    c.subscription.reset();
    c.held.clear();
    if (c.hello) out.messages.push_back({id, text});
  }
}

std::optional<ClientId> Session::open(std::string& refusal) {
  if (clients_.size() >= config_.limits.max_clients) {
    refusal = protocol::encode_error(nullptr, ErrorCode::too_many_clients,
                                     "the server has " + std::to_string(config_.limits.max_clients) + " clients already");
    return std::nullopt;
  }
  const ClientId id = ++next_id_;
  Client c;
  c.id = "c" + std::to_string(id);
  c.tokens = config_.limits.message_burst;
  c.refilled = c.window_start = c.opened = c.heard = clock_.now();
  c.last_rate_error = Clock::time_point{};
  c.authorized = config_.token.empty();
  clients_.emplace(id, std::move(c));
  return id;
}

void Session::close(ClientId id, SessionOutput& out) {
  const auto it = clients_.find(id);
  if (it == clients_.end()) return;
  const bool was_controller = is_controller(id);
  if (was_controller) release_control(it->second, out);
  clients_.erase(it);
  if (was_controller) send_control(out, std::nullopt);
}

const std::string& Session::client_name(ClientId id) const { return clients_.at(id).id; }

void Session::broadcast(const std::string& text, SessionOutput& out) const {
  for (const auto& [id, c] : clients_) {
    if (c.hello) out.messages.push_back({id, text});
  }
}

std::string Session::status_message(const json& id) const {
  const HostStatus h = status_();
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
  s.clients = clients_.size();
  s.controller = holder_id();
  s.failure = h.failure;
  return protocol::encode_status(id, s);
}

Subscription* Session::due(ClientId id, std::uint64_t generation, std::int64_t step) {
  const auto it = clients_.find(id);
  if (it == clients_.end() || !it->second.subscription) return nullptr;
  Subscription& s = *it->second.subscription;
  if (s.generation != generation || step % s.decimation != 0) return nullptr;
  return &s;
}

// ---- the lease ----

std::optional<std::string> Session::holder_id() const {
  if (!controller_) return std::nullopt;
  return clients_.at(*controller_).id;
}

void Session::require_control(ClientId id, const char* what) const {
  if (is_controller(id)) return;
  const auto holder = holder_id();
  throw ProtocolError(ErrorCode::not_controller, std::string(what) + " needs the control lease (control_acquire)" +
                                                     (holder ? "; it is held by " + *holder : std::string()));
}

void Session::send_control(SessionOutput& out, std::optional<ClientId> except) const {
  const auto holder = holder_id();
  const std::string holder_name = controller_ ? clients_.at(*controller_).name : std::string();
  for (const auto& [id, c] : clients_) {
    if (!c.hello || id == except) continue;
    out.messages.push_back({id, protocol::encode_control(nullptr, holder, holder_name, is_controller(id))});
  }
}

// Sets every set-point the controller touched back to zero and gives the lease up (the dead-man alarm, which
// concerned its set-points, clears).
void Session::release_control(Client& c, SessionOutput& out) {
  std::vector<Command> commands;
  for (const auto& [index, held] : c.held) commands.push_back(command(index, 0.0, c.id + ":release"));
  if (!commands.empty()) push(c.held_generation, commands);
  c.held.clear();
  controller_.reset();
  clear_deadman(out);
}

// ---- alarms ----

void Session::alarm(const protocol::AlarmInfo& a, SessionOutput& out) {
  if (a.active) active_alarms_[a.name] = a;
  else active_alarms_.erase(a.name);
  broadcast(protocol::encode_alarm(a), out);
}

std::vector<protocol::AlarmInfo> Session::active_alarms() const {
  std::vector<protocol::AlarmInfo> out;
  for (const auto& [name, a] : active_alarms_) out.push_back(a);
  return out;
}

void Session::clear_deadman(SessionOutput& out) {
  if (active_alarms_.count("deadman") == 0) return;
  alarm(protocol::AlarmInfo{"deadman", false, to_seconds(status_().time), std::nullopt, config_.limits.deadman_timeout_s,
                            "set-points are being sent again"},
        out);
}

// ---- commands ----

// The one place a core command is built from a catalogue variable.
Command Session::command(std::size_t index, double value, const std::string& source) const {
  const auto& info = scenario_->catalogue.variables()[index];
  Command c;
  c.variable = info.name;
  c.target = info.handle;
  c.real_value = value;
  c.source = source;
  c.received_wall_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(clock_.now().time_since_epoch()).count();
  return c;
}

bool Session::push(std::uint64_t generation, std::vector<Command>& commands) { return inbox_.push(generation, commands); }

// ---- messages ----

bool Session::admit(ClientId id, Client& c, SessionOutput& out) {
  const auto now = clock_.now();
  const double elapsed = seconds(now - c.refilled).count();
  c.refilled = now;
  c.tokens = std::min(config_.limits.message_burst, c.tokens + elapsed * config_.limits.max_messages_per_s);
  if (now - c.window_start > std::chrono::seconds(2)) {
    c.window_start = now;
    c.window_count = 0;
  }
  ++c.window_count;
  if (c.closing) return false;
  if (static_cast<double>(c.window_count) > 10.0 * config_.limits.max_messages_per_s + config_.limits.message_burst) {
    c.closing = true;
    out.messages.push_back({id, protocol::encode_error(nullptr, ErrorCode::rate_limited,
                                                       "message flood: far more than " +
                                                           std::to_string(static_cast<int>(config_.limits.max_messages_per_s)) +
                                                           " messages per second; closing the connection")});
    out.close.push_back({id, "message flood"});
    return false;
  }
  if (c.tokens < 1.0) {
    if (now - c.last_rate_error >= std::chrono::seconds(1)) {
      c.last_rate_error = now;
      out.messages.push_back(
          {id, protocol::encode_error(nullptr, ErrorCode::rate_limited,
                                      "more than " + std::to_string(static_cast<int>(config_.limits.max_messages_per_s)) +
                                          " messages per second: messages are being dropped")});
    }
    return false;
  }
  c.tokens -= 1.0;
  return true;
}

bool Session::admit_message(ClientId id, SessionOutput& out) {
  const auto it = clients_.find(id);
  if (it == clients_.end()) return false;
  it->second.heard = clock_.now();
  return admit(id, it->second, out);
}

void Session::receive(ClientId id, std::string_view text, bool binary, SessionOutput& out) {
  const auto it = clients_.find(id);
  if (it == clients_.end()) return;
  it->second.heard = clock_.now();
  if (!admit(id, it->second, out)) return;
  if (binary) {
    out.messages.push_back(
        {id, protocol::encode_error(nullptr, ErrorCode::bad_message, "binary frames are not part of marops.v1; send JSON text")});
    return;
  }
  protocol::DecodedMessage decoded;
  try {
    decoded = protocol::decode_client_message(text);
  } catch (const ProtocolError& e) {
    out.messages.push_back({id, protocol::encode_error(e)});
    return;
  }
  try {
    handle(id, decoded, out);
  } catch (const ProtocolError& e) {
    out.messages.push_back({id, protocol::encode_error(decoded.id, e.code(), e.what(), e.field())});
  } catch (const std::exception& e) {
    out.messages.push_back({id, protocol::encode_error(decoded.id, ErrorCode::internal, e.what())});
  }
}

void Session::subscribe(ClientId id, Client& c, const protocol::Subscribe& sub, const json& rid, SessionOutput& out) {
  const std::size_t most = config_.limits.max_subscription_variables;
  if (sub.variables.size() > most) {
    throw ProtocolError(ErrorCode::out_of_range, "too many variables in one subscription", "variables");
  }
  auto selection = scenario_->catalogue.resolve_selection(sub.variables);
  if (selection.size() > most) {
    throw ProtocolError(ErrorCode::out_of_range,
                        "the patterns match " + std::to_string(selection.size()) + " variables; at most " +
                            std::to_string(most),
                        "variables");
  }
  const double step_rate = scenario_->info.step_rate_hz();
  if (sub.rate_hz && !(std::isfinite(*sub.rate_hz) && *sub.rate_hz >= config_.limits.min_rate_hz)) {
    std::ostringstream what;
    what << "rate_hz = " << *sub.rate_hz << " is outside [" << config_.limits.min_rate_hz << ", " << step_rate
         << "] Hz (above the step rate means every step)";
    throw ProtocolError(ErrorCode::out_of_range, what.str(), "rate_hz");
  }
  const double rate = sub.rate_hz ? std::min(*sub.rate_hz, step_rate) : step_rate;
  Subscription s;
  // rate >= min_rate_hz, so the decimation is bounded (step_rate / min_rate_hz) before it becomes an int.
  s.decimation = std::max(1, static_cast<int>(std::lround(std::min(step_rate / rate, 1.0e9))));
  s.selection = std::move(selection);
  for (const auto i : s.selection) s.key += std::to_string(i) + ",";
  s.generation = scenario_->generation;
  std::vector<std::string> names;
  for (const auto i : s.selection) names.push_back(scenario_->catalogue.variables()[i].name);
  out.messages.push_back({id, protocol::encode_subscribed(rid, names, step_rate / s.decimation, s.decimation)});
  c.subscription = std::move(s);
}

void Session::setpoint(ClientId id, Client& c, const protocol::Setpoint& sp, const json& rid, SessionOutput& out) {
  require_control(id, "setpoint");
  const auto& catalogue = scenario_->catalogue;
  std::vector<std::size_t> indices;
  for (const auto& v : sp.values) indices.push_back(catalogue.check_setpoint(v));  // all or nothing
  if (c.held_generation != scenario_->generation) {
    c.held.clear();
    c.held_generation = scenario_->generation;
  }
  std::vector<Command> commands;
  const auto now = clock_.now();
  clear_deadman(out);
  for (std::size_t k = 0; k < indices.size(); ++k) {
    commands.push_back(command(indices[k], sp.values[k].value, c.id));
    c.held[indices[k]] = Held{indices[k], sp.values[k].value, now};
  }
  if (!push(scenario_->generation, commands)) {
    throw ProtocolError(ErrorCode::unknown_variable, "the scenario changed; the set-points were not applied", "values");
  }
  if (!rid.is_null()) out.messages.push_back({id, protocol::encode_ack(rid, "setpoint")});
}

void Session::acquire(ClientId id, Client& c, const protocol::ControlAcquire& a, const json& rid, SessionOutput& out) {
  if (!config_.token.empty() && !c.authorized) {
    if (!a.token || *a.token != config_.token) {
      throw ProtocolError(ErrorCode::unauthorized, "this server needs a token to take control", "token");
    }
    c.authorized = true;
  }
  if (controller_ && !is_controller(id)) {
    const std::string& name = clients_.at(*controller_).name;
    const std::string held = "control is held by " + *holder_id() + (name.empty() ? "" : " (" + name + ")");
    if (!a.force) throw ProtocolError(ErrorCode::lease_held, held);
    // A forced takeover needs the server's token (checked above): a server without one offers none.
    if (config_.token.empty()) {
      throw ProtocolError(ErrorCode::unauthorized, held + "; this server has no token, so no forced takeover", "force");
    }
    release_control(clients_.at(*controller_), out);  // the old holder's set-points go to zero
  }
  const bool changed = !is_controller(id);
  controller_ = id;
  out.messages.push_back({id, protocol::encode_control(rid, c.id, c.name, true)});
  if (changed) send_control(out, id);
}

void Session::handle(ClientId id, const protocol::DecodedMessage& d, SessionOutput& out) {
  Client& c = clients_.at(id);
  const auto& msg = d.message;
  const auto reply = [&](std::string text) { out.messages.push_back({id, std::move(text)}); };
  if (!c.hello && !std::holds_alternative<protocol::Hello>(msg)) {
    throw ProtocolError(ErrorCode::hello_required, "send hello (protocol marops.v1) first");
  }
  if (const auto* hello = std::get_if<protocol::Hello>(&msg)) {
    if (hello->token && !config_.token.empty()) {
      if (*hello->token != config_.token) throw ProtocolError(ErrorCode::unauthorized, "wrong token", "token");
      c.authorized = true;
    }
    c.hello = true;
    c.name = hello->client;
    reply(protocol::encode_welcome(d.id, config_.server_name, c.id, scenario_->info, scenario_->catalogue,
                                   config_.limits, holder_id(), is_controller(id), status_().state, active_alarms()));
  } else if (const auto* sub = std::get_if<protocol::Subscribe>(&msg)) {
    subscribe(id, c, *sub, d.id, out);
  } else if (std::holds_alternative<protocol::Unsubscribe>(msg)) {
    c.subscription.reset();
    reply(protocol::encode_ack(d.id, "unsubscribe"));
  } else if (const auto* sp = std::get_if<protocol::Setpoint>(&msg)) {
    setpoint(id, c, *sp, d.id, out);
  } else if (const auto* env = std::get_if<protocol::Environment>(&msg)) {
    require_control(id, "environment");
    std::vector<Command> commands;
    for (const auto& [index, value] : scenario_->catalogue.environment_assignments(*env)) {
      commands.push_back(command(index, value, c.id + ":environment"));
    }
    if (!push(scenario_->generation, commands)) {
      throw ProtocolError(ErrorCode::unsupported, "the scenario changed; the environment was not applied");
    }
    if (!d.id.is_null()) reply(protocol::encode_ack(d.id, "environment"));
  } else if (const auto* a = std::get_if<protocol::ControlAcquire>(&msg)) {
    acquire(id, c, *a, d.id, out);
  } else if (std::holds_alternative<protocol::ControlRelease>(msg)) {
    require_control(id, "control_release");
    release_control(c, out);
    reply(protocol::encode_control(d.id, std::nullopt, "", false));
    send_control(out, id);
  } else if (const auto* sim = std::get_if<protocol::SimCommand>(&msg)) {
    require_control(id, "sim");
    out.sim.push_back(SimRequest{id, d.id, *sim});
  } else if (std::holds_alternative<protocol::StatusRequest>(msg)) {
    reply(status_message(d.id));
  } else if (const auto* ping = std::get_if<protocol::Ping>(&msg)) {
    reply(protocol::encode_pong(d.id, ping->payload));
  }
}

void Session::tick(SessionOutput& out) {
  timeouts(out);
  deadman(out);
}

void Session::timeouts(SessionOutput& out) {
  const auto now = clock_.now();
  for (auto& [id, c] : clients_) {
    if (c.hello || c.closing || now - c.opened <= seconds(config_.limits.hello_timeout_s)) continue;
    c.closing = true;
    out.messages.push_back({id, protocol::encode_error(nullptr, ErrorCode::hello_required,
                                                       "no hello within " + number_text(config_.limits.hello_timeout_s) +
                                                           " s of connecting; closing the connection")});
    out.close.push_back({id, "no hello"});
  }
  if (controller_ && now - clients_.at(*controller_).heard > seconds(config_.limits.lease_timeout_s)) {
    const ClientId holder = *controller_;
    release_control(clients_.at(holder), out);
    out.messages.push_back({holder, protocol::encode_error(nullptr, ErrorCode::not_controller,
                                                           "the control lease lapsed: no message for " +
                                                               number_text(config_.limits.lease_timeout_s) + " s")});
    send_control(out, std::nullopt);
  }
}

void Session::deadman(SessionOutput& out) {
  if (!controller_) return;
  Client& c = clients_.at(*controller_);
  const auto timeout = seconds(config_.limits.deadman_timeout_s);
  const auto now = clock_.now();
  std::vector<Command> commands;
  std::string names;
  for (auto& [index, held] : c.held) {
    if (held.value == 0.0 || now - held.refreshed <= timeout) continue;
    held.value = 0.0;
    commands.push_back(command(index, 0.0, c.id + ":deadman"));
    names += (names.empty() ? "" : ", ") + commands.back().variable;
  }
  if (commands.empty()) return;
  push(c.held_generation, commands);
  alarm(protocol::AlarmInfo{"deadman", true, to_seconds(status_().time), std::nullopt, config_.limits.deadman_timeout_s,
                            "set-points not refreshed within the dead-man timeout fell back to zero: " + names},
        out);
}

}  // namespace marops::server
