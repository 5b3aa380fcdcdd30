#include "marops/protocol/server_messages.hpp"

#include <charconv>
#include <cmath>

#include "marops/config/json_reader.hpp"
#include "marops/core/enum_names.hpp"

namespace marops::protocol {

using nlohmann::json;

namespace {
std::string dump(json& m, const json& id) {
  if (!id.is_null()) m["id"] = id;
  return m.dump(-1, ' ', false, json::error_handler_t::replace);
}

void append_number(std::string& out, double x) {
  if (!std::isfinite(x)) {
    out += "null";
    return;
  }
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, x);
  out.append(buffer, r.ptr);
}
}  // namespace

json ScenarioInfo::to_json() const {
  return json{{"name", name},         {"file", file},           {"description", description},
              {"base_step_s", base_step_s}, {"step_rate_hz", step_rate_hz()}, {"run_id", run_id}};
}

json Limits::to_json() const {
  return json{{"max_message_bytes", max_message_bytes},
              {"max_messages_per_s", max_messages_per_s},
              {"max_clients", max_clients},
              {"deadman_timeout_s", deadman_timeout_s},
              {"hello_timeout_s", hello_timeout_s},
              {"lease_timeout_s", lease_timeout_s},
              {"min_rate_hz", min_rate_hz},
              {"max_subscription_variables", max_subscription_variables}};
}

const EnumNames<SimState, 3> sim_state_names{
    {{SimState::running, "running"}, {SimState::paused, "paused"}, {SimState::failed, "failed"}}};

const char* to_string(SimState state) { return name_of(sim_state_names, state); }

namespace {
// The environment fields the scenario supports and the variable each sets: {"wave_height_m": "vessel.wave_height"}.
json environment_json(const Catalogue& catalogue) {
  json out = json::object();
  for (const auto& b : catalogue.environment()) out[b.field] = b.variable;
  return out;
}
}  // namespace

namespace {
// An alarm's fields (the alarm message without its type; welcome.alarms).
json alarm_json(const AlarmInfo& a) {
  json m{{"name", a.name}, {"active", a.active}, {"t", a.t}, {"message", a.message}};
  if (a.value && std::isfinite(*a.value)) m["value"] = *a.value;
  if (a.limit && std::isfinite(*a.limit)) m["limit"] = *a.limit;
  return m;
}
}  // namespace

std::string encode_welcome(const json& id, const std::string& server, const std::string& session,
                           const ScenarioInfo& scenario, const Catalogue& catalogue, const Limits& limits,
                           const std::optional<std::string>& holder, bool you, SimState state,
                           const std::vector<AlarmInfo>& alarms) {
  json active = json::array();
  for (const auto& a : alarms) active.push_back(alarm_json(a));
  json m{{"type", "welcome"},
         {"protocol", protocol_version},
         {"server", server},
         {"session", session},
         {"scenario", scenario.to_json()},
         {"variables", catalogue.variables_json()},
         {"operator_inputs", catalogue.operator_inputs()},
         {"environment", environment_json(catalogue)},
         {"limits", limits.to_json()},
         {"control", json{{"holder", holder ? json(*holder) : json(nullptr)}, {"you", you}}},
         {"state", to_string(state)},
         {"alarms", std::move(active)}};
  return dump(m, id);
}

std::string encode_scenario(const ScenarioInfo& scenario, const Catalogue& catalogue) {
  json m{{"type", "scenario"},
         {"scenario", scenario.to_json()},
         {"variables", catalogue.variables_json()},
         {"operator_inputs", catalogue.operator_inputs()},
         {"environment", environment_json(catalogue)}};
  return dump(m, nullptr);
}

std::string encode_subscribed(const json& id, const std::vector<std::string>& names, double rate_hz, int decimation) {
  json m{{"type", "subscribed"}, {"variables", names}, {"rate_hz", rate_hz}, {"decimation", decimation}};
  return dump(m, id);
}

std::string encode_control(const json& id, const std::optional<std::string>& holder, const std::string& holder_name,
                           bool you) {
  json m{{"type", "control"}, {"holder", holder ? json(*holder) : json(nullptr)}, {"you", you}};
  if (holder && !holder_name.empty()) m["holder_name"] = holder_name;
  return dump(m, id);
}

std::string encode_status(const json& id, const StatusInfo& s) {
  const auto finite_or_zero = [](double x) { return std::isfinite(x) ? x : 0.0; };
  json m{{"type", "status"},
         {"state", to_string(s.state)},
         {"t", s.t},
         {"step", s.step},
         {"scenario", s.scenario},
         {"run_id", s.run_id},
         {"rtf", json{{"target", s.rtf_target}, {"total", finite_or_zero(s.rtf_total)}, {"rolling", finite_or_zero(s.rtf_rolling)}}},
         {"lateness_s", json{{"p50", s.lateness_p50_s}, {"p99", s.lateness_p99_s}, {"max", s.lateness_max_s}}},
         {"overruns", s.overruns},
         {"clients", s.clients},
         {"controller", s.controller ? json(*s.controller) : json(nullptr)},
         {"failure", s.failure ? json(*s.failure) : json(nullptr)}};
  return dump(m, id);
}

std::string encode_alarm(const AlarmInfo& a) {
  json m = alarm_json(a);
  m["type"] = "alarm";
  return dump(m, nullptr);
}

std::string encode_ack(const json& id, const std::string& of) {
  json m{{"type", "ack"}, {"of", of}};
  return dump(m, id);
}

std::string encode_pong(const json& id, const json& payload) {
  json m{{"type", "pong"}};
  if (!payload.is_null()) m["payload"] = payload;
  return dump(m, id);
}

std::string encode_error(const json& id, ErrorCode code, const std::string& message, const std::string& field) {
  json m{{"type", "error"}, {"code", to_string(code)}, {"message", message}};
  if (!field.empty()) m["field"] = field;
  return dump(m, id);
}

std::string encode_error(const ProtocolError& e) { return encode_error(e.id(), e.code(), e.what(), e.field()); }

void telemetry_prefix(std::string& out, double t, std::int64_t step, const double* values, std::size_t count) {
  out.clear();
  out += R"({"type":"telemetry","t":)";
  append_number(out, t);
  out += R"(,"step":)";
  out += std::to_string(step);
  out += R"(,"values":[)";
  for (std::size_t i = 0; i < count; ++i) {
    if (i) out += ',';
    append_number(out, values[i]);
  }
  out += ']';
}

void finish_telemetry(std::string& out, std::uint64_t dropped) {
  out += R"(,"dropped":)";
  out += std::to_string(dropped);
  out += '}';
}

json decode_server_message(const std::string& text) {
  json m;
  try {
    m = config::parse_json(text, "server message");
  } catch (const config::JsonError& e) {
    throw ProtocolError(ErrorCode::bad_json, std::string("invalid JSON from the server: ") + e.what());
  }
  if (!m.is_object() || !m.contains("type") || !m["type"].is_string()) {
    throw ProtocolError(ErrorCode::bad_message, "a server message is an object with a string 'type'");
  }
  return m;
}

}  // namespace marops::protocol
