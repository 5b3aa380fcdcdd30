// Encoding of server messages: every message type decodes back to the documented fields; telemetry numbers round-trip.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "marops/protocol/server_messages.hpp"

using namespace marops::protocol;
using nlohmann::json;

namespace {
Catalogue small_catalogue() {
  VariableInfo a;
  a.name = "crane.craneSetPoint1[1]";
  a.causality = marops::Causality::input;
  a.unit = "rad/s";
  a.min = -1.0;
  a.max = 1.0;
  a.operator_input = true;
  VariableInfo b;
  b.name = "vesselModel.cgShipMotion.angularDisplacement.roll";
  b.causality = marops::Causality::output;
  b.unit = "rad";
  return Catalogue({a, b});
}
}  // namespace

TEST(ServerMessages, Welcome) {
  ScenarioInfo s{"gunnerus_crane", "scenarios/gunnerus_crane.json", "d", "run-1", 0.01};
  const json m = decode_server_message(
      encode_welcome(5, "marops 0.1.0", "c1", s, small_catalogue(), Limits{}, std::nullopt, false, SimState::running));
  EXPECT_EQ(m["type"], "welcome");
  EXPECT_EQ(m["id"], 5);
  EXPECT_EQ(m["protocol"], "marops.v1");
  EXPECT_DOUBLE_EQ(m["scenario"]["step_rate_hz"].get<double>(), 100.0);
  ASSERT_EQ(m["variables"].size(), 2u);
  EXPECT_EQ(m["variables"][0]["max"], 1.0);
  EXPECT_EQ(m["variables"][0]["operator_input"], true);
  EXPECT_FALSE(m["variables"][1].contains("min"));
  EXPECT_EQ(m["operator_inputs"], json::array({"crane.craneSetPoint1[1]"}));
  EXPECT_EQ(m["limits"]["max_message_bytes"], 65536);
  EXPECT_TRUE(m["control"]["holder"].is_null());
  EXPECT_EQ(m["state"], "running");
}

TEST(ServerMessages, TelemetryRoundTripsNumbersAndNulls) {
  const double values[] = {0.1, -1.0 / 3.0, 1e-300, std::numeric_limits<double>::quiet_NaN(), 12345678.875};
  std::string text;
  telemetry_prefix(text, 12.34, 1234, values, 5);
  finish_telemetry(text, 7);
  const json m = decode_server_message(text);
  EXPECT_EQ(m["type"], "telemetry");
  EXPECT_EQ(m["t"].get<double>(), 12.34);
  EXPECT_EQ(m["step"], 1234);
  EXPECT_EQ(m["dropped"], 7);
  ASSERT_EQ(m["values"].size(), 5u);
  for (int i : {0, 1, 2, 4}) EXPECT_EQ(m["values"][i].get<double>(), values[i]) << i;  // exact: shortest round-trip form
  EXPECT_TRUE(m["values"][3].is_null());
}

TEST(ServerMessages, TelemetryEmptySelection) {
  std::string text;
  telemetry_prefix(text, 0.0, 0, nullptr, 0);
  finish_telemetry(text, 0);
  EXPECT_EQ(decode_server_message(text)["values"], json::array());
}

TEST(ServerMessages, ErrorCarriesCodeFieldAndId) {
  ProtocolError e(ErrorCode::out_of_range, "crane.x = 3 is above its maximum 1", "values/crane.x");
  e.set_id("req-9");
  const json m = decode_server_message(encode_error(e));
  EXPECT_EQ(m["type"], "error");
  EXPECT_EQ(m["code"], "out_of_range");
  EXPECT_EQ(m["field"], "values/crane.x");
  EXPECT_EQ(m["id"], "req-9");
  const json n = decode_server_message(encode_error(nullptr, ErrorCode::bad_json, "x"));
  EXPECT_FALSE(n.contains("id"));
  EXPECT_FALSE(n.contains("field"));
}

TEST(ServerMessages, EveryErrorCodeHasItsDocumentedName) {
  for (int c = 0; c <= static_cast<int>(ErrorCode::internal); ++c) {
    const auto code = static_cast<ErrorCode>(c);
    EXPECT_EQ(error_code_from_string(to_string(code)), code);
  }
  EXPECT_STREQ(to_string(ErrorCode::not_operator_input), "not_operator_input");
  EXPECT_THROW(error_code_from_string("nope"), std::invalid_argument);
}

TEST(ServerMessages, StatusControlAlarmAckPongScenarioSubscribed) {
  StatusInfo s;
  s.state = SimState::failed;
  s.failure = "crane failed";
  s.controller = "c2";
  s.rtf_total = std::numeric_limits<double>::infinity();
  json m = decode_server_message(encode_status(1, s));
  EXPECT_EQ(m["state"], "failed");
  EXPECT_EQ(m["failure"], "crane failed");
  EXPECT_EQ(m["controller"], "c2");
  EXPECT_EQ(m["rtf"]["total"], 0.0);  // never a non-JSON number
  m = decode_server_message(encode_control(nullptr, std::string("c2"), "console", true));
  EXPECT_EQ(m["holder"], "c2");
  EXPECT_EQ(m["holder_name"], "console");
  EXPECT_EQ(m["you"], true);
  m = decode_server_message(encode_control(nullptr, std::nullopt, "", false));
  EXPECT_TRUE(m["holder"].is_null());
  AlarmInfo a{"roll_limit", true, 3.0, 0.1, 0.0873, "roll 5.7 deg above 5 deg"};
  m = decode_server_message(encode_alarm(a));
  EXPECT_EQ(m["name"], "roll_limit");
  EXPECT_EQ(m["limit"], 0.0873);
  m = decode_server_message(encode_ack(4, "setpoint"));
  EXPECT_EQ(m["of"], "setpoint");
  EXPECT_EQ(m["id"], 4);
  m = decode_server_message(encode_pong("p", json{{"k", 1}}));
  EXPECT_EQ(m["payload"]["k"], 1);
  m = decode_server_message(encode_scenario(ScenarioInfo{"x", "f", "", "r", 0.05}, small_catalogue()));
  EXPECT_EQ(m["scenario"]["step_rate_hz"], 20.0);
  m = decode_server_message(encode_subscribed(2, {"a.b"}, 20.0, 5));
  EXPECT_EQ(m["decimation"], 5);
}

TEST(ServerMessages, ClientSideDecodeRejectsGarbage) {
  EXPECT_THROW(decode_server_message("{"), ProtocolError);
  EXPECT_THROW(decode_server_message("[]"), ProtocolError);
  EXPECT_THROW(decode_server_message(R"({"type":1})"), ProtocolError);
}
