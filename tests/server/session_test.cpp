// The marops.v1 session rules against a hand-driven clock: no sockets, no threads, no sleeps. Each test is one rule
// of docs/protocol.md; commands are read back from the inbox the session pushes into.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "fake_clock.hpp"
#include "session.hpp"

namespace marops::server {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;

protocol::VariableInfo variable(const std::string& name, bool operator_input, value_ref reference) {
  protocol::VariableInfo v;
  v.name = name;
  v.causality = operator_input ? Causality::input : Causality::output;
  v.operator_input = operator_input;
  v.min = -1.0;
  v.max = 1.0;
  v.handle = VariableHandle{0, VariableType::real, reference, v.causality};
  return v;
}

std::shared_ptr<LoadedScenario> scenario(std::uint64_t generation) {
  auto s = std::make_shared<LoadedScenario>();
  s->generation = generation;
  s->info.name = "unit";
  s->info.base_step_s = 0.01;  // 100 Hz
  s->catalogue = protocol::Catalogue({variable("plant.u", true, 0), variable("plant.v", true, 1), variable("plant.y", false, 2)});
  return s;
}

class SessionTest : public ::testing::Test {
 protected:
  SessionTest() : session_(config(), clock_, inbox_, [] { return HostStatus{}; }) {
    inbox_.open(1);
    SessionOutput out;
    session_.set_scenario(scenario(1), out);
  }
  static SessionConfig config() {
    SessionConfig c;
    c.server_name = "marops test";
    c.limits.max_messages_per_s = 10.0;
    c.limits.message_burst = 20.0;
    c.limits.deadman_timeout_s = 0.5;
    c.limits.max_clients = 2;
    return c;
  }
  ClientId open() {
    std::string refusal;
    const auto id = session_.open(refusal);
    EXPECT_TRUE(id.has_value()) << refusal;
    return id.value_or(0);
  }
  // Sends one message; returns the replies to that client (parsed), all other output in last_.
  std::vector<json> send(ClientId id, const json& message) {
    last_ = SessionOutput{};
    session_.receive(id, message.dump(), false, last_);
    std::vector<json> replies;
    for (const auto& m : last_.messages) {
      if (m.to == id) replies.push_back(json::parse(m.text));
    }
    return replies;
  }
  json only(ClientId id, const json& message) {
    const auto r = send(id, message);
    EXPECT_EQ(r.size(), 1u) << message.dump();
    return r.empty() ? json() : r.front();
  }
  ClientId greeted(const std::string& name) {
    const ClientId id = open();
    EXPECT_EQ(only(id, json{{"type", "hello"}, {"protocol", "marops.v1"}, {"client", name}})["type"], "welcome");
    return id;
  }
  std::vector<Command> drain() {
    std::vector<Command> out;
    inbox_.drain(out);
    return out;
  }
  json setpoint(double u) { return json{{"type", "setpoint"}, {"id", "s"}, {"values", {{"plant.u", u}}}}; }
  const json acquire{{"type", "control_acquire"}, {"id", "a"}};

  FakeClock clock_;
  CommandInbox inbox_;
  Session session_;
  SessionOutput last_;
};

TEST_F(SessionTest, HelloIsRequiredFirst) {
  const ClientId c = open();
  const json e = only(c, json{{"type", "ping"}, {"id", 1}});
  EXPECT_EQ(e["type"], "error");
  EXPECT_EQ(e["code"], "hello_required");
  const json w = only(c, json{{"type", "hello"}, {"protocol", "marops.v1"}, {"client", "x"}});
  EXPECT_EQ(w["type"], "welcome");
  EXPECT_EQ(w["session"], "c1");
  EXPECT_EQ(only(c, json{{"type", "ping"}, {"id", 2}})["type"], "pong");
}

TEST_F(SessionTest, SubscriptionRateIsADecimationOfTheStepRate) {
  const ClientId c = greeted("x");
  const json s = only(c, json{{"type", "subscribe"}, {"id", "s"}, {"variables", {"plant.*"}}, {"rate_hz", 10.0}});
  EXPECT_EQ(s["decimation"], 10);
  EXPECT_DOUBLE_EQ(s["rate_hz"].get<double>(), 10.0);
  EXPECT_EQ(s["variables"].size(), 3u);
  EXPECT_NE(session_.due(c, 1, 20), nullptr);
  EXPECT_EQ(session_.due(c, 1, 25), nullptr);   // not a multiple of the decimation
  EXPECT_EQ(session_.due(c, 2, 20), nullptr);   // a frame of another scenario
  const json fast = only(c, json{{"type", "subscribe"}, {"id", "f"}, {"variables", {"plant.y"}}, {"rate_hz", 1000.0}});
  EXPECT_EQ(fast["decimation"], 1);  // at most the step rate
  EXPECT_EQ(only(c, json{{"type", "unsubscribe"}, {"id", "u"}})["type"], "ack");
  EXPECT_EQ(session_.due(c, 1, 20), nullptr);
}

TEST_F(SessionTest, LeaseIsHeldByOneClientAndTakenAfterRelease) {
  const ClientId a = greeted("a"), b = greeted("b");
  EXPECT_EQ(only(b, setpoint(0.1))["code"], "not_controller");
  const auto got = send(a, acquire);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0]["you"], true);
  ASSERT_EQ(last_.messages.size(), 2u);  // the other client is told who holds it
  EXPECT_EQ(json::parse(last_.messages[1].text)["holder"], "c1");
  const json refused = only(b, acquire);
  EXPECT_EQ(refused["code"], "lease_held");
  EXPECT_NE(refused["message"].get<std::string>().find("c1 (a)"), std::string::npos);
  EXPECT_EQ(only(a, acquire)["you"], true);  // acquiring again is harmless
  EXPECT_EQ(only(a, json{{"type", "control_release"}, {"id", "r"}})["holder"], nullptr);
  EXPECT_EQ(only(b, acquire)["you"], true);  // taken by the other client
  EXPECT_EQ(only(a, json{{"type", "control_release"}})["code"], "not_controller");
}

TEST_F(SessionTest, SetpointBecomesOneCommandPerValue) {
  const ClientId a = greeted("a");
  only(a, acquire);
  EXPECT_EQ(only(a, setpoint(0.25))["type"], "ack");
  const auto commands = drain();
  ASSERT_EQ(commands.size(), 1u);
  EXPECT_EQ(commands[0].variable, "plant.u");
  EXPECT_EQ(commands[0].target.reference, 0u);
  EXPECT_EQ(commands[0].real_value, 0.25);
  EXPECT_EQ(commands[0].source, "c1");
  // All or nothing: one bad value refuses the whole message.
  EXPECT_EQ(only(a, json{{"type", "setpoint"}, {"id", "x"}, {"values", {{"plant.v", 0.5}, {"plant.y", 1.0}}}})["code"],
            "not_operator_input");
  EXPECT_TRUE(drain().empty());
}

TEST_F(SessionTest, ReleaseAndDisconnectZeroTheHeldSetpoints) {
  const ClientId a = greeted("a"), b = greeted("b");
  only(a, acquire);
  EXPECT_TRUE(send(a, json{{"type", "setpoint"}, {"values", {{"plant.u", 0.7}, {"plant.v", -0.2}}}}).empty());  // no id: no ack
  drain();
  only(a, json{{"type", "control_release"}});
  auto zeros = drain();
  ASSERT_EQ(zeros.size(), 2u);
  EXPECT_EQ(zeros[0].real_value, 0.0);
  EXPECT_EQ(zeros[1].real_value, 0.0);
  EXPECT_EQ(zeros[0].source, "c1:release");
  only(b, acquire);
  only(b, setpoint(0.4));
  drain();
  SessionOutput out;
  session_.close(b, out);  // the controller goes away
  zeros = drain();
  ASSERT_EQ(zeros.size(), 1u);
  EXPECT_EQ(zeros[0].source, "c2:release");
  ASSERT_EQ(out.messages.size(), 1u);  // the remaining client learns the lease is free
  EXPECT_EQ(json::parse(out.messages[0].text)["holder"], nullptr);
  EXPECT_EQ(only(a, acquire)["you"], true);
}

TEST_F(SessionTest, DeadmanZeroesAtItsTimeoutNotBefore) {
  const ClientId a = greeted("a");
  only(a, acquire);
  only(a, setpoint(0.5));
  drain();
  SessionOutput out;
  clock_.advance(500ms);  // exactly the timeout: still alive
  session_.tick(out);
  EXPECT_TRUE(drain().empty());
  clock_.advance(400ms);
  only(a, setpoint(0.5));  // refreshed
  drain();
  clock_.advance(500ms);
  session_.tick(out);
  EXPECT_TRUE(drain().empty());
  clock_.advance(1ms);  // past the timeout since the refresh
  session_.tick(out);
  const auto zeros = drain();
  ASSERT_EQ(zeros.size(), 1u);
  EXPECT_EQ(zeros[0].real_value, 0.0);
  EXPECT_EQ(zeros[0].source, "c1:deadman");
  ASSERT_EQ(out.messages.size(), 1u);
  const json alarm = json::parse(out.messages[0].text);
  EXPECT_EQ(alarm["name"], "deadman");
  EXPECT_NE(alarm["message"].get<std::string>().find("plant.u"), std::string::npos);
  clock_.advance(1s);
  session_.tick(out);  // already zero: nothing more
  EXPECT_TRUE(drain().empty());
}

TEST_F(SessionTest, RateLimitDropsBeyondTheBurstAndRefills) {
  const ClientId a = open();
  // The burst (20) passes at one instant; the 21st is dropped with one rate_limited error.
  for (int i = 0; i < 19; ++i) EXPECT_EQ(send(a, json{{"type", "ping"}}).size(), 1u);  // hello_required errors
  only(a, json{{"type", "hello"}, {"protocol", "marops.v1"}, {"client", "a"}});
  EXPECT_EQ(only(a, json{{"type", "ping"}})["code"], "rate_limited");
  EXPECT_TRUE(send(a, json{{"type", "ping"}}).empty());  // dropped silently within the second
  clock_.advance(100ms);  // one token at 10 messages/s
  EXPECT_EQ(only(a, json{{"type", "ping"}})["type"], "pong");
  EXPECT_TRUE(send(a, json{{"type", "ping"}}).empty());
}

TEST_F(SessionTest, SustainedFloodClosesTheConnection) {
  const ClientId a = greeted("a");
  // More than 10 x rate + burst (120) messages within two seconds.
  int sent = 1;  // the hello
  std::vector<json> replies;
  for (; sent < 130 && last_.close.empty(); ++sent) replies = send(a, json{{"type", "ping"}});
  EXPECT_EQ(sent, 121);
  ASSERT_EQ(last_.close.size(), 1u);
  EXPECT_EQ(last_.close[0].client, a);
  EXPECT_EQ(last_.close[0].reason, "message flood");
  // The client is told why before the close.
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0]["code"], "rate_limited");
  EXPECT_NE(replies[0]["message"].get<std::string>().find("closing"), std::string::npos);
  EXPECT_TRUE(send(a, json{{"type", "ping"}}).empty());  // nothing more while the close happens
  EXPECT_TRUE(last_.close.empty());
}

TEST_F(SessionTest, SetpointsCheckedAgainstAnOldScenarioAreRefused) {
  const ClientId a = greeted("a");
  only(a, acquire);
  inbox_.open(2);  // the simulation thread has loaded the next scenario; the session has not heard yet
  EXPECT_EQ(only(a, setpoint(0.3))["code"], "unknown_variable");
  EXPECT_TRUE(drain().empty());
  SessionOutput out;
  session_.set_scenario(scenario(2), out);
  ASSERT_EQ(out.messages.size(), 1u);
  EXPECT_EQ(json::parse(out.messages[0].text)["type"], "scenario");
  EXPECT_EQ(only(a, setpoint(0.3))["type"], "ack");
  EXPECT_EQ(drain().size(), 1u);
}

TEST_F(SessionTest, TooManyClientsAreRefused) {
  open();
  open();
  std::string refusal;
  EXPECT_FALSE(session_.open(refusal).has_value());
  EXPECT_EQ(json::parse(refusal)["code"], "too_many_clients");
}

TEST_F(SessionTest, EnvironmentNeedsABindingInTheScenario) {
  const ClientId a = greeted("a");
  only(a, acquire);
  const json e = only(a, json{{"type", "environment"}, {"id", "e"}, {"wave_height_m", 1.0}});
  EXPECT_EQ(e["code"], "unsupported");
  EXPECT_EQ(e["field"], "wave_height_m");
  auto bound = scenario(1);
  bound->catalogue.set_environment({{"wave_height_m", "plant.v"}});
  SessionOutput out;
  session_.set_scenario(bound, out);
  EXPECT_EQ(only(a, json{{"type", "environment"}, {"id", "e"}, {"wave_height_m", 1.0}})["type"], "ack");
  const auto commands = drain();
  ASSERT_EQ(commands.size(), 1u);
  EXPECT_EQ(commands[0].variable, "plant.v");
  EXPECT_EQ(commands[0].source, "c1:environment");
}


TEST_F(SessionTest, AConnectionWithoutHelloIsClosedAfterTheHelloTimeout) {
  const ClientId quiet = open();
  const ClientId greeter = greeted("g");
  SessionOutput out;
  clock_.advance(5s);  // exactly the timeout: still open
  session_.tick(out);
  EXPECT_TRUE(out.close.empty());
  clock_.advance(1ms);
  session_.tick(out);
  ASSERT_EQ(out.close.size(), 1u);
  EXPECT_EQ(out.close[0].client, quiet);
  EXPECT_EQ(out.close[0].reason, "no hello");
  ASSERT_EQ(out.messages.size(), 1u);
  EXPECT_EQ(out.messages[0].to, quiet);
  EXPECT_EQ(json::parse(out.messages[0].text)["code"], "hello_required");
  SessionOutput again;
  session_.tick(again);  // asked once only
  EXPECT_TRUE(again.close.empty());
  (void)greeter;
}

TEST_F(SessionTest, TheLeaseLapsesAfterItsHoldersSilence) {
  const ClientId a = greeted("a");
  const ClientId b = greeted("b");
  only(a, acquire);
  only(a, setpoint(0.5));
  drain();
  SessionOutput out;
  // b keeps talking; a says nothing for the lease timeout (10 s): still its lease.
  for (int k = 0; k < 10; ++k) {
    clock_.advance(1s);
    only(b, json{{"type", "ping"}});
    session_.tick(out);
  }
  drain();  // the dead-man's zero
  EXPECT_EQ(only(b, acquire)["code"], "lease_held");
  clock_.advance(1ms);
  out = SessionOutput{};
  session_.tick(out);
  bool told_a = false, told_b = false;
  for (const auto& m : out.messages) {
    const json j = json::parse(m.text);
    if (m.to == a && j["type"] == "error") {
      EXPECT_EQ(j["code"], "not_controller");
      told_a = true;
    }
    if (m.to == b && j["type"] == "control") {
      EXPECT_TRUE(j["holder"].is_null());
      told_b = true;
    }
  }
  EXPECT_TRUE(told_a);
  EXPECT_TRUE(told_b);
  const auto zeros = drain();
  ASSERT_EQ(zeros.size(), 1u);
  EXPECT_EQ(zeros[0].real_value, 0.0);
  EXPECT_EQ(only(b, acquire)["type"], "control");
}

TEST_F(SessionTest, ForcedTakeoverNeedsTheServersToken) {
  const ClientId a = greeted("a");
  const ClientId b = greeted("b");
  only(a, acquire);
  const json forced{{"type", "control_acquire"}, {"id", "f"}, {"force", true}};
  const json e = only(b, forced);
  EXPECT_EQ(e["code"], "unauthorized");  // no token on this server: no forced takeover
  EXPECT_EQ(e["field"], "force");
  EXPECT_EQ(only(a, setpoint(0.5))["type"], "ack");  // a still holds it

  SessionConfig config = SessionTest::config();
  config.token = "secret";
  CommandInbox inbox;
  inbox.open(1);
  Session guarded(config, clock_, inbox, [] { return HostStatus{}; });
  SessionOutput out;
  guarded.set_scenario(scenario(1), out);
  std::string refusal;
  const ClientId x = *guarded.open(refusal), y = *guarded.open(refusal);
  const auto say = [&](ClientId id, json m) {
    SessionOutput o;
    guarded.receive(id, m.dump(), false, o);
    for (const auto& r : o.messages) {
      if (r.to == id) return json::parse(r.text);
    }
    return json();
  };
  say(x, json{{"type", "hello"}, {"protocol", "marops.v1"}, {"token", "secret"}});
  say(y, json{{"type", "hello"}, {"protocol", "marops.v1"}});
  ASSERT_EQ(say(x, json{{"type", "control_acquire"}})["type"], "control");
  say(x, json{{"type", "setpoint"}, {"values", {{"plant.u", 0.5}}}});
  std::vector<Command> held;
  inbox.drain(held);
  EXPECT_EQ(say(y, json{{"type", "control_acquire"}, {"force", true}, {"token", "wrong"}})["code"], "unauthorized");
  EXPECT_EQ(say(y, json{{"type", "control_acquire"}, {"token", "secret"}})["code"], "lease_held");
  const json taken = say(y, json{{"type", "control_acquire"}, {"force", true}, {"token", "secret"}});
  EXPECT_EQ(taken["type"], "control");
  EXPECT_EQ(taken["you"], true);
  std::vector<Command> zeros;
  inbox.drain(zeros);
  ASSERT_EQ(zeros.size(), 1u);  // the old holder's set-point went to zero
  EXPECT_EQ(zeros[0].real_value, 0.0);
  EXPECT_EQ(say(x, json{{"type", "setpoint"}, {"values", {{"plant.u", 0.5}}}})["code"], "not_controller");
}

TEST_F(SessionTest, SubscriptionRatesAreValidated) {
  const ClientId a = greeted("a");
  const json slow = only(a, json{{"type", "subscribe"}, {"variables", {"plant.y"}}, {"rate_hz", 1e-10}});
  EXPECT_EQ(slow["code"], "out_of_range");
  EXPECT_EQ(slow["field"], "rate_hz");
  const json slowest = only(a, json{{"type", "subscribe"}, {"variables", {"plant.y"}}, {"rate_hz", 0.01}});
  EXPECT_EQ(slowest["decimation"], 10000);  // 100 Hz / 0.01 Hz
  const json fast = only(a, json{{"type", "subscribe"}, {"variables", {"plant.y"}}, {"rate_hz", 1e300}});
  EXPECT_EQ(fast["decimation"], 1);
  EXPECT_EQ(only(a, json{{"type", "subscribe"}, {"variables", {"plant.y"}}, {"rate_hz", 0}})["code"], "out_of_range");
}

TEST_F(SessionTest, TypeThatIsNotAStringIsABadMessage) {
  const ClientId a = greeted("a");
  EXPECT_EQ(only(a, json{{"type", 42}})["code"], "bad_message");
}

TEST_F(SessionTest, ActiveAlarmsAreKeptListedInWelcomeAndCleared) {
  const ClientId a = greeted("a");
  SessionOutput out;
  session_.alarm(protocol::AlarmInfo{"roll_limit", true, 1.0, 0.2, 0.15, "rolling"}, out);
  ASSERT_EQ(out.messages.size(), 1u);
  EXPECT_EQ(out.messages[0].to, a);
  const ClientId late = open();
  const json welcome = only(late, json{{"type", "hello"}, {"protocol", "marops.v1"}});
  ASSERT_EQ(welcome["alarms"].size(), 1u);
  EXPECT_EQ(welcome["alarms"][0]["name"], "roll_limit");
  EXPECT_EQ(welcome["alarms"][0]["active"], true);
  out = SessionOutput{};
  session_.alarm(protocol::AlarmInfo{"roll_limit", false, 3.0, 0.1, 0.15, "rolling"}, out);
  EXPECT_EQ(out.messages.size(), 2u);  // both clients
  EXPECT_TRUE(session_.active_alarms().empty());
  // The dead-man's own alarm: raised when a set-point falls back, cleared when set-points come again.
  only(a, acquire);
  only(a, setpoint(0.5));
  clock_.advance(600ms);
  out = SessionOutput{};
  session_.tick(out);
  ASSERT_EQ(session_.active_alarms().size(), 1u);
  EXPECT_EQ(session_.active_alarms()[0].name, "deadman");
  const auto replies = send(a, setpoint(0.5));
  bool cleared = false;
  for (const auto& m : last_.messages) {
    const json j = json::parse(m.text);
    if (m.to == late && j["type"] == "alarm" && j["name"] == "deadman") cleared = j["active"] == false;
  }
  EXPECT_TRUE(cleared);
  EXPECT_TRUE(session_.active_alarms().empty());
  (void)replies;
}

}  // namespace

}  // namespace marops::server
