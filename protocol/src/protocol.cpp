#include "marops/protocol/protocol.hpp"

#include <array>
#include <utility>

namespace marops::protocol {

namespace {
constexpr std::array<std::pair<ErrorCode, const char*>, 20> code_names{{
    {ErrorCode::bad_json, "bad_json"},
    {ErrorCode::bad_message, "bad_message"},
    {ErrorCode::unknown_type, "unknown_type"},
    {ErrorCode::unsupported_protocol, "unsupported_protocol"},
    {ErrorCode::hello_required, "hello_required"},
    {ErrorCode::wrong_type, "wrong_type"},
    {ErrorCode::not_finite, "not_finite"},
    {ErrorCode::out_of_range, "out_of_range"},
    {ErrorCode::unknown_variable, "unknown_variable"},
    {ErrorCode::not_operator_input, "not_operator_input"},
    {ErrorCode::unsupported, "unsupported"},
    {ErrorCode::not_controller, "not_controller"},
    {ErrorCode::lease_held, "lease_held"},
    {ErrorCode::unauthorized, "unauthorized"},
    {ErrorCode::rate_limited, "rate_limited"},
    {ErrorCode::too_many_clients, "too_many_clients"},
    {ErrorCode::scenario_not_found, "scenario_not_found"},
    {ErrorCode::scenario_invalid, "scenario_invalid"},
    {ErrorCode::sim_failed, "sim_failed"},
    {ErrorCode::internal, "internal"},
}};
}  // namespace

const char* to_string(ErrorCode code) {
  for (const auto& [c, name] : code_names) {
    if (c == code) return name;
  }
  return "internal";
}

ErrorCode error_code_from_string(const std::string& name) {
  for (const auto& [c, n] : code_names) {
    if (name == n) return c;
  }
  throw std::invalid_argument("unknown error code '" + name + "'");
}

}  // namespace marops::protocol
