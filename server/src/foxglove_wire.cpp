#include "foxglove_wire.hpp"

#include <stdexcept>

namespace marops::server::foxglove {

using nlohmann::json;

std::string server_info(const std::string& name, const std::vector<std::string>& capabilities,
                        const std::string& session_id) {
  json m{{"op", "serverInfo"}, {"name", name}, {"capabilities", capabilities}, {"sessionId", session_id},
         {"metadata", json::object()}};
  m["supportedEncodings"] = json::array({"json"});
  return m.dump();
}

std::string advertise(const std::vector<ChannelAdvert>& channels) {
  json list = json::array();
  for (const auto& c : channels) {
    list.push_back({{"id", c.id}, {"topic", c.topic}, {"encoding", c.encoding}, {"schemaName", c.schema_name},
                    {"schema", c.schema}, {"schemaEncoding", "jsonschema"}});
  }
  return json{{"op", "advertise"}, {"channels", std::move(list)}}.dump();
}

std::string unadvertise(const std::vector<std::uint32_t>& channel_ids) {
  return json{{"op", "unadvertise"}, {"channelIds", channel_ids}}.dump();
}

std::string status(Level level, const std::string& message) {
  return json{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}}.dump();
}

std::string advertise_services(const std::vector<ServiceAdvert>& services) {
  json list = json::array();
  for (const auto& s : services) {
    list.push_back({{"id", s.id}, {"name", s.name}, {"type", s.type}, {"requestSchema", s.request_schema},
                    {"responseSchema", s.response_schema}});
  }
  return json{{"op", "advertiseServices"}, {"services", std::move(list)}}.dump();
}

std::string service_call_failure(std::uint32_t service_id, std::uint32_t call_id, const std::string& message) {
  return json{{"op", "serviceCallFailure"}, {"serviceId", service_id}, {"callId", call_id}, {"message", message}}.dump();
}

void append_u32(std::string& out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xffu));
}

void append_u64(std::string& out, std::uint64_t v) {
  for (int k = 0; k < 8; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xffu));
}

std::uint32_t read_u32(std::string_view in, std::size_t at) {
  std::uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(in[at + k])) << (8 * k);
  return v;
}

std::uint64_t read_u64(std::string_view in, std::size_t at) {
  std::uint64_t v = 0;
  for (int k = 0; k < 8; ++k) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(in[at + k])) << (8 * k);
  return v;
}

std::string message_data(std::uint32_t subscription_id, std::uint64_t timestamp_ns, std::string_view payload) {
  std::string out;
  out.reserve(13 + payload.size());
  out.push_back(static_cast<char>(ServerOpcode::message_data));
  append_u32(out, subscription_id);
  append_u64(out, timestamp_ns);
  out.append(payload);
  return out;
}

std::string service_call_response(std::uint32_t service_id, std::uint32_t call_id, const std::string& encoding,
                                  std::string_view payload) {
  std::string out;
  out.reserve(13 + encoding.size() + payload.size());
  out.push_back(static_cast<char>(ServerOpcode::service_call_response));
  append_u32(out, service_id);
  append_u32(out, call_id);
  append_u32(out, static_cast<std::uint32_t>(encoding.size()));
  out.append(encoding);
  out.append(payload);
  return out;
}

std::string time_frame(std::uint64_t timestamp_ns) {
  std::string out;
  out.push_back(static_cast<char>(ServerOpcode::time));
  append_u64(out, timestamp_ns);
  return out;
}

ClientBinary decode_client_binary(std::string_view frame) {
  if (frame.empty()) throw std::invalid_argument("an empty binary frame (expected an opcode byte)");
  ClientBinary b;
  const auto op = static_cast<unsigned char>(frame[0]);
  if (op == static_cast<unsigned char>(ClientOpcode::message_data)) {
    if (frame.size() < 5) throw std::invalid_argument("client message data shorter than its 5-byte header");
    b.opcode = ClientOpcode::message_data;
    b.channel_or_service_id = read_u32(frame, 1);
    b.payload = frame.substr(5);
    return b;
  }
  if (op == static_cast<unsigned char>(ClientOpcode::service_call_request)) {
    if (frame.size() < 13) throw std::invalid_argument("service call request shorter than its 13-byte header");
    b.opcode = ClientOpcode::service_call_request;
    b.channel_or_service_id = read_u32(frame, 1);
    b.call_id = read_u32(frame, 5);
    const std::uint32_t length = read_u32(frame, 9);
    if (length > frame.size() - 13) throw std::invalid_argument("service call request: its encoding runs past the frame");
    b.encoding = std::string(frame.substr(13, length));
    b.payload = frame.substr(13 + length);
    return b;
  }
  throw std::invalid_argument("unknown binary opcode " + std::to_string(op) +
                              " (1: client message data, 2: service call request)");
}

namespace {
int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string percent_decode(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '+') {
      out.push_back(' ');
    } else if (text[i] == '%' && i + 2 < text.size() && hex_digit(text[i + 1]) >= 0 &&
               hex_digit(text[i + 2]) >= 0) {
      out.push_back(static_cast<char>(hex_digit(text[i + 1]) * 16 + hex_digit(text[i + 2])));
      i += 2;
    } else {
      out.push_back(text[i]);
    }
  }
  return out;
}
}  // namespace

std::optional<std::string> query_parameter(std::string_view target, std::string_view name) {
  const auto q = target.find('?');
  if (q == std::string_view::npos) return std::nullopt;
  std::string_view query = target.substr(q + 1);
  query = query.substr(0, query.find('#'));
  while (!query.empty()) {
    const auto amp = query.find('&');
    const std::string_view pair = query.substr(0, amp);
    const auto eq = pair.find('=');
    if (percent_decode(pair.substr(0, eq)) == name) {
      return eq == std::string_view::npos ? std::string() : percent_decode(pair.substr(eq + 1));
    }
    if (amp == std::string_view::npos) break;
    query = query.substr(amp + 1);
  }
  return std::nullopt;
}

json time_json(std::uint64_t timestamp_ns) {
  return json{{"sec", timestamp_ns / 1000000000u}, {"nsec", timestamp_ns % 1000000000u}};
}

}  // namespace marops::server::foxglove
