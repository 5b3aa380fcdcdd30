// Bad input and limits: malformed JSON, unknown types, wrong types, binary frames, oversize messages, floods, too many
// clients, tokens. The server answers with a structured error or closes that one connection cleanly, and keeps
// serving the others throughout.
#include "server_fixture.hpp"

#include "marops/core/suggest.hpp"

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
      {R"({"type":42})", "bad_message"},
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
  // Before the close the client was told why: a rate_limited error saying the connection closes (the queue keeps what
  // arrived before the close).
  const auto told = c->wait_for(
      [](const json& m) {
        return m["type"] == "error" && m["code"] == "rate_limited" &&
               m["message"].get<std::string>().find("closing") != std::string::npos;
      },
      1s);
  EXPECT_TRUE(told);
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

// An unknown 60 000-character name (in subscribe and in setpoint) is refused before any search: the suggester's
// comparison counter does not move, and a second client's telemetry over that time has no gap in its step sequence.
TEST(Limits, OverlongNamesAreRefusedBeforeAnySearchAndTelemetryGoesOn) {
  TestServer s;
  auto watcher = connect(s, "watcher");
  const json sub = request(*watcher, json{{"type", "subscribe"}, {"variables", {"msd.x"}}}, "sub");
  ASSERT_EQ(sub["type"], "subscribed");
  ASSERT_EQ(sub["decimation"], 1);
  auto c = connect(s, "long");
  ASSERT_EQ(request(*c, json{{"type", "control_acquire"}}, "acq")["type"], "control");
  const std::string huge(60000, 'q');
  const auto before = marops::suggestion_work();
  for (int k = 0; k < 5; ++k) {
    const json e1 = request(*c, json{{"type", "subscribe"}, {"variables", {huge}}}, "s" + std::to_string(k));
    EXPECT_EQ(e1["type"], "error");
    EXPECT_EQ(e1["code"], "out_of_range");
    EXPECT_LT(e1.dump().size(), 1000u);  // the name is not echoed back
    const json e2 = request(*c, json{{"type", "setpoint"}, {"values", {{huge, 1.0}}}}, "p" + std::to_string(k));
    EXPECT_EQ(e2["type"], "error");
    EXPECT_EQ(e2["code"], "out_of_range");
  }
  const auto after = marops::suggestion_work();
  EXPECT_EQ(after.comparisons, before.comparisons);
  EXPECT_EQ(after.cells, before.cells);
  // Every frame from the first one received to one published after the refusals, without a gap.
  const std::int64_t end_step = static_cast<std::int64_t>(s.host().status().step) + 20;
  std::int64_t last = -1;
  std::size_t frames = 0;
  while (last < end_step) {
    const auto m = watcher->wait_type("telemetry", 5s);
    ASSERT_TRUE(m) << "telemetry stopped after step " << last;
    const std::int64_t step = m->message["step"].get<std::int64_t>();
    if (last >= 0) {
      ASSERT_EQ(step, last + 1) << "a gap in the watcher's telemetry";
    }
    last = step;
    ++frames;
  }
  EXPECT_GT(frames, 20u);
  expect_alive(*c);
}

// With --max-message raised to 300 KB (it once crashed the server at 200 KB), a message nested 10^5 deep is answered
// with bad_message and the server goes on.
TEST(Limits, DeeplyNestedMessageIsRefused) {
  marops::server::ServerOptions options;
  options.limits.max_message_bytes = 300 * 1024;
  TestServer s(options);
  auto bystander = connect(s, "bystander");
  auto c = connect(s, "deep");
  const std::size_t deep = 100000;
  c->send(R"({"type":"ping","payload":)" + std::string(deep, '[') + std::string(deep, ']') + "}");
  const auto e = c->wait_type("error", 10s);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->message["code"], "bad_message");
  EXPECT_NE(e->message["message"].get<std::string>().find("nested deeper than 128 levels"), std::string::npos);
  expect_alive(*c);
  expect_alive(*bystander);
}

// Sockets that never say hello are closed after the hello timeout (with an error and a close reason first), so they
// cannot hold every client slot; a client that said hello stays.
TEST(Limits, SilentSocketsAreClosedAfterTheHelloTimeout) {
  marops::server::ServerOptions options;
  options.limits.hello_timeout_s = 0.3;
  options.limits.max_clients = 4;
  TestServer s(options);
  auto talker = connect(s, "talker");
  std::vector<std::unique_ptr<marops::client::Client>> silent;
  for (int i = 0; i < 3; ++i) {
    silent.push_back(std::make_unique<marops::client::Client>());
    silent.back()->connect(s.url());
  }
  for (auto& c : silent) {
    const auto e = c->wait_type("error", 10s);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->message["code"], "hello_required");
    EXPECT_TRUE(c->wait_closed(10s));
    EXPECT_EQ(c->close_code(), 1008);
  }
  // The slots are free again.
  auto again = connect(s, "again");
  expect_alive(*again);
  expect_alive(*talker);
}
