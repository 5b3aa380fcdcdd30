#pragma once
// Server -> client messages of marops.v1 (docs/protocol.md): encoders used by the server, and a small decoder the
// clients use (parse + check the type). Telemetry is written without building a JSON tree: a frame is serialized once
// per selection (telemetry_prefix) and each client appends its own dropped-frame count (finish_telemetry).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "marops/protocol/catalogue.hpp"
#include "marops/protocol/protocol.hpp"

namespace marops::protocol {

struct ScenarioInfo {
  std::string name, file, description, run_id;
  double base_step_s = 0.0;
  double step_rate_hz() const { return base_step_s > 0 ? 1.0 / base_step_s : 0.0; }
  nlohmann::json to_json() const;
};

struct Limits {
  std::size_t max_message_bytes = 64 * 1024;
  double max_messages_per_s = 200.0;
  double message_burst = 400.0;
  std::size_t max_clients = 64;
  double deadman_timeout_s = 0.5;
  double hello_timeout_s = 5.0;   // a connection that has not said hello by then is closed
  double lease_timeout_s = 10.0;  // the lease lapses after this long without a message from its holder
  double min_rate_hz = 0.01;      // the slowest subscription (one frame per 100 s)
  std::size_t max_subscription_variables = 1024;
  std::size_t max_send_buffer_bytes = 1024 * 1024;
  nlohmann::json to_json() const;
};

enum class SimState { running, paused, failed };
const char* to_string(SimState state);

struct StatusInfo {
  SimState state = SimState::running;
  double t = 0.0;
  std::int64_t step = 0;
  std::string scenario, run_id;
  double rtf_target = 1.0, rtf_total = 0.0, rtf_rolling = 0.0;
  double lateness_p50_s = 0.0, lateness_p99_s = 0.0, lateness_max_s = 0.0;
  std::int64_t overruns = 0;
  std::size_t clients = 0;
  std::optional<std::string> controller;
  std::optional<std::string> failure;
};

struct AlarmInfo {
  std::string name;
  bool active = false;
  double t = 0.0;
  std::optional<double> value, limit;
  std::string message;
};

// alarms: the active ones (welcome.alarms), so a client that joins late sees them.
std::string encode_welcome(const nlohmann::json& id, const std::string& server, const std::string& session,
                           const ScenarioInfo& scenario, const Catalogue& catalogue, const Limits& limits,
                           const std::optional<std::string>& holder, bool you, SimState state,
                           const std::vector<AlarmInfo>& alarms = {});
std::string encode_scenario(const ScenarioInfo& scenario, const Catalogue& catalogue);
std::string encode_subscribed(const nlohmann::json& id, const std::vector<std::string>& names, double rate_hz, int decimation);
std::string encode_control(const nlohmann::json& id, const std::optional<std::string>& holder,
                           const std::string& holder_name, bool you);
std::string encode_status(const nlohmann::json& id, const StatusInfo& status);
std::string encode_alarm(const AlarmInfo& alarm);
std::string encode_ack(const nlohmann::json& id, const std::string& of);
std::string encode_pong(const nlohmann::json& id, const nlohmann::json& payload);
std::string encode_error(const nlohmann::json& id, ErrorCode code, const std::string& message, const std::string& field = {});
std::string encode_error(const ProtocolError& error);

// Telemetry: `{"type":"telemetry","t":..,"step":..,"values":[..]` (no closing brace); values in the given order,
// non-finite as null, numbers round-trip exact (shortest form).
void telemetry_prefix(std::string& out, double t, std::int64_t step, const double* values, std::size_t count);
// Appends `,"dropped":N}`.
void finish_telemetry(std::string& out, std::uint64_t dropped);

// Client side: parses a server message; throws ProtocolError(bad_json / bad_message) when it is not an object with a
// string type.
nlohmann::json decode_server_message(const std::string& text);

}  // namespace marops::protocol
