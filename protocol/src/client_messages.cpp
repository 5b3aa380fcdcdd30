#include "marops/protocol/client_messages.hpp"

#include <cmath>

#include "marops/config/json_reader.hpp"
#include "marops/core/math/angles.hpp"

namespace marops::protocol {

using nlohmann::json;

namespace {

using config::JsonProblem;
using Reader = config::JsonReader;

// The field of a ProtocolError: the JSON pointer without its leading '/' ("values/crane.x"), empty for the message.
std::string field_of(const std::string& pointer) { return pointer.empty() ? pointer : pointer.substr(1); }

ErrorCode code_of(JsonProblem problem) {
  switch (problem) {
    case JsonProblem::syntax: return ErrorCode::bad_json;
    case JsonProblem::wrong_type: return ErrorCode::wrong_type;
    case JsonProblem::not_finite: return ErrorCode::not_finite;
    case JsonProblem::out_of_range: return ErrorCode::out_of_range;
    case JsonProblem::missing:
    case JsonProblem::unknown_key:
    case JsonProblem::invalid: return ErrorCode::bad_message;
  }
  return ErrorCode::bad_message;
}

// A refusal of the protocol's own (not a JSON shape): "<type>: <pointer>: <what>", the field the value's path.
[[noreturn]] void fail(ErrorCode code, const Reader& at, const std::string& what) {
  throw ProtocolError(code, at.where() + ": " + what, field_of(at.pointer()));
}

std::optional<double> optional_number(const Reader& m, const std::string& key) {
  if (const auto v = m.find(key)) return v->number();
  return std::nullopt;
}

std::optional<double> non_negative(const Reader& m, const std::string& key) {
  if (const auto v = m.find(key)) return v->non_negative();
  return std::nullopt;
}

// A direction given as "<base>_rad" or "<base>_deg" (one of them), returned in rad wrapped to [0, 2 pi).
std::optional<double> direction(const Reader& m, const std::string& base) {
  const std::string rad_key = base + "_rad", deg_key = base + "_deg";
  auto rad = optional_number(m, rad_key);
  auto deg = optional_number(m, deg_key);
  if (rad && deg) fail(ErrorCode::bad_message, m.at(deg_key), "give either '" + rad_key + "' or '" + deg_key + "', not both");
  if (!rad && !deg) return std::nullopt;
  return math::wrap_to_two_pi(rad ? *rad : math::deg_to_rad(*deg));
}

Hello decode_hello(const Reader& m) {
  Hello h;
  const Reader protocol = m.at("protocol");
  h.protocol = protocol.string();
  if (h.protocol != protocol_version) {
    fail(ErrorCode::unsupported_protocol, protocol,
         "protocol '" + h.protocol + "' is not supported; this server speaks " + protocol_version);
  }
  if (const auto c = m.find("client")) {
    h.client = c->string();
    if (h.client.size() > 64) c->expected("at most 64 characters", JsonProblem::out_of_range);
  }
  if (const auto t = m.find("token")) h.token = t->string();
  return h;
}

Subscribe decode_subscribe(const Reader& m) {
  Subscribe s;
  const Reader vars = m.at("variables");
  s.variables = vars.strings("a variable name or pattern");
  if (s.variables.empty() || s.variables.size() > 1024) {
    fail(ErrorCode::out_of_range, vars, "expected 1 to 1024 names, got " + std::to_string(s.variables.size()));
  }
  for (std::size_t i = 0; i < s.variables.size(); ++i) {
    if (s.variables[i].empty()) vars.at(i).expected("a variable name or pattern", JsonProblem::invalid);
  }
  if (const auto rate = m.find("rate_hz")) s.rate_hz = rate->positive("a rate > 0");
  return s;
}

Setpoint decode_setpoint(const Reader& m) {
  Setpoint s;
  const Reader values = m.at("values");
  const auto members = values.members();
  if (members.empty() || members.size() > 64) {
    fail(ErrorCode::out_of_range, values, "expected 1 to 64 variables, got " + std::to_string(members.size()));
  }
  for (const auto& [name, value] : members) {
    SetpointValue v;
    v.variable = name;
    if (value.json().is_boolean()) {
      v.value = value.boolean() ? 1.0 : 0.0;
      v.was_boolean = true;
    } else {
      v.value = value.number("a number or a boolean for " + name);
    }
    s.values.push_back(std::move(v));
  }
  return s;
}

Environment decode_environment(const Reader& m) {
  static const char* const known[] = {"wave_height_m", "peak_period_s", "wave_direction_rad", "wave_direction_deg",
                                      "wave2_height_m", "wave2_peak_period_s", "wave2_direction_rad", "wave2_direction_deg",
                                      "current_speed_m_per_s", "current_direction_rad", "current_direction_deg",
                                      "wind_speed_m_per_s", "wind_direction_rad", "wind_direction_deg"};
  for (const auto& [key, value] : m.members()) {
    if (key == "type" || key == "id") continue;
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok) fail(ErrorCode::bad_message, value, "unknown environment field '" + key + "' (units go in the name, e.g. wave_direction_deg)");
  }
  Environment e;
  e.wave_height_m = non_negative(m, "wave_height_m");
  e.peak_period_s = non_negative(m, "peak_period_s");
  e.wave_direction_rad = direction(m, "wave_direction");
  e.wave2_height_m = non_negative(m, "wave2_height_m");
  e.wave2_peak_period_s = non_negative(m, "wave2_peak_period_s");
  e.wave2_direction_rad = direction(m, "wave2_direction");
  e.current_speed_m_per_s = non_negative(m, "current_speed_m_per_s");
  e.current_direction_rad = direction(m, "current_direction");
  e.wind_speed_m_per_s = non_negative(m, "wind_speed_m_per_s");
  e.wind_direction_rad = direction(m, "wind_direction");
  if (!e.wave_height_m && !e.peak_period_s && !e.wave_direction_rad && !e.wave2_height_m && !e.wave2_peak_period_s &&
      !e.wave2_direction_rad && !e.current_speed_m_per_s && !e.current_direction_rad && !e.wind_speed_m_per_s &&
      !e.wind_direction_rad) {
    fail(ErrorCode::bad_message, m, "an environment message needs at least one field");
  }
  return e;
}

SimCommand decode_sim(const Reader& m) {
  SimCommand s;
  const Reader c = m.at("command");
  const std::string command = c.string();
  if (command == "pause") s.kind = SimCommand::Kind::pause;
  else if (command == "resume") s.kind = SimCommand::Kind::resume;
  else if (command == "step") s.kind = SimCommand::Kind::step;
  else if (command == "reset") s.kind = SimCommand::Kind::reset;
  else if (command == "set_rtf") s.kind = SimCommand::Kind::set_rtf;
  else if (command == "load") s.kind = SimCommand::Kind::load;
  else fail(ErrorCode::bad_message, c, "unknown sim command '" + command + "' (pause, resume, step, reset, set_rtf, load)");
  if (s.kind == SimCommand::Kind::step) {
    if (const auto n = m.find("steps")) {
      s.steps = n->integer();
      if (s.steps < 1 || s.steps > 100000) n->expected("1 to 100000 steps", JsonProblem::out_of_range);
    }
  }
  if (s.kind == SimCommand::Kind::set_rtf) {
    const Reader rtf = m.at("rtf");
    s.rtf = rtf.number();
    if (s.rtf < 0 || s.rtf > 1000) rtf.expected("0 (as fast as possible) to 1000", JsonProblem::out_of_range);
  }
  if (s.kind == SimCommand::Kind::load) {
    const Reader name = m.at("scenario");
    s.scenario = name.string();
    if (!is_safe_scenario_name(s.scenario)) {
      fail(ErrorCode::scenario_not_found, name,
           "'" + s.scenario + "' is not a scenario name (a name in the scenarios folder, never a path)");
    }
  }
  return s;
}

ClientMessage decode_typed(const std::string& t, const Reader& m) {
  if (t == "hello") return decode_hello(m);
  if (t == "subscribe") return decode_subscribe(m);
  if (t == "unsubscribe") return Unsubscribe{};
  if (t == "setpoint") return decode_setpoint(m);
  if (t == "environment") return decode_environment(m);
  if (t == "control_acquire") {
    ControlAcquire a;
    if (const auto tok = m.find("token")) a.token = tok->string();
    if (const auto force = m.find("force")) a.force = force->boolean();
    return a;
  }
  if (t == "control_release") return ControlRelease{};
  if (t == "sim") return decode_sim(m);
  if (t == "status") return StatusRequest{};
  if (t == "ping") {
    Ping p;
    if (const auto payload = m.find("payload")) p.payload = payload->json();
    return p;
  }
  fail(ErrorCode::unknown_type, m.at("type"),
       "unknown message type '" + t + "' (hello, subscribe, unsubscribe, setpoint, environment, control_acquire, "
       "control_release, sim, status, ping)");
}

}  // namespace

const char* to_string(SimCommand::Kind kind) {
  switch (kind) {
    case SimCommand::Kind::pause: return "pause";
    case SimCommand::Kind::resume: return "resume";
    case SimCommand::Kind::step: return "step";
    case SimCommand::Kind::reset: return "reset";
    case SimCommand::Kind::set_rtf: return "set_rtf";
    case SimCommand::Kind::load: return "load";
  }
  return "pause";
}

const char* type_name(const ClientMessage& message) {
  static const char* const names[] = {"hello", "subscribe", "unsubscribe", "setpoint", "environment",
                                      "control_acquire", "control_release", "sim", "status", "ping"};
  return names[message.index()];
}

bool is_safe_scenario_name(const std::string& name) {
  if (name.empty() || name.size() > 128) return false;
  if (name.front() == '/' || name.front() == '.' || name.back() == '/') return false;
  if (name.find("..") != std::string::npos || name.find("//") != std::string::npos) return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-' || c == '.' || c == '/';
    if (!ok) return false;
  }
  return true;
}

DecodedMessage decode_client_message(std::string_view text) {
  DecodedMessage out;
  try {
    const json m = config::parse_json(text, "message");
    const Reader message(m, "message");
    if (!m.is_object()) message.expected("a message (a JSON object)", JsonProblem::invalid);
    if (const auto id = message.find("id")) {
      if (!m["id"].is_string() && !m["id"].is_number_integer()) id->expected("a string or an integer");
      out.id = m["id"];
    }
    const Reader type_field = message.at("type");
    if (!m["type"].is_string()) type_field.expected("a message type (a string)", JsonProblem::invalid);
    const std::string type = type_field.string("a message type");
    out.message = decode_typed(type, Reader(m, type));
  } catch (const config::JsonError& e) {
    ProtocolError error(code_of(e.problem()), e.what(), field_of(e.pointer()));
    error.set_id(out.id);
    throw error;
  } catch (ProtocolError& e) {
    e.set_id(out.id);
    throw;
  }
  return out;
}

namespace {
struct Encoder {
  json& m;
  void operator()(const Hello& h) {
    m["type"] = "hello";
    m["protocol"] = h.protocol;
    if (!h.client.empty()) m["client"] = h.client;
    if (h.token) m["token"] = *h.token;
  }
  void operator()(const Subscribe& s) {
    m["type"] = "subscribe";
    m["variables"] = s.variables;
    if (s.rate_hz) m["rate_hz"] = *s.rate_hz;
  }
  void operator()(const Unsubscribe&) { m["type"] = "unsubscribe"; }
  void operator()(const Setpoint& s) {
    m["type"] = "setpoint";
    json values = json::object();
    for (const auto& v : s.values) {
      if (v.was_boolean) values[v.variable] = v.value != 0.0;
      else values[v.variable] = v.value;
    }
    m["values"] = std::move(values);
  }
  void operator()(const Environment& e) {
    m["type"] = "environment";
    if (e.wave_height_m) m["wave_height_m"] = *e.wave_height_m;
    if (e.peak_period_s) m["peak_period_s"] = *e.peak_period_s;
    if (e.wave_direction_rad) m["wave_direction_rad"] = *e.wave_direction_rad;
    if (e.wave2_height_m) m["wave2_height_m"] = *e.wave2_height_m;
    if (e.wave2_peak_period_s) m["wave2_peak_period_s"] = *e.wave2_peak_period_s;
    if (e.wave2_direction_rad) m["wave2_direction_rad"] = *e.wave2_direction_rad;
    if (e.current_speed_m_per_s) m["current_speed_m_per_s"] = *e.current_speed_m_per_s;
    if (e.current_direction_rad) m["current_direction_rad"] = *e.current_direction_rad;
    if (e.wind_speed_m_per_s) m["wind_speed_m_per_s"] = *e.wind_speed_m_per_s;
    if (e.wind_direction_rad) m["wind_direction_rad"] = *e.wind_direction_rad;
  }
  void operator()(const ControlAcquire& a) {
    m["type"] = "control_acquire";
    if (a.token) m["token"] = *a.token;
    if (a.force) m["force"] = true;
  }
  void operator()(const ControlRelease&) { m["type"] = "control_release"; }
  void operator()(const SimCommand& s) {
    m["type"] = "sim";
    m["command"] = to_string(s.kind);
    if (s.kind == SimCommand::Kind::step) m["steps"] = s.steps;
    if (s.kind == SimCommand::Kind::set_rtf) m["rtf"] = s.rtf;
    if (s.kind == SimCommand::Kind::load) m["scenario"] = s.scenario;
  }
  void operator()(const StatusRequest&) { m["type"] = "status"; }
  void operator()(const Ping& p) {
    m["type"] = "ping";
    if (!p.payload.is_null()) m["payload"] = p.payload;
  }
};
}  // namespace

std::string encode(const ClientMessage& message, const json& id) {
  json m = json::object();
  std::visit(Encoder{m}, message);
  if (!id.is_null()) m["id"] = id;
  return m.dump();
}

}  // namespace marops::protocol
