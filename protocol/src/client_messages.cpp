#include "marops/protocol/client_messages.hpp"

#include <cmath>

#include "marops/core/math/angles.hpp"

namespace marops::protocol {

using nlohmann::json;

namespace {

const char* json_kind(const json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  return "an object";
}

[[noreturn]] void fail(ErrorCode code, const std::string& message, const std::string& field) {
  throw ProtocolError(code, message, field);
}

// Field readers: each names the field in its error.
const json* optional_field(const json& object, const char* key) {
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

const json& required_field(const json& object, const char* key) {
  const json* v = optional_field(object, key);
  if (!v) fail(ErrorCode::bad_message, std::string("missing required field '") + key + "'", key);
  return *v;
}

double finite_number(const json& v, const std::string& field) {
  if (!v.is_number()) fail(ErrorCode::wrong_type, "'" + field + "' must be a number, got " + json_kind(v), field);
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(ErrorCode::not_finite, "'" + field + "' must be finite", field);
  return x;
}

std::string string_field(const json& v, const std::string& field) {
  if (!v.is_string()) fail(ErrorCode::wrong_type, "'" + field + "' must be a string, got " + json_kind(v), field);
  return v.get<std::string>();
}

std::optional<double> optional_number(const json& object, const char* key) {
  const json* v = optional_field(object, key);
  if (!v) return std::nullopt;
  return finite_number(*v, key);
}

std::optional<double> non_negative(const json& object, const char* key) {
  auto x = optional_number(object, key);
  if (x && *x < 0) fail(ErrorCode::out_of_range, std::string("'") + key + "' must be >= 0", key);
  return x;
}

// A direction given as "<base>_rad" or "<base>_deg" (one of them), returned in rad wrapped to [0, 2 pi).
std::optional<double> direction(const json& object, const std::string& base) {
  const std::string rad_key = base + "_rad", deg_key = base + "_deg";
  auto rad = optional_number(object, rad_key.c_str());
  auto deg = optional_number(object, deg_key.c_str());
  if (rad && deg) fail(ErrorCode::bad_message, "give either '" + rad_key + "' or '" + deg_key + "', not both", deg_key);
  if (!rad && !deg) return std::nullopt;
  return math::wrap_to_two_pi(rad ? *rad : math::deg_to_rad(*deg));
}

Hello decode_hello(const json& m) {
  Hello h;
  h.protocol = string_field(required_field(m, "protocol"), "protocol");
  if (h.protocol != protocol_version) {
    fail(ErrorCode::unsupported_protocol,
         "protocol '" + h.protocol + "' is not supported; this server speaks " + protocol_version, "protocol");
  }
  if (const json* c = optional_field(m, "client")) {
    h.client = string_field(*c, "client");
    if (h.client.size() > 64) fail(ErrorCode::out_of_range, "'client' is longer than 64 characters", "client");
  }
  if (const json* t = optional_field(m, "token")) h.token = string_field(*t, "token");
  return h;
}

Subscribe decode_subscribe(const json& m) {
  Subscribe s;
  const json& vars = required_field(m, "variables");
  if (!vars.is_array()) fail(ErrorCode::wrong_type, std::string("'variables' must be an array, got ") + json_kind(vars), "variables");
  if (vars.empty() || vars.size() > 1024) fail(ErrorCode::out_of_range, "'variables' must hold 1 to 1024 names", "variables");
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const std::string field = "variables/" + std::to_string(i);
    s.variables.push_back(string_field(vars[i], field));
    if (s.variables.back().empty()) fail(ErrorCode::bad_message, "an empty variable name", field);
  }
  s.rate_hz = optional_number(m, "rate_hz");
  if (s.rate_hz && !(*s.rate_hz > 0)) fail(ErrorCode::out_of_range, "'rate_hz' must be > 0", "rate_hz");
  return s;
}

Setpoint decode_setpoint(const json& m) {
  Setpoint s;
  const json& values = required_field(m, "values");
  if (!values.is_object()) fail(ErrorCode::wrong_type, std::string("'values' must be an object, got ") + json_kind(values), "values");
  if (values.empty() || values.size() > 64) fail(ErrorCode::out_of_range, "'values' must hold 1 to 64 variables", "values");
  for (const auto& item : values.items()) {
    const std::string field = "values/" + item.key();
    SetpointValue v;
    v.variable = item.key();
    if (item.value().is_boolean()) {
      v.value = item.value().get<bool>() ? 1.0 : 0.0;
      v.was_boolean = true;
    } else if (item.value().is_number()) {
      v.value = item.value().get<double>();
      if (!std::isfinite(v.value)) fail(ErrorCode::not_finite, item.key() + ": the value must be finite", field);
    } else {
      fail(ErrorCode::wrong_type, item.key() + ": expected a number or a boolean, got " + json_kind(item.value()), field);
    }
    s.values.push_back(std::move(v));
  }
  return s;
}

Environment decode_environment(const json& m) {
  static const char* const known[] = {"wave_height_m", "peak_period_s", "wave_direction_rad", "wave_direction_deg",
                                      "current_speed_m_per_s", "current_direction_rad", "current_direction_deg",
                                      "wind_speed_m_per_s", "wind_direction_rad", "wind_direction_deg"};
  for (const auto& item : m.items()) {
    if (item.key() == "type" || item.key() == "id") continue;
    bool ok = false;
    for (const char* k : known) ok = ok || item.key() == k;
    if (!ok) fail(ErrorCode::bad_message, "unknown environment field '" + item.key() + "' (units go in the name, e.g. wave_direction_deg)", item.key());
  }
  Environment e;
  e.wave_height_m = non_negative(m, "wave_height_m");
  e.peak_period_s = non_negative(m, "peak_period_s");
  e.wave_direction_rad = direction(m, "wave_direction");
  e.current_speed_m_per_s = non_negative(m, "current_speed_m_per_s");
  e.current_direction_rad = direction(m, "current_direction");
  e.wind_speed_m_per_s = non_negative(m, "wind_speed_m_per_s");
  e.wind_direction_rad = direction(m, "wind_direction");
  if (!e.wave_height_m && !e.peak_period_s && !e.wave_direction_rad && !e.current_speed_m_per_s &&
      !e.current_direction_rad && !e.wind_speed_m_per_s && !e.wind_direction_rad) {
    fail(ErrorCode::bad_message, "an environment message needs at least one field", "");
  }
  return e;
}

SimCommand decode_sim(const json& m) {
  SimCommand s;
  const std::string command = string_field(required_field(m, "command"), "command");
  if (command == "pause") s.kind = SimCommand::Kind::pause;
  else if (command == "resume") s.kind = SimCommand::Kind::resume;
  else if (command == "step") s.kind = SimCommand::Kind::step;
  else if (command == "reset") s.kind = SimCommand::Kind::reset;
  else if (command == "set_rtf") s.kind = SimCommand::Kind::set_rtf;
  else if (command == "load") s.kind = SimCommand::Kind::load;
  else fail(ErrorCode::bad_message, "unknown sim command '" + command + "' (pause, resume, step, reset, set_rtf, load)", "command");
  if (s.kind == SimCommand::Kind::step) {
    if (const json* n = optional_field(m, "steps")) {
      if (!n->is_number_integer()) fail(ErrorCode::wrong_type, std::string("'steps' must be an integer, got ") + json_kind(*n), "steps");
      s.steps = n->get<std::int64_t>();
      if (s.steps < 1 || s.steps > 100000) fail(ErrorCode::out_of_range, "'steps' must be 1 to 100000", "steps");
    }
  }
  if (s.kind == SimCommand::Kind::set_rtf) {
    s.rtf = finite_number(required_field(m, "rtf"), "rtf");
    if (s.rtf < 0 || s.rtf > 1000) fail(ErrorCode::out_of_range, "'rtf' must be 0 (as fast as possible) to 1000", "rtf");
  }
  if (s.kind == SimCommand::Kind::load) {
    s.scenario = string_field(required_field(m, "scenario"), "scenario");
    if (!is_safe_scenario_name(s.scenario)) {
      fail(ErrorCode::scenario_not_found, "'" + s.scenario + "' is not a scenario name (a name in the scenarios folder, never a path)", "scenario");
    }
  }
  return s;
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
  json m;
  try {
    m = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    throw ProtocolError(ErrorCode::bad_json, std::string("invalid JSON: ") + e.what());
  } catch (const json::exception& e) {
    throw ProtocolError(ErrorCode::bad_json, std::string("invalid JSON: ") + e.what());
  }
  DecodedMessage out;
  try {
    if (!m.is_object()) fail(ErrorCode::bad_message, std::string("a message is a JSON object, got ") + json_kind(m), "");
    if (const json* id = optional_field(m, "id")) {
      if (!id->is_string() && !id->is_number_integer()) fail(ErrorCode::wrong_type, "'id' must be a string or an integer", "id");
      out.id = *id;
    }
    const json* type = optional_field(m, "type");
    if (!type) fail(ErrorCode::bad_message, "missing required field 'type'", "type");
    const std::string t = string_field(*type, "type");
    if (t == "hello") out.message = decode_hello(m);
    else if (t == "subscribe") out.message = decode_subscribe(m);
    else if (t == "unsubscribe") out.message = Unsubscribe{};
    else if (t == "setpoint") out.message = decode_setpoint(m);
    else if (t == "environment") out.message = decode_environment(m);
    else if (t == "control_acquire") {
      ControlAcquire a;
      if (const json* tok = optional_field(m, "token")) a.token = string_field(*tok, "token");
      out.message = a;
    } else if (t == "control_release") out.message = ControlRelease{};
    else if (t == "sim") out.message = decode_sim(m);
    else if (t == "status") out.message = StatusRequest{};
    else if (t == "ping") {
      Ping p;
      if (const json* payload = optional_field(m, "payload")) p.payload = *payload;
      out.message = p;
    } else {
      fail(ErrorCode::unknown_type,
           "unknown message type '" + t + "' (hello, subscribe, unsubscribe, setpoint, environment, control_acquire, "
           "control_release, sim, status, ping)", "type");
    }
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
    if (e.current_speed_m_per_s) m["current_speed_m_per_s"] = *e.current_speed_m_per_s;
    if (e.current_direction_rad) m["current_direction_rad"] = *e.current_direction_rad;
    if (e.wind_speed_m_per_s) m["wind_speed_m_per_s"] = *e.wind_speed_m_per_s;
    if (e.wind_direction_rad) m["wind_direction_rad"] = *e.wind_direction_rad;
  }
  void operator()(const ControlAcquire& a) {
    m["type"] = "control_acquire";
    if (a.token) m["token"] = *a.token;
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
