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
  s->catalogue = protocol::Catalogue(std::vector<protocol::VariableInfo>{variable("plant.y", Causality::output, VariableType::real, "m"), u});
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
    f.values = {0.25 * static_cast<double>(step), 0.0};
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
  EXPECT_EQ(t[0]["capabilities"], json::array({"time", "clientPublish", "services"}));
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
  send(id, {{"op", "getParameters"}, {"parameterNames", json::array()}}, out);
  const auto t = texts(out);
  ASSERT_EQ(t.size(), 5u);
  for (const auto& m : t) EXPECT_EQ(m["op"], "status");
  EXPECT_EQ(t[0]["level"], 2);
  EXPECT_NE(t[0]["message"].get<std::string>().find("in use"), std::string::npos);
  EXPECT_NE(t[1]["message"].get<std::string>().find("subscribed already"), std::string::npos);
  EXPECT_EQ(t[2]["level"], 1);
  EXPECT_NE(t[4]["message"].get<std::string>().find("getParameters"), std::string::npos);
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

}  // namespace
}  // namespace marops::server
