#pragma once
// Client -> server messages of marops.v1 (docs/protocol.md), decoded and checked for shape: JSON types, required
// fields, finite numbers, ranges that do not depend on the scenario. Scenario-dependent checks (variable names,
// operator inputs, min/max) are in catalogue.hpp. decode_client_message throws ProtocolError with the message's id.
// encode(...) writes the same messages (for the C++ client and the tests).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "marops/protocol/protocol.hpp"

namespace marops::protocol {

struct Hello {
  std::string protocol = protocol_version;
  std::string client;  // optional name (<= 64 characters)
  std::optional<std::string> token;
};

struct Subscribe {
  std::vector<std::string> variables;  // names or glob patterns, 1..1024
  std::optional<double> rate_hz;       // > 0; default: the step rate
};

struct Unsubscribe {};

// One set-point value as sent: a number, or a boolean (true = 1).
struct SetpointValue {
  std::string variable;
  double value = 0.0;
  bool was_boolean = false;
};
struct Setpoint {
  std::vector<SetpointValue> values;  // 1..64, in message order
};

// SI values (degrees already converted to rad and wrapped to [0, 2 pi)).
struct Environment {
  std::optional<double> wave_height_m, peak_period_s, wave_direction_rad;
  std::optional<double> wave2_height_m, wave2_peak_period_s, wave2_direction_rad;  // the second wave system
  std::optional<double> current_speed_m_per_s, current_direction_rad;
  std::optional<double> wind_speed_m_per_s, wind_direction_rad;
};

struct ControlAcquire {
  std::optional<std::string> token;
  bool force = false;  // take the lease from its holder (only with the server's token)
};
struct ControlRelease {};

struct SimCommand {
  enum class Kind { pause, resume, step, reset, set_rtf, load };
  Kind kind = Kind::pause;
  std::int64_t steps = 1;  // step only, 1..100000
  double rtf = 1.0;        // set_rtf only, 0..1000
  std::string scenario;    // load only, a safe name (see is_safe_scenario_name)
};
const char* to_string(SimCommand::Kind kind);

struct StatusRequest {};
struct Ping {
  nlohmann::json payload;
};

using ClientMessage = std::variant<Hello, Subscribe, Unsubscribe, Setpoint, Environment, ControlAcquire, ControlRelease,
                                   SimCommand, StatusRequest, Ping>;

struct DecodedMessage {
  nlohmann::json id;  // null when absent
  ClientMessage message;
};

// The message's type name ("hello", "setpoint", ...).
const char* type_name(const ClientMessage& message);

// Parses one text frame. Throws ProtocolError: bad_json, bad_message, unknown_type, unsupported_protocol, wrong_type,
// not_finite, out_of_range (with field and id set).
DecodedMessage decode_client_message(std::string_view text);

// A scenario name for `sim load`: letters, digits, '_', '-', '.', and '/' between folder names; no "..", no leading
// '/', no backslash, no '%', at most 128 characters.
bool is_safe_scenario_name(const std::string& name);

// Encoders (id omitted when null).
std::string encode(const ClientMessage& message, const nlohmann::json& id = nullptr);

}  // namespace marops::protocol
