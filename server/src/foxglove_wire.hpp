#pragma once
// The foxglove.websocket.v1 wire format (docs/foxglove.md), without sockets: the server's JSON operations (serverInfo,
// advertise, unadvertise, status), its binary frames (message data, time) and the decoding of what a client sends
// (JSON operations by their `op`, binary client message data and service call requests). All integers of a binary
// frame are little-endian; times are nanoseconds of simulation time.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace marops::server::foxglove {

inline constexpr const char* subprotocol = "foxglove.websocket.v1";

// Server binary opcodes and client binary opcodes (the spec numbers each direction on its own).
enum class ServerOpcode : std::uint8_t { message_data = 1, time = 2, service_call_response = 3 };
enum class ClientOpcode : std::uint8_t { message_data = 1, service_call_request = 2 };

// Status levels.
enum class Level { info = 0, warning = 1, error = 2 };

struct ChannelAdvert {
  std::uint32_t id = 0;
  std::string topic;
  std::string encoding = "json";
  std::string schema_name;
  std::string schema;  // a JSON Schema, as text
};

std::string server_info(const std::string& name, const std::vector<std::string>& capabilities,
                        const std::string& session_id);
std::string advertise(const std::vector<ChannelAdvert>& channels);
std::string unadvertise(const std::vector<std::uint32_t>& channel_ids);
std::string status(Level level, const std::string& message);

struct ServiceAdvert {
  std::uint32_t id = 0;
  std::string name, type;
  std::string request_schema, response_schema;  // JSON Schemas, as text
};
std::string advertise_services(const std::vector<ServiceAdvert>& services);
// A failed service call (JSON op serviceCallFailure).
std::string service_call_failure(std::uint32_t service_id, std::uint32_t call_id, const std::string& message);
// Opcode 3: service id (u32), call id (u32), encoding length (u32), encoding, payload.
std::string service_call_response(std::uint32_t service_id, std::uint32_t call_id, const std::string& encoding,
                                  std::string_view payload);

// Opcode 1: subscription id (u32), receive timestamp (u64 ns), payload.
std::string message_data(std::uint32_t subscription_id, std::uint64_t timestamp_ns, std::string_view payload);
// Opcode 2: timestamp (u64 ns).
std::string time_frame(std::uint64_t timestamp_ns);

// A binary frame a client sent. Throws std::invalid_argument with a sentence on an unknown opcode or a short frame.
struct ClientBinary {
  ClientOpcode opcode = ClientOpcode::message_data;
  std::uint32_t channel_or_service_id = 0;  // the client channel (message data) or the service (call request)
  std::uint32_t call_id = 0;                // call requests only
  std::string encoding;                     // call requests only
  std::string_view payload;                 // points into the frame
};
ClientBinary decode_client_binary(std::string_view frame);

// Little-endian helpers (exposed for tests).
void append_u32(std::string& out, std::uint32_t v);
void append_u64(std::string& out, std::uint64_t v);
std::uint32_t read_u32(std::string_view in, std::size_t at);
std::uint64_t read_u64(std::string_view in, std::size_t at);

// The value of `name` in the query of a request target ("/?token=a%20b" -> "a b"), percent-decoded ('+' is a space);
// nullopt when absent.
std::optional<std::string> query_parameter(std::string_view target, std::string_view name);

// {"sec": .., "nsec": ..} of a non-negative simulation time.
nlohmann::json time_json(std::uint64_t timestamp_ns);

}  // namespace marops::server::foxglove
