// Decoding of client messages: every message type, and every error code the decoder can raise, with the field it names.
#include <gtest/gtest.h>

#include <cmath>

#include "marops/protocol/client_messages.hpp"

using namespace marops::protocol;

namespace {

// Decodes text expecting a ProtocolError; returns it.
ProtocolError decode_error(const std::string& text) {
  try {
    decode_client_message(text);
  } catch (const ProtocolError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << text;
  return ProtocolError(ErrorCode::internal, "none");
}

}  // namespace

TEST(ClientMessages, HelloWithIdAndToken) {
  const auto d = decode_client_message(R"({"type":"hello","id":7,"protocol":"marops.v1","client":"panel","token":"s3"})");
  EXPECT_EQ(d.id, 7);
  const auto& h = std::get<Hello>(d.message);
  EXPECT_EQ(h.client, "panel");
  ASSERT_TRUE(h.token);
  EXPECT_EQ(*h.token, "s3");
  EXPECT_STREQ(type_name(d.message), "hello");
}

TEST(ClientMessages, HelloWrongProtocolIsRefused) {
  const auto e = decode_error(R"({"type":"hello","id":"a","protocol":"marops.v0"})");
  EXPECT_EQ(e.code(), ErrorCode::unsupported_protocol);
  EXPECT_EQ(e.field(), "protocol");
  EXPECT_EQ(e.id(), "a");  // the id is kept for the reply
}

TEST(ClientMessages, HelloWithoutProtocolIsBadMessage) {
  const auto e = decode_error(R"({"type":"hello"})");
  EXPECT_EQ(e.code(), ErrorCode::bad_message);
  EXPECT_EQ(e.field(), "protocol");
}

TEST(ClientMessages, MalformedJson) {
  EXPECT_EQ(decode_error(R"({"type": "hello",)").code(), ErrorCode::bad_json);
  EXPECT_EQ(decode_error("").code(), ErrorCode::bad_json);
  EXPECT_EQ(decode_error(R"({"type":"setpoint","values":{"a.b":NaN}})").code(), ErrorCode::bad_json);
}

TEST(ClientMessages, NotAnObjectOrNoType) {
  EXPECT_EQ(decode_error("[1,2]").code(), ErrorCode::bad_message);
  EXPECT_EQ(decode_error("42").code(), ErrorCode::bad_message);
  const auto e = decode_error(R"({"id":1})");
  EXPECT_EQ(e.code(), ErrorCode::bad_message);
  EXPECT_EQ(e.field(), "type");
  const auto t = decode_error(R"({"type":5})");  // docs/protocol.md: type missing or not a string
  EXPECT_EQ(t.code(), ErrorCode::bad_message);
  EXPECT_EQ(t.field(), "type");
  EXPECT_EQ(decode_error(R"({"type":"ping","id":[1]})").code(), ErrorCode::wrong_type);
}

TEST(ClientMessages, UnknownType) {
  const auto e = decode_error(R"({"type":"launch_missiles","id":3})");
  EXPECT_EQ(e.code(), ErrorCode::unknown_type);
  EXPECT_EQ(e.id(), 3);
  EXPECT_NE(std::string(e.what()).find("launch_missiles"), std::string::npos);
}

TEST(ClientMessages, Subscribe) {
  const auto d = decode_client_message(R"({"type":"subscribe","variables":["crane.*","vesselModel.wave_height"],"rate_hz":20})");
  const auto& s = std::get<Subscribe>(d.message);
  ASSERT_EQ(s.variables.size(), 2u);
  EXPECT_EQ(s.variables[0], "crane.*");
  EXPECT_DOUBLE_EQ(*s.rate_hz, 20.0);
}

TEST(ClientMessages, SubscribeErrors) {
  EXPECT_EQ(decode_error(R"({"type":"subscribe"})").code(), ErrorCode::bad_message);
  EXPECT_EQ(decode_error(R"({"type":"subscribe","variables":"x.y"})").code(), ErrorCode::wrong_type);
  EXPECT_EQ(decode_error(R"({"type":"subscribe","variables":[]})").code(), ErrorCode::out_of_range);
  const auto e = decode_error(R"({"type":"subscribe","variables":["a.b", 3]})");
  EXPECT_EQ(e.code(), ErrorCode::wrong_type);
  EXPECT_EQ(e.field(), "variables/1");
  EXPECT_EQ(decode_error(R"({"type":"subscribe","variables":["a.b"],"rate_hz":0})").code(), ErrorCode::out_of_range);
  EXPECT_EQ(decode_error(R"({"type":"subscribe","variables":["a.b"],"rate_hz":"fast"})").code(), ErrorCode::wrong_type);
}

TEST(ClientMessages, SetpointNumbersAndBooleans) {
  const auto d = decode_client_message(R"({"type":"setpoint","values":{"crane.craneSetPoint1[1]":0.5,"dp.enable":true}})");
  const auto& s = std::get<Setpoint>(d.message);
  ASSERT_EQ(s.values.size(), 2u);
  // nlohmann orders object keys; both must be there with their values.
  for (const auto& v : s.values) {
    if (v.variable == "dp.enable") {
      EXPECT_TRUE(v.was_boolean);
      EXPECT_EQ(v.value, 1.0);
    } else {
      EXPECT_EQ(v.variable, "crane.craneSetPoint1[1]");
      EXPECT_EQ(v.value, 0.5);
    }
  }
}

TEST(ClientMessages, SetpointErrorsNameTheVariable) {
  auto e = decode_error(R"({"type":"setpoint","values":{"crane.x":"fast"}})");
  EXPECT_EQ(e.code(), ErrorCode::wrong_type);
  EXPECT_EQ(e.field(), "values/crane.x");
  EXPECT_NE(std::string(e.what()).find("crane.x"), std::string::npos);
  e = decode_error(R"({"type":"setpoint","values":{"crane.x":1e999}})");
  EXPECT_TRUE(e.code() == ErrorCode::not_finite || e.code() == ErrorCode::bad_json) << to_string(e.code());
  EXPECT_EQ(decode_error(R"({"type":"setpoint","values":{}})").code(), ErrorCode::out_of_range);
  EXPECT_EQ(decode_error(R"({"type":"setpoint","values":[1]})").code(), ErrorCode::wrong_type);
  EXPECT_EQ(decode_error(R"({"type":"setpoint"})").code(), ErrorCode::bad_message);
  EXPECT_EQ(decode_error(R"({"type":"setpoint","values":{"a.b":null}})").code(), ErrorCode::wrong_type);
}

TEST(ClientMessages, EnvironmentConvertsDegreesAtTheEdge) {
  const auto d = decode_client_message(
      R"({"type":"environment","wave_height_m":2.5,"peak_period_s":9,"wave_direction_deg":-90,"wind_direction_rad":7.0})");
  const auto& e = std::get<Environment>(d.message);
  EXPECT_DOUBLE_EQ(*e.wave_height_m, 2.5);
  EXPECT_DOUBLE_EQ(*e.peak_period_s, 9.0);
  // -90 deg coming from = 270 deg = 3 pi / 2 rad after wrapping to [0, 2 pi).
  EXPECT_NEAR(*e.wave_direction_rad, 1.5 * M_PI, 1e-12);
  EXPECT_NEAR(*e.wind_direction_rad, 7.0 - 2 * M_PI, 1e-12);
  EXPECT_FALSE(e.current_speed_m_per_s);
}

TEST(ClientMessages, EnvironmentSetsTheSecondWaveSystem) {
  const auto d = decode_client_message(
      R"({"type":"environment","wave2_height_m":0.4,"wave2_peak_period_s":6,"wave2_direction_deg":80})");
  const auto& e = std::get<Environment>(d.message);
  EXPECT_DOUBLE_EQ(*e.wave2_height_m, 0.4);
  EXPECT_DOUBLE_EQ(*e.wave2_peak_period_s, 6.0);
  EXPECT_NEAR(*e.wave2_direction_rad, 80.0 * M_PI / 180.0, 1e-12);
  EXPECT_FALSE(e.wave_height_m);
  EXPECT_EQ(decode_error(R"({"type":"environment","wave2_height_m":-1})").code(), ErrorCode::out_of_range);
}

TEST(ClientMessages, EnvironmentErrors) {
  EXPECT_EQ(decode_error(R"({"type":"environment","wave_height_m":-1})").code(), ErrorCode::out_of_range);
  EXPECT_EQ(decode_error(R"({"type":"environment","wave_direction_deg":10,"wave_direction_rad":1})").code(), ErrorCode::bad_message);
  const auto e = decode_error(R"({"type":"environment","wave_direction":1})");  // unit missing from the name
  EXPECT_EQ(e.code(), ErrorCode::bad_message);
  EXPECT_EQ(e.field(), "wave_direction");
  EXPECT_EQ(decode_error(R"({"type":"environment"})").code(), ErrorCode::bad_message);
  EXPECT_EQ(decode_error(R"({"type":"environment","wind_speed_m_per_s":"3"})").code(), ErrorCode::wrong_type);
}

TEST(ClientMessages, SimCommands) {
  auto s = std::get<SimCommand>(decode_client_message(R"({"type":"sim","command":"step","steps":10})").message);
  EXPECT_EQ(s.kind, SimCommand::Kind::step);
  EXPECT_EQ(s.steps, 10);
  s = std::get<SimCommand>(decode_client_message(R"({"type":"sim","command":"set_rtf","rtf":0})").message);
  EXPECT_EQ(s.rtf, 0.0);
  s = std::get<SimCommand>(decode_client_message(R"({"type":"sim","command":"load","scenario":"examples/mass_spring_damper"})").message);
  EXPECT_EQ(s.scenario, "examples/mass_spring_damper");
  EXPECT_EQ(std::get<SimCommand>(decode_client_message(R"({"type":"sim","command":"reset"})").message).kind, SimCommand::Kind::reset);
}

TEST(ClientMessages, SimErrors) {
  EXPECT_EQ(decode_error(R"({"type":"sim","command":"explode"})").code(), ErrorCode::bad_message);
  EXPECT_EQ(decode_error(R"({"type":"sim","command":"step","steps":0})").code(), ErrorCode::out_of_range);
  EXPECT_EQ(decode_error(R"({"type":"sim","command":"step","steps":1.5})").code(), ErrorCode::wrong_type);
  EXPECT_EQ(decode_error(R"({"type":"sim","command":"set_rtf","rtf":-1})").code(), ErrorCode::out_of_range);
  EXPECT_EQ(decode_error(R"({"type":"sim","command":"set_rtf"})").code(), ErrorCode::bad_message);
  for (const char* bad : {"../etc/passwd", "/etc/passwd", "a/../../b", "x%2e%2e", "a\\b", ".hidden"}) {
    nlohmann::json m{{"type", "sim"}, {"command", "load"}, {"scenario", bad}};
    EXPECT_EQ(decode_error(m.dump()).code(), ErrorCode::scenario_not_found) << bad;
  }
}

TEST(ClientMessages, SafeScenarioNames) {
  EXPECT_TRUE(is_safe_scenario_name("gunnerus_crane"));
  EXPECT_TRUE(is_safe_scenario_name("examples/mass_spring_damper.json"));
  EXPECT_FALSE(is_safe_scenario_name(""));
  EXPECT_FALSE(is_safe_scenario_name("a//b"));
  EXPECT_FALSE(is_safe_scenario_name("a/"));
  EXPECT_FALSE(is_safe_scenario_name(std::string(200, 'a')));
}

TEST(ClientMessages, EncodeDecodeRoundTrip) {
  Setpoint sp;
  sp.values.push_back({"crane.craneSetPoint1[1]", 0.25, false});
  const std::string text = encode(sp, 12);
  const auto d = decode_client_message(text);
  EXPECT_EQ(d.id, 12);
  const auto& back = std::get<Setpoint>(d.message);
  ASSERT_EQ(back.values.size(), 1u);
  EXPECT_EQ(back.values[0].value, 0.25);

  SimCommand load;
  load.kind = SimCommand::Kind::load;
  load.scenario = "gunnerus_crane";
  EXPECT_EQ(std::get<SimCommand>(decode_client_message(encode(load)).message).scenario, "gunnerus_crane");
  Environment env;
  env.current_speed_m_per_s = 0.5;
  EXPECT_EQ(*std::get<Environment>(decode_client_message(encode(env)).message).current_speed_m_per_s, 0.5);
  for (const ClientMessage& m : {ClientMessage(Hello{}), ClientMessage(Unsubscribe{}), ClientMessage(ControlAcquire{}),
                                 ClientMessage(ControlRelease{}), ClientMessage(StatusRequest{}), ClientMessage(Ping{})}) {
    EXPECT_EQ(decode_client_message(encode(m)).message.index(), m.index()) << type_name(m);
  }
}

// The decoder reads through the config layer's JSON reader, so its messages name the message type (as a file would be
// named), the path, the value and what was expected.
TEST(ClientMessages, ErrorTextsNameTypePathValueAndExpectation) {
  auto e = decode_error(R"({"type":"subscribe","variables":["a.*"],"rate_hz":-1})");
  EXPECT_STREQ(e.what(), "subscribe: /rate_hz: expected a rate > 0, got number -1");
  EXPECT_EQ(e.code(), ErrorCode::out_of_range);
  EXPECT_EQ(e.field(), "rate_hz");
  e = decode_error(R"({"type":"setpoint","values":{"crane.x":"fast"}})");
  EXPECT_STREQ(e.what(), "setpoint: /values/crane.x: expected a number or a boolean for crane.x, got string \"fast\"");
  e = decode_error(R"({"type":"sim","command":"step","steps":0})");
  EXPECT_STREQ(e.what(), "sim: /steps: expected 1 to 100000 steps, got number 0");
  EXPECT_EQ(e.field(), "steps");
  e = decode_error(R"({"type":"hello"})");
  EXPECT_STREQ(e.what(), "hello: /: missing required key \"protocol\"");
  EXPECT_EQ(e.field(), "protocol");
  e = decode_error(R"({"id":4})");
  EXPECT_STREQ(e.what(), "message: /: missing required key \"type\"");
  EXPECT_EQ(e.id(), 4);
}

// A message nested 10^5 deep is refused before any value is built (bad_message naming the path), arrays or objects.
TEST(ClientMessages, DeeplyNestedMessagesAreRefused) {
  const std::size_t deep = 100000;
  const auto e = decode_error(R"({"type":"ping","id":"d","payload":)" + std::string(deep, '[') + std::string(deep, ']') + "}");
  EXPECT_EQ(e.code(), ErrorCode::bad_message);
  EXPECT_EQ(e.field().rfind("payload/0/0/0", 0), 0u) << e.field().substr(0, 100);
  EXPECT_NE(std::string(e.what()).find("nested deeper than 128 levels"), std::string::npos) << e.what();
  std::string objects = R"({"type":"ping","payload":)";
  for (std::size_t i = 0; i < deep; ++i) objects += R"({"a":)";
  objects += "1" + std::string(deep + 1, '}');
  EXPECT_EQ(decode_error(objects).code(), ErrorCode::bad_message);
}
