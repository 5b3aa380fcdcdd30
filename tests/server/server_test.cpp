// The marops.v1 session over a real WebSocket: hello, subscribe and telemetry rate, set-points at the next step,
// the control lease, the dead-man, disconnecting mid-command, environment and sim control.
#include "server_fixture.hpp"

using namespace marops::testing;

TEST(Server, HelloReturnsTheCatalogue) {
  TestServer s;
  marops::client::Client c;
  c.connect(s.url());
  EXPECT_EQ(c.selected_subprotocol(), "marops.v1");
  const json w = c.hello("catalogue");
  EXPECT_EQ(w["protocol"], "marops.v1");
  EXPECT_EQ(w["scenario"]["name"], "server_test");
  EXPECT_DOUBLE_EQ(w["scenario"]["step_rate_hz"].get<double>(), 100.0);
  EXPECT_EQ(w["operator_inputs"], json::array({"msd.force", "gen.offset"}));
  bool found_mass = false;
  for (const auto& v : w["variables"]) {
    if (v["name"] == "msd.m") {
      found_mass = true;
      EXPECT_EQ(v["unit"], "kg");
      EXPECT_EQ(v["causality"], "parameter");
      EXPECT_EQ(v["operator_input"], false);
    }
  }
  EXPECT_TRUE(found_mass);
  EXPECT_TRUE(w["control"]["holder"].is_null());
}

TEST(Server, MessagesBeforeHelloAreRefused) {
  TestServer s;
  marops::client::Client c;
  c.connect(s.url());
  const json e = request(c, json{{"type", "status"}}, "early");
  EXPECT_EQ(e["type"], "error");
  EXPECT_EQ(e["code"], "hello_required");
  c.hello();
  EXPECT_EQ(request(c, json{{"type", "status"}}, "later")["type"], "status");
}

TEST(Server, WrongSubprotocolIsRefusedAtTheHandshake) {
  TestServer s;
  marops::client::Client c;
  EXPECT_THROW(c.connect(s.url(), 5s, {"marops.v0"}), std::runtime_error);
  auto ok = connect(s);
  expect_alive(*ok);
}

TEST(Server, TelemetryAdvancesAtTheRequestedRate) {
  TestServer s;
  auto c = connect(s);
  const json sub = request(*c, json{{"type", "subscribe"}, {"variables", {"msd.x", "gen.*"}}, {"rate_hz", 20}}, "sub");
  ASSERT_EQ(sub["type"], "subscribed");
  EXPECT_EQ(sub["decimation"], 5);  // 100 Hz steps / 20 Hz
  EXPECT_DOUBLE_EQ(sub["rate_hz"].get<double>(), 20.0);
  ASSERT_GE(sub["variables"].size(), 2u);
  EXPECT_EQ(sub["variables"][0], "msd.x");
  std::int64_t previous = -1;
  for (int i = 0; i < 12; ++i) {
    const auto f = c->wait_type("telemetry", 5s);
    ASSERT_TRUE(f) << "telemetry frame " << i;
    const auto step = f->message["step"].get<std::int64_t>();
    EXPECT_EQ(step % 5, 0);
    if (previous >= 0) {
      EXPECT_EQ(step, previous + 5) << "no frame skipped, none repeated";
    }
    previous = step;
    EXPECT_NEAR(f->message["t"].get<double>(), 0.01 * static_cast<double>(step), 1e-9);
    EXPECT_EQ(f->message["values"].size(), sub["variables"].size());
    EXPECT_EQ(f->message["dropped"], 0);
  }
}

TEST(Server, SubscribeUnknownVariableNamesIt) {
  TestServer s;
  auto c = connect(s);
  const json e = request(*c, json{{"type", "subscribe"}, {"variables", {"msd.x", "msd.xx*"}}}, "sub");
  EXPECT_EQ(e["code"], "unknown_variable");
  EXPECT_EQ(e["field"], "variables/1");
}

TEST(Server, SetpointTakesEffectAtTheNextStep) {
  TestServer s;
  auto c = connect(s);
  ASSERT_EQ(request(*c, json{{"type", "control_acquire"}}, "acq")["type"], "control");
  ASSERT_EQ(request(*c, json{{"type", "subscribe"}, {"variables", {"msd.force"}}}, "sub")["type"], "subscribed");
  ASSERT_EQ(request(*c, json{{"type", "sim"}, {"command", "pause"}}, "pause")["type"], "ack");
  // After the pause is acknowledged no step runs: the status' step is the one the pause stopped at.
  const std::int64_t paused_step = s.host().status().step;
  ASSERT_EQ(request(*c, json{{"type", "setpoint"}, {"values", {{"msd.force", 3.0}}}}, "sp")["type"], "ack");
  // The frame of the step is published before the step's ack: wait for the frame itself.
  c->send(json{{"type", "sim"}, {"command", "step"}, {"id", "step"}});
  const auto f = c->wait_for([&](const json& m) { return m["type"] == "telemetry" && m["step"] == paused_step + 1; }, 5s);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->message["values"][0], 3.0);
  // The command log has it at that step.
  const auto status = s.host().status();
  EXPECT_EQ(status.step, paused_step + 1);
  EXPECT_EQ(status.state, marops::protocol::SimState::paused);
}

TEST(Server, ControlLeaseIsExclusive) {
  TestServer s;
  auto a = connect(s, "a");
  auto b = connect(s, "b");
  const json granted = request(*a, json{{"type", "control_acquire"}}, "a1");
  ASSERT_EQ(granted["type"], "control");
  EXPECT_EQ(granted["you"], true);
  // b is told who holds it.
  const auto pushed = b->wait_type("control", 5s);
  ASSERT_TRUE(pushed);
  EXPECT_EQ(pushed->message["holder"], granted["holder"]);
  EXPECT_EQ(pushed->message["you"], false);
  EXPECT_EQ(request(*b, json{{"type", "control_acquire"}}, "b1")["code"], "lease_held");
  EXPECT_EQ(request(*b, json{{"type", "setpoint"}, {"values", {{"msd.force", 1.0}}}}, "b2")["code"], "not_controller");
  EXPECT_EQ(request(*b, json{{"type", "sim"}, {"command", "pause"}}, "b3")["code"], "not_controller");
  EXPECT_EQ(request(*b, json{{"type", "control_release"}}, "b4")["code"], "not_controller");
  const json released = request(*a, json{{"type", "control_release"}}, "a2");
  EXPECT_EQ(released["type"], "control");
  EXPECT_TRUE(released["holder"].is_null());
  const json second = request(*b, json{{"type", "control_acquire"}}, "b5");
  EXPECT_EQ(second["type"], "control");
  EXPECT_EQ(second["you"], true);
}

TEST(Server, SetpointValidationNamesTheVariable) {
  TestServer s;
  auto c = connect(s);
  request(*c, json{{"type", "control_acquire"}}, "acq");
  json e = request(*c, json{{"type", "setpoint"}, {"values", {{"msd.x", 1.0}}}}, "1");
  EXPECT_EQ(e["code"], "not_operator_input");
  EXPECT_EQ(e["field"], "values/msd.x");
  e = request(*c, json{{"type", "setpoint"}, {"values", {{"msd.forc", 1.0}}}}, "2");
  EXPECT_EQ(e["code"], "unknown_variable");
  EXPECT_NE(e["message"].get<std::string>().find("msd.force"), std::string::npos);
  e = request(*c, json{{"type", "setpoint"}, {"values", {{"msd.force", "strong"}}}}, "3");
  EXPECT_EQ(e["code"], "wrong_type");
  c->send(std::string(R"({"type":"setpoint","id":"4","values":{"msd.force":1e999}})"));
  e = c->wait_type("error", 5s)->message;  // the JSON parser refuses a number out of double's range
  EXPECT_EQ(e["code"], "bad_json");
  c->send(std::string(R"({"type":"setpoint","id":"5","values":{"msd.force":NaN}})"));
  e = c->wait_type("error", 5s)->message;  // not JSON: no id can be read
  EXPECT_EQ(e["code"], "bad_json");
  e = request(*c, json{{"type", "setpoint"}, {"values", {{"msd.force", true}}}}, "6");
  EXPECT_EQ(e["code"], "wrong_type");
  // One bad value rejects the whole message.
  ASSERT_EQ(request(*c, json{{"type", "subscribe"}, {"variables", {"msd.force"}}}, "sub")["type"], "subscribed");
  e = request(*c, json{{"type", "setpoint"}, {"values", {{"msd.force", 7.0}, {"msd.v", 1.0}}}}, "7");
  EXPECT_EQ(e["code"], "not_operator_input");
  for (int i = 0; i < 20; ++i) {
    const auto f = c->wait_type("telemetry", 5s);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->message["values"][0], 0.0);
  }
  expect_alive(*c);
}

TEST(Server, DeadmanFallsBackToZero) {
  marops::server::ServerOptions options;
  options.limits.deadman_timeout_s = 0.2;
  TestServer s(options);
  auto c = connect(s);
  request(*c, json{{"type", "control_acquire"}}, "acq");
  ASSERT_EQ(request(*c, json{{"type", "subscribe"}, {"variables", {"msd.force"}}}, "sub")["type"], "subscribed");
  c->send(json{{"type", "setpoint"}, {"values", {{"msd.force", 2.0}}}});
  ASSERT_TRUE(c->wait_for([](const json& m) { return m["type"] == "telemetry" && m["values"][0] == 2.0; }, 5s));
  // Not refreshed: the server sets it back to zero and says so.
  const auto alarm = c->wait_for([](const json& m) { return m["type"] == "alarm" && m["name"] == "deadman"; }, 5s);
  ASSERT_TRUE(alarm);
  EXPECT_NE(alarm->message["message"].get<std::string>().find("msd.force"), std::string::npos);
  ASSERT_TRUE(c->wait_for([](const json& m) { return m["type"] == "telemetry" && m["values"][0] == 0.0; }, 5s));
  // And it stays at zero (no other writer).
  for (int i = 0; i < 10; ++i) {
    const auto f = c->wait_type("telemetry", 5s);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->message["values"][0], 0.0);
  }
}

TEST(Server, DisconnectMidCommandReleasesAndZeroes) {
  TestServer s;
  auto observer = connect(s, "observer");
  ASSERT_EQ(request(*observer, json{{"type", "subscribe"}, {"variables", {"msd.force"}}}, "sub")["type"], "subscribed");
  {
    auto driver = connect(s, "driver");
    request(*driver, json{{"type", "control_acquire"}}, "acq");
    driver->send(json{{"type", "setpoint"}, {"values", {{"msd.force", 4.0}}}});
    ASSERT_TRUE(observer->wait_for([](const json& m) { return m["type"] == "telemetry" && m["values"][0] == 4.0; }, 5s));
    driver->send(json{{"type", "setpoint"}, {"values", {{"msd.force", 5.0}}}});
    // destroyed here: the connection goes away right after a command
  }
  ASSERT_TRUE(observer->wait_for([](const json& m) { return m["type"] == "telemetry" && m["values"][0] == 0.0; }, 5s));
  const json granted = request(*observer, json{{"type", "control_acquire"}}, "acq2");
  EXPECT_EQ(granted["type"], "control");
  EXPECT_EQ(granted["you"], true);
}

TEST(Server, EnvironmentUnsupportedWithoutAVessel) {
  TestServer s;
  auto c = connect(s);
  EXPECT_EQ(request(*c, json{{"type", "environment"}, {"wave_height_m", 2.0}}, "e0")["code"], "not_controller");
  request(*c, json{{"type", "control_acquire"}}, "acq");
  const json e = request(*c, json{{"type", "environment"}, {"wave_height_m", 2.0}}, "e1");
  EXPECT_EQ(e["code"], "unsupported");
  EXPECT_EQ(e["field"], "wave_height_m");
  EXPECT_EQ(request(*c, json{{"type", "environment"}, {"wave_direction", 2.0}}, "e2")["code"], "bad_message");
}

TEST(Server, SimControlPauseResumeRtfResetLoad) {
  TestServer s;
  auto c = connect(s);
  request(*c, json{{"type", "control_acquire"}}, "acq");
  EXPECT_EQ(request(*c, json{{"type", "sim"}, {"command", "step"}}, "s0")["code"], "bad_message");  // only while paused
  EXPECT_EQ(request(*c, json{{"type", "sim"}, {"command", "pause"}}, "p")["type"], "ack");
  json status = request(*c, json{{"type", "status"}}, "st");
  EXPECT_EQ(status["state"], "paused");
  EXPECT_EQ(status["clients"], 1);
  EXPECT_EQ(status["controller"], "c1");
  const std::int64_t at = status["step"].get<std::int64_t>();
  EXPECT_EQ(request(*c, json{{"type", "sim"}, {"command", "step"}, {"steps", 7}}, "s")["type"], "ack");
  EXPECT_EQ(request(*c, json{{"type", "status"}}, "st2")["step"].get<std::int64_t>(), at + 7);
  EXPECT_EQ(request(*c, json{{"type", "sim"}, {"command", "set_rtf"}, {"rtf", 4.0}}, "r")["type"], "ack");
  EXPECT_EQ(request(*c, json{{"type", "sim"}, {"command", "resume"}}, "res")["type"], "ack");
  status = request(*c, json{{"type", "status"}}, "st3");
  EXPECT_EQ(status["state"], "running");
  EXPECT_EQ(status["rtf"]["target"], 4.0);
  // Reset: a new run from the start; subscribers are told with a scenario message.
  const std::string run_before = status["run_id"];
  // The scenario message is pushed before the reset's ack.
  c->send(json{{"type", "sim"}, {"command", "reset"}, {"id", "reset"}});
  EXPECT_TRUE(c->wait_type("scenario", 5s));
  EXPECT_EQ(c->wait_reply("reset", 5s)->message["type"], "ack");
  status = request(*c, json{{"type", "status"}}, "st4");
  EXPECT_NE(status["run_id"], run_before);
  // Load by name from the scenarios folder; never a path.
  EXPECT_EQ(request(*c, json{{"type", "sim"}, {"command", "load"}, {"scenario", "../server/data/server_test"}}, "l0")["code"], "scenario_not_found");
  EXPECT_EQ(request(*c, json{{"type", "sim"}, {"command", "load"}, {"scenario", "/etc/passwd"}}, "l1")["code"], "scenario_not_found");
  EXPECT_EQ(request(*c, json{{"type", "sim"}, {"command", "load"}, {"scenario", "no_such_scenario"}}, "l2")["code"], "scenario_not_found");
  EXPECT_EQ(request(*c, json{{"type", "sim"}, {"command", "load"}, {"scenario", "console_profile"}}, "l3")["code"], "scenario_invalid");
  c->send(json{{"type", "sim"}, {"command", "load"}, {"scenario", "server_test"}, {"id", "l4"}});
  const auto pushed = c->wait_type("scenario", 5s);
  ASSERT_TRUE(pushed);
  EXPECT_EQ(pushed->message["scenario"]["name"], "server_test");
  EXPECT_EQ(c->wait_reply("l4", 5s)->message["type"], "ack");
  // The session goes on after all of this.
  EXPECT_EQ(request(*c, json{{"type", "subscribe"}, {"variables", {"msd.x"}}}, "sub")["type"], "subscribed");
  EXPECT_TRUE(c->wait_type("telemetry", 5s));
}
