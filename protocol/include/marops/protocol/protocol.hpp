#pragma once
// marops.v1 protocol basics: the version string (WebSocket subprotocol and hello.protocol), the error codes of
// docs/protocol.md and the exception that carries one (code, message, offending field path).
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace marops::protocol {

inline constexpr const char* protocol_version = "marops.v1";

enum class ErrorCode {
  bad_json,
  bad_message,
  unknown_type,
  unsupported_protocol,
  hello_required,
  wrong_type,
  not_finite,
  out_of_range,
  unknown_variable,
  not_operator_input,
  unsupported,
  not_controller,
  lease_held,
  unauthorized,
  rate_limited,
  too_many_clients,
  scenario_not_found,
  scenario_invalid,
  sim_failed,
  internal,
};

const char* to_string(ErrorCode code);
// Throws std::invalid_argument for an unknown name.
ErrorCode error_code_from_string(const std::string& name);

// A refused message. field is a '/'-separated path into the message ("values/plant.x"), empty when none applies;
// id is the message's id when it could be read (null otherwise), for the reply.
class ProtocolError : public std::runtime_error {
 public:
  ProtocolError(ErrorCode code, const std::string& message, std::string field = {})
      : std::runtime_error(message), code_(code), field_(std::move(field)) {}
  ErrorCode code() const noexcept { return code_; }
  const std::string& field() const noexcept { return field_; }
  const nlohmann::json& id() const noexcept { return id_; }
  void set_id(nlohmann::json id) { id_ = std::move(id); }

 private:
  ErrorCode code_;
  std::string field_;
  nlohmann::json id_;
};

}  // namespace marops::protocol
