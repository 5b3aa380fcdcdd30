// The foxglove.websocket.v1 session rules (server/src/foxglove_session.hpp) against a hand-driven clock: no sockets,
// no threads, no sleeps. The marops.v1 Session underneath is the real one.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "foxglove_session.hpp"
#include "foxglove_test_support.hpp"

namespace marops::server {
namespace {

using nlohmann::json;
namespace fg = foxglove;
using foxglove_test::FakeClock;
using foxglove_test::variable;

// ---- the session ----

std::shared_ptr<LoadedScenario> scenario(std::uint64_t generation) {
  auto s = std::make_shared<LoadedScenario>();
  s->generation = generation;
  s->info.name = "unit";
  s->info.base_step_s = 0.01;  // 100 Hz
  protocol::VariableInfo u = variable("plant.u", Causality::input);
  u.operator_input = true;
  u.min = -1.0;
  u.max = 1.0;
  protocol::VariableInfo h = variable("plant.wave_height", Causality::input, VariableType::real, "m");
  h.min = 0.0;
  h.max = 30.0;
  h.start = 1.5;
  s->catalogue = protocol::Catalogue(
      std::vector<protocol::VariableInfo>{variable("plant.y", Causality::output, VariableType::real, "m"), u, h});
  s->catalogue.set_environment({{"wave_height_m", "plant.wave_height"}});
  return s;
}

class FoxgloveSessionTest : public ::testing::Test {
 protected:
  FoxgloveSessionTest()
      : session_(config(), clock_, inbox_, [] { return HostStatus{}; }),
        fox_(fg::Config{"marops test", 50.0, "s1"}, session_) {
    inbox_.open(1);
    SessionOutput out;
    session_.set_scenario(scenario(1), out);
    fg::Output fout;
    fox_.set_scenario(scenario(1), fout);
  }
  static SessionConfig config() {
    SessionConfig c;
    c.limits.max_messages_per_s = 10.0;
    c.limits.message_burst = 20.0;
    c.limits.max_clients = 2;
    return c;
  }
  // Opens a Foxglove client; routes what the marops.v1 session says to it back through the translation.
  ClientId open(fg::Output& out) {
    std::string refusal;
    SessionOutput session_out;
    const auto id = fox_.open(std::nullopt, refusal, session_out, out);
    EXPECT_TRUE(id.has_value());
    route(session_out, out);
    return *id;
  }
  void route(const SessionOutput& session_out, fg::Output& out) {
    for (const auto& m : session_out.messages) {
      if (fox_.has(m.to)) fox_.from_session(m.to, m.text, out);
    }
  }
  void send(ClientId id, const json& message, fg::Output& out) {
    SessionOutput session_out;
    fox_.receive(id, message.dump(), false, session_out, out);
    route(session_out, out);
  }
  static std::vector<json> texts(const fg::Output& out) {
    std::vector<json> v;
    for (const auto& m : out.messages) {
      if (!m.binary) v.push_back(json::parse(m.data));
    }
    return v;
  }
  std::uint32_t channel_id(const std::string& topic) const {
    for (const auto& c : fox_.channels()) {
      if (c.advert.topic == topic) return c.advert.id;
    }
    ADD_FAILURE() << "no channel " << topic;
    return 0;
  }
  Frame frame(std::int64_t step) const {
    Frame f;
    f.generation = 1;
    f.step = step;
    f.time = step * 10000000;
    f.values = {0.25 * static_cast<double>(step), 0.0, 1.5};
    return f;
  }

  FakeClock clock_;
  CommandInbox inbox_;
  Session session_;
  fg::FoxgloveSession fox_;
};

TEST_F(FoxgloveSessionTest, ConnectingSendsServerInfoThenEveryChannel) {
  fg::Output out;
  open(out);
  const auto t = texts(out);
  ASSERT_GE(t.size(), 2u);
  EXPECT_EQ(t[0]["op"], "serverInfo");
  EXPECT_EQ(t[0]["capabilities"], json::array({"time", "clientPublish", "services", "parameters"}));
  EXPECT_EQ(t[0]["sessionId"], "s1");
  EXPECT_EQ(t[1]["op"], "advertise");
  std::vector<std::string> topics;
  for (const auto& c : t[1]["channels"]) {
    topics.push_back(c["topic"]);
    EXPECT_EQ(c["encoding"], "json");
    EXPECT_TRUE(json::parse(c["schema"].get<std::string>()).is_object());
  }
  EXPECT_EQ(topics, (std::vector<std::string>{"/marops/plant", "/log"}));  // no vessel here: no /tf
  EXPECT_EQ(session_.clients(), 1u);  // a client of the marops.v1 session too
  ASSERT_GE(t.size(), 3u);
  EXPECT_EQ(t[2]["op"], "advertiseServices");
  EXPECT_EQ(t[2]["services"].size(), 3u);
}

std::string publish_frame(std::uint32_t channel, const json& body) {
  std::string f("\x01", 1);
  fg::append_u32(f, channel);
  return f + body.dump();
}

std::string call_frame(std::uint32_t service, std::uint32_t call, const json& body) {
  std::string f("\x02", 1);
  fg::append_u32(f, service);
  fg::append_u32(f, call);
  fg::append_u32(f, 4);
  return f + "json" + body.dump();
}

TEST_F(FoxgloveSessionTest, PublishedSetpointsTakeTheMaropsPathLeaseAndRangeChecksIncluded) {
  fg::Output out;
  const ClientId id = open(out);
  send(id, {{"op", "advertise"}, {"channels", {{{"id", 5}, {"topic", "/marops/setpoint"}, {"encoding", "json"}, {"schemaName", "x"}}}}}, out);
  const auto binary = [&](const std::string& frame) {
    SessionOutput session_out;
    fox_.receive(id, frame, true, session_out, out);
    route(session_out, out);
  };
  const auto drain = [&] {
    std::vector<Command> commands;
    inbox_.drain(commands);
    return commands;
  };
  out.messages.clear();
  binary(publish_frame(5, {{"values", {{"plant.u", 0.5}}}}));  // no lease yet
  auto t = texts(out);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_NE(t[0]["message"].get<std::string>().find("not_controller"), std::string::npos);
  EXPECT_TRUE(drain().empty());

  out.messages.clear();
  binary(call_frame(1, 77, json::object()));  // /marops/control_acquire
  ASSERT_EQ(out.messages.size(), 1u);
  const std::string& response = out.messages[0].data;
  ASSERT_TRUE(out.messages[0].binary);
  EXPECT_EQ(response[0], '\x03');
  EXPECT_EQ(fg::read_u32(response, 1), 1u);
  EXPECT_EQ(fg::read_u32(response, 5), 77u);
  EXPECT_EQ(fg::read_u32(response, 9), 4u);
  EXPECT_EQ(json::parse(response.substr(17))["you"], true);

  out.messages.clear();
  binary(publish_frame(5, {{"values", {{"plant.u", 0.5}}}}));
  const auto commands = drain();
  ASSERT_EQ(commands.size(), 1u);
  EXPECT_EQ(commands[0].variable, "plant.u");
  EXPECT_EQ(commands[0].real_value, 0.5);
  binary(publish_frame(5, {{"values", {{"plant.u", 3.0}}}}));  // outside [-1, 1]
  t = texts(out);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_NE(t[0]["message"].get<std::string>().find("out_of_range"), std::string::npos);
  EXPECT_TRUE(drain().empty());

  out.messages.clear();
  binary(publish_frame(6, {{"values", {{"plant.u", 0.5}}}}));  // a channel it never advertised
  binary(call_frame(9, 1, json::object()));                      // no such service
  t = texts(out);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0]["op"], "status");
  EXPECT_EQ(t[1]["op"], "serviceCallFailure");
  EXPECT_EQ(t[1]["callId"], 1);

  out.messages.clear();
  binary(call_frame(2, 78, json::object()));  // /marops/control_release: the held set-point goes to zero
  ASSERT_EQ(out.messages.size(), 1u);
  EXPECT_EQ(json::parse(out.messages[0].data.substr(17))["you"], false);
  const auto released = drain();
  ASSERT_EQ(released.size(), 1u);
  EXPECT_EQ(released[0].real_value, 0.0);
}

TEST_F(FoxgloveSessionTest, SimServiceNeedsTheLeaseAndBecomesASimRequest) {
  fg::Output out;
  const ClientId id = open(out);
  out.messages.clear();
  SessionOutput session_out;
  fox_.receive(id, call_frame(3, 4, {{"command", "pause"}}), true, session_out, out);
  ASSERT_EQ(session_out.messages.size(), 1u);  // not_controller, for call 4
  route(session_out, out);
  ASSERT_EQ(texts(out).size(), 1u);
  EXPECT_EQ(texts(out)[0]["op"], "serviceCallFailure");
  EXPECT_EQ(texts(out)[0]["callId"], 4);
  session_out = SessionOutput();
  fox_.receive(id, call_frame(1, 5, json::object()), true, session_out, out);
  session_out = SessionOutput();
  fox_.receive(id, call_frame(3, 6, {{"command", "set_rtf"}, {"rtf", 2.0}}), true, session_out, out);
  ASSERT_EQ(session_out.sim.size(), 1u);
  EXPECT_EQ(session_out.sim[0].command.kind, protocol::SimCommand::Kind::set_rtf);
  EXPECT_EQ(session_out.sim[0].command.rtf, 2.0);
  // The host's answer comes back with the call's id and becomes the response.
  out.messages.clear();
  fox_.from_session(id, protocol::encode_ack(session_out.sim[0].id, "sim"), out);
  ASSERT_EQ(out.messages.size(), 1u);
  EXPECT_EQ(fg::read_u32(out.messages[0].data, 5), 6u);
}

TEST_F(FoxgloveSessionTest, SubscribedChannelsArriveAsMessageDataAtThePublicationRate) {
  fg::Output out;
  const ClientId id = open(out);
  out.messages.clear();
  send(id, {{"op", "subscribe"}, {"subscriptions", {{{"id", 7}, {"channelId", channel_id("/marops/plant")}}}}}, out);
  EXPECT_TRUE(out.messages.empty());
  fox_.frame(frame(1), out);  // 100 Hz steps, 50 Hz publication: odd steps are skipped
  EXPECT_TRUE(out.messages.empty());
  fox_.frame(frame(2), out);
  ASSERT_EQ(out.messages.size(), 2u);
  EXPECT_EQ(out.messages[0].data, fg::time_frame(20000000));
  const std::string& data = out.messages[1].data;
  ASSERT_TRUE(out.messages[1].binary);
  EXPECT_EQ(data[0], '\x01');
  EXPECT_EQ(fg::read_u32(data, 1), 7u);
  EXPECT_EQ(fg::read_u64(data, 5), 20000000u);
  EXPECT_EQ(json::parse(data.substr(13))["y"], 0.5);
  out.messages.clear();
  send(id, {{"op", "unsubscribe"}, {"subscriptionIds", {7}}}, out);
  fox_.frame(frame(4), out);
  ASSERT_EQ(out.messages.size(), 1u);  // the time frame alone
}

TEST_F(FoxgloveSessionTest, BadSubscriptionsAreRefusedWithAStatus) {
  fg::Output out;
  const ClientId id = open(out);
  const auto plant = channel_id("/marops/plant");
  out.messages.clear();
  send(id, {{"op", "subscribe"}, {"subscriptions", {{{"id", 1}, {"channelId", plant}}}}}, out);
  send(id, {{"op", "subscribe"}, {"subscriptions", {{{"id", 1}, {"channelId", channel_id("/log")}}}}}, out);  // id reused
  send(id, {{"op", "subscribe"}, {"subscriptions", {{{"id", 2}, {"channelId", plant}}}}}, out);  // channel twice
  send(id, {{"op", "subscribe"}, {"subscriptions", {{{"id", 3}, {"channelId", 999}}}}}, out);
  send(id, {{"op", "subscribe"}, {"subscriptions", {{{"id", -1}, {"channelId", plant}}}}}, out);
  send(id, {{"op", "subscribeParameterUpdates"}, {"parameterNames", json::array()}}, out);  // not offered
  const auto t = texts(out);
  ASSERT_EQ(t.size(), 5u);
  for (const auto& m : t) EXPECT_EQ(m["op"], "status");
  EXPECT_EQ(t[0]["level"], 2);
  EXPECT_NE(t[0]["message"].get<std::string>().find("in use"), std::string::npos);
  EXPECT_NE(t[1]["message"].get<std::string>().find("subscribed already"), std::string::npos);
  EXPECT_EQ(t[2]["level"], 1);
  EXPECT_NE(t[4]["message"].get<std::string>().find("subscribeParameterUpdates"), std::string::npos);
  EXPECT_NE(t[4]["message"].get<std::string>().find("parameters"), std::string::npos);
  SessionOutput session_out;
  fox_.receive(id, "not json", false, session_out, out);
  fox_.receive(id, std::string("\x07", 1), true, session_out, out);
  EXPECT_EQ(texts(out).size(), 7u);
}

TEST_F(FoxgloveSessionTest, AlarmsBecomeLogMessagesAndErrorsStatus) {
  fg::Output out;
  const ClientId id = open(out);
  send(id, {{"op", "subscribe"}, {"subscriptions", {{{"id", 4}, {"channelId", channel_id("/log")}}}}}, out);
  out.messages.clear();
  SessionOutput session_out;
  session_.alarm(protocol::AlarmInfo{"roll_limit", true, 12.5, 0.1, 0.087, "roll beyond limit"}, session_out);
  route(session_out, out);
  ASSERT_EQ(out.messages.size(), 1u);
  const std::string& data = out.messages[0].data;
  EXPECT_EQ(fg::read_u32(data, 1), 4u);
  EXPECT_EQ(fg::read_u64(data, 5), 12500000000u);
  const json log = json::parse(data.substr(13));
  EXPECT_EQ(log["level"], 3);
  EXPECT_EQ(log["name"], "alarm/roll_limit");
  EXPECT_EQ(log["timestamp"], (json{{"sec", 12}, {"nsec", 500000000}}));
}

TEST_F(FoxgloveSessionTest, SharesTheClientLimitAndTheRateLimitWithMaropsV1) {
  fg::Output out;
  const ClientId id = open(out);
  open(out);
  std::string refusal;
  SessionOutput session_out;
  EXPECT_FALSE(fox_.open(std::nullopt, refusal, session_out, out).has_value());  // max_clients = 2
  EXPECT_EQ(json::parse(refusal)["op"], "status");
  out.messages.clear();
  // The burst of 20 (the hello took one), then the rate limit's error, translated to a status.
  for (int k = 0; k < 25; ++k) send(id, {{"op", "unsubscribe"}, {"subscriptionIds", json::array()}}, out);
  const auto t = texts(out);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0]["level"], 2);
  EXPECT_NE(t[0]["message"].get<std::string>().find("rate_limited"), std::string::npos);
}

TEST_F(FoxgloveSessionTest, ANewScenarioReadvertisesWithFreshIdsAndEndsSubscriptions) {
  fg::Output out;
  const ClientId id = open(out);
  const auto old_plant = channel_id("/marops/plant");
  send(id, {{"op", "subscribe"}, {"subscriptions", {{{"id", 1}, {"channelId", old_plant}}}}}, out);
  out.messages.clear();
  fox_.set_scenario(scenario(2), out);
  const auto t = texts(out);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0]["op"], "unadvertise");
  EXPECT_EQ(t[1]["op"], "advertise");
  EXPECT_NE(channel_id("/marops/plant"), old_plant);
  out.messages.clear();
  Frame f = frame(2);
  f.generation = 2;
  fox_.frame(f, out);
  EXPECT_EQ(out.messages.size(), 1u);  // time only
}

// ---- parameters ----

TEST_F(FoxgloveSessionTest, GetParametersAnswersTheOperatorInputsAndEnvironmentFieldsWithTheRequestId) {
  fg::Output out;
  const ClientId id = open(out);
  out.messages.clear();
  send(id, {{"op", "getParameters"}, {"parameterNames", json::array()}, {"id", "r1"}}, out);
  auto t = texts(out);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0]["op"], "parameterValues");
  EXPECT_EQ(t[0]["id"], "r1");
  // The catalogue's operator input by its variable, the environment field by its name, at their start values.
  EXPECT_EQ(t[0]["parameters"], (json{{{"name", "plant.u"}, {"value", 0.0}, {"type", "float64"}},
                                      {{"name", "wave_height_m"}, {"value", 1.5}, {"type", "float64"}}}));
  // The values of the last published step; unknown names get a warning; no id, no id in the answer.
  Frame f = frame(3);
  f.values = {0.0, -0.25, 4.0};
  fox_.frame(f, out);
  out.messages.clear();
  send(id, {{"op", "getParameters"}, {"parameterNames", {"wave_height_m", "plant.nope"}}}, out);
  t = texts(out);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0]["op"], "status");
  EXPECT_NE(t[0]["message"].get<std::string>().find("plant.nope"), std::string::npos);
  EXPECT_EQ(t[1]["parameters"], (json{{{"name", "wave_height_m"}, {"value", 4.0}, {"type", "float64"}}}));
  EXPECT_FALSE(t[1].contains("id"));
  out.messages.clear();
  send(id, {{"op", "getParameters"}, {"parameterNames", {"plant.y"}}, {"id", "r2"}}, out);  // an output: none
  t = texts(out);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[1]["parameters"], json::array());
  EXPECT_EQ(t[1]["id"], "r2");
}

TEST_F(FoxgloveSessionTest, SetParametersTakesTheMaropsPathLeaseRangeChecksAndDeadman) {
  fg::Output out;
  const ClientId id = open(out);
  const auto drain = [&] {
    std::vector<Command> commands;
    inbox_.drain(commands);
    return commands;
  };
  const auto message_of = [](const json& m) { return m["message"].get<std::string>(); };
  out.messages.clear();
  const json both{{"op", "setParameters"},
                  {"parameters", {{{"name", "plant.u"}, {"value", 0.5}}, {{"name", "wave_height_m"}, {"value", 2.0}}}},
                  {"id", "s1"}};
  send(id, both, out);  // no lease: both parts refused, the answer holds the values in force
  auto t = texts(out);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_NE(message_of(t[0]).find("not_controller"), std::string::npos);
  EXPECT_NE(message_of(t[1]).find("not_controller"), std::string::npos);
  EXPECT_EQ(t[2]["op"], "parameterValues");
  EXPECT_EQ(t[2]["id"], "s1");
  EXPECT_EQ(t[2]["parameters"][0]["value"], 0.0);
  EXPECT_TRUE(drain().empty());

  SessionOutput session_out;
  fox_.receive(id, call_frame(1, 1, json::object()), true, session_out, out);  // /marops/control_acquire
  route(session_out, out);
  out.messages.clear();
  send(id, both, out);
  t = texts(out);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0]["parameters"], (json{{{"name", "plant.u"}, {"value", 0.5}, {"type", "float64"}},
                                      {{"name", "wave_height_m"}, {"value", 2.0}, {"type", "float64"}}}));
  auto commands = drain();
  ASSERT_EQ(commands.size(), 2u);
  EXPECT_EQ(commands[0].variable, "plant.u");
  EXPECT_EQ(commands[0].real_value, 0.5);
  EXPECT_EQ(commands[1].variable, "plant.wave_height");
  EXPECT_EQ(commands[1].real_value, 2.0);

  // Out of range: a status naming the parameter, the value and the range; nothing applied; the connection stays.
  out.messages.clear();
  send(id, {{"op", "setParameters"}, {"parameters", {{{"name", "plant.u"}, {"value", 3.0}}}}}, out);
  send(id, {{"op", "setParameters"}, {"parameters", {{{"name", "wave_height_m"}, {"value", 31}}}}}, out);
  send(id, {{"op", "setParameters"}, {"parameters", {{{"name", "plant.u"}}, {{"name", "plant.y"}, {"value", 1}}}}}, out);
  t = texts(out);
  ASSERT_EQ(t.size(), 4u);
  for (const auto& m : t) EXPECT_EQ(m["level"], 2);
  EXPECT_NE(message_of(t[0]).find("setParameters: out_of_range: plant.u = 3 is outside its range [-1, 1]"), std::string::npos)
      << message_of(t[0]);
  EXPECT_NE(message_of(t[1]).find("'wave_height_m' = 31 is outside the range [0, 30] m"), std::string::npos) << message_of(t[1]);
  EXPECT_NE(message_of(t[2]).find("plant.u cannot be unset"), std::string::npos) << message_of(t[2]);
  EXPECT_NE(message_of(t[3]).find("not_operator_input"), std::string::npos) << message_of(t[3]);
  EXPECT_TRUE(drain().empty());
  EXPECT_TRUE(fox_.has(id));

  // A set-point set as a parameter is a set-point: not refreshed, the dead-man sets it back to zero.
  clock_.advance(std::chrono::seconds(1));
  session_out = SessionOutput();
  session_.tick(session_out);
  commands = drain();
  ASSERT_EQ(commands.size(), 1u);
  EXPECT_EQ(commands[0].variable, "plant.u");
  EXPECT_EQ(commands[0].real_value, 0.0);
}

// ---- the publication rate ----

TEST(FoxglovePublicationRate, ALowerRatePublishesFewerStepsOfTheSameSimulatedSecond) {
  FakeClock clock;
  CommandInbox inbox;
  inbox.open(1);
  Session session(SessionConfig{}, clock, inbox, [] { return HostStatus{}; });
  SessionOutput session_out;
  session.set_scenario(scenario(1), session_out);
  const auto published = [&](double rate_hz) {
    fg::FoxgloveSession fox(fg::Config{"marops test", rate_hz, "s"}, session);
    fg::Output out;
    fox.set_scenario(scenario(1), out);
    std::string refusal;
    const auto id = fox.open(std::nullopt, refusal, session_out, out);
    EXPECT_TRUE(id.has_value());
    out.messages.clear();
    for (std::int64_t step = 1; step <= 100; ++step) {  // one simulated second at 100 Hz
      Frame f;
      f.generation = 1;
      f.step = step;
      f.time = step * 10000000;
      f.values = {0.0, 0.0, 0.0};
      fox.frame(f, out);
    }
    fox.close(*id, session_out);
    return out.messages.size();  // time frames (no subscription)
  };
  EXPECT_EQ(published(fg::default_rate_hz), 50u);
  EXPECT_EQ(published(10.0), 10u);
  EXPECT_EQ(published(fg::min_rate_hz), 0u);  // one every 1000 steps
  EXPECT_EQ(published(fg::max_rate_hz), 100u);  // above the step rate: every step
}

}  // namespace
}  // namespace marops::server
