// Bad input and limits: malformed JSON, unknown types, wrong types, binary frames, oversize messages, floods, too many
// clients, tokens. The server answers with a structured error or closes that one connection cleanly, and keeps
// serving the others throughout.
#include "server_fixture.hpp"

using namespace marops::testing;

TEST(Limits, MalformedAndUnknownMessagesGetErrorsAndTheSessionGoesOn) {
  TestServer s;
  auto bystander = connect(s, "bystander");
  ASSERT_EQ(request(*bystander, json{{"type", "subscribe"}, {"variables", {"msd.x"}}, {"rate_hz", 10}}, "sub")["type"], "subscribed");
  auto c = connect(s, "bad");
  const std::pair<std::string, std::string> cases[] = {
      {R"({"type":"hello",)", "bad_json"},
      {"not json at all", "bad_json"},
      {"[1,2,3]", "bad_message"},
      {R"({"id":"x"})", "bad_message"},
      {R"({"type":"fly_to_the_moon","id":"u"})", "unknown_type"},
      {R"({"type":42})", "wrong_type"},
      {R"({"type":"subscribe","variables":"msd.x"})", "wrong_type"},
      {R"({"type":"subscribe","variables":["msd.x"],"rate_hz":"fast"})", "wrong_type"},
      {R"({"type":"sim","command":"set_rtf","rtf":"1"})", "wrong_type"},
      {R"({"type":"sim","command":"step","steps":-3})", "out_of_range"},
      {R"({"type":"hello","protocol":"marops.v2"})", "unsupported_protocol"},
  };
  for (const auto& [text, code] : cases) {
    c->send(text);
    const auto e = c->wait_type("error", 5s);
    ASSERT_TRUE(e) << text;
    EXPECT_EQ(e->message["code"], code) << text;
  }
  c->send_binary(std::string("\x00\x01\x02", 3));
  const auto binary = c->wait_type("error", 5s);
  ASSERT_TRUE(binary);
  EXPECT_EQ(binary->message["code"], "bad_message");
  expect_alive(*c);
  // The bystander kept receiving telemetry.
  EXPECT_TRUE(bystander->wait_type("telemetry", 5s));
  expect_alive(*bystander);
}

TEST(Limits, OversizeMessageClosesThatConnectionOnly) {
  TestServer s;
  auto bystander = connect(s, "bystander");
  auto c = connect(s, "big");
  json big{{"type", "ping"}, {"payload", std::string(70 * 1024, 'x')}};
  c->send(big);
  EXPECT_TRUE(c->wait_closed(10s));
  EXPECT_EQ(c->close_code(), 1009);  // message too big
  expect_alive(*bystander);
  auto again = connect(s, "again");
  expect_alive(*again);
}

TEST(Limits, FloodIsRateLimited) {
  marops::server::ServerOptions options;
  options.limits.max_messages_per_s = 50;
  options.limits.message_burst = 50;
  TestServer s(options);
  auto bystander = connect(s, "bystander");
  auto c = connect(s, "flood");
  const int sent = 300;  // well over the burst, below the flood-close threshold (10 x rate + burst in 2 s)
  for (int i = 0; i < sent; ++i) c->send(json{{"type", "ping"}, {"id", i}});
  const auto limited = c->wait_for([](const json& m) { return m["type"] == "error" && m["code"] == "rate_limited"; }, 10s);
  ASSERT_TRUE(limited);
  EXPECT_TRUE(c->is_open());
  EXPECT_LT(c->received_count("pong"), static_cast<std::uint64_t>(sent));
  EXPECT_GE(c->received_count("pong"), 1u);
  expect_alive(*bystander);
}

TEST(Limits, SustainedFloodIsClosed) {
  marops::server::ServerOptions options;
  options.limits.max_messages_per_s = 20;
  options.limits.message_burst = 20;
  TestServer s(options);
  auto bystander = connect(s, "bystander");
  auto c = connect(s, "flood");
  for (int i = 0; i < 2000 && c->is_open(); ++i) c->send(std::string(R"({"type":"ping"})"));
  EXPECT_TRUE(c->wait_closed(10s));
  EXPECT_EQ(c->close_code(), 1008);  // policy violation
  expect_alive(*bystander);
}

TEST(Limits, TooManyClients) {
  marops::server::ServerOptions options;
  options.limits.max_clients = 2;
  TestServer s(options);
  auto a = connect(s, "a");
  auto b = connect(s, "b");
  marops::client::Client third;
  third.connect(s.url());
  const auto e = third.wait_type("error", 5s);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->message["code"], "too_many_clients");
  EXPECT_TRUE(third.wait_closed(5s));
  EXPECT_EQ(third.close_code(), 1013);
  expect_alive(*a);
  b.reset();  // a slot frees up
  for (int attempt = 0; attempt < 50; ++attempt) {
    marops::client::Client late;
    late.connect(s.url());
    late.send(json{{"type", "hello"}, {"id", "h"}, {"protocol", "marops.v1"}});
    const auto r = late.wait_for([](const json& m) { return m.contains("id") || m["type"] == "error"; }, 5s);
    ASSERT_TRUE(r);
    if (r->message["type"] == "welcome") return;
    std::this_thread::sleep_for(20ms);  // the close of b may not have been processed yet
  }
  FAIL() << "no slot after a client left";
}

TEST(Limits, TokenIsNeededToControl) {
  marops::server::ServerOptions options;
  options.token = "s3cret";
  TestServer s(options);
  auto observer = connect(s, "observer");
  EXPECT_EQ(request(*observer, json{{"type", "control_acquire"}}, "a")["code"], "unauthorized");
  EXPECT_EQ(request(*observer, json{{"type", "control_acquire"}, {"token", "wrong"}}, "b")["code"], "unauthorized");
  EXPECT_EQ(request(*observer, json{{"type", "subscribe"}, {"variables", {"msd.x"}}}, "s")["type"], "subscribed");
  EXPECT_EQ(request(*observer, json{{"type", "control_acquire"}, {"token", "s3cret"}}, "c")["type"], "control");
  marops::client::Client with_hello_token;
  with_hello_token.connect(s.url());
  EXPECT_THROW(with_hello_token.hello("x", "bad-token"), std::runtime_error);
  marops::client::Client good;
  good.connect(s.url());
  good.hello("y", "s3cret");
  EXPECT_EQ(request(good, json{{"type", "control_acquire"}}, "d")["code"], "lease_held");
}

TEST(Limits, NonLoopbackBindNeedsAToken) {
  marops::server::HostOptions host_options;
  host_options.runs_dir = "";
  marops::server::SimulationHost host(host_options);
  host.load_initial(test_data("server_test.json"));
  marops::server::ServerOptions options;
  options.bind_address = "0.0.0.0";
  EXPECT_THROW(marops::server::WsServer(host, options), std::runtime_error);
  options.token = "t";
  EXPECT_NO_THROW(marops::server::WsServer(host, options));
  EXPECT_TRUE(marops::server::is_loopback_address("127.0.0.1"));
  EXPECT_TRUE(marops::server::is_loopback_address("::1"));
  EXPECT_FALSE(marops::server::is_loopback_address("192.168.1.4"));
}
