#pragma once
// The server tests' helpers around the in-process server (test_server.hpp). Every wait has a generous timeout: tests
// assert counts and orders, never durations.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>

#include "test_server.hpp"
#include "ws_client.hpp"

namespace marops::testing {

using namespace std::chrono_literals;
using nlohmann::json;

// A connected client that has said hello.
inline std::unique_ptr<client::Client> connect(const TestServer& s, const std::string& name = "test") {
  auto c = std::make_unique<client::Client>();
  c->connect(s.url());
  c->hello(name);
  return c;
}

// Sends a message with an id and returns the reply (fails the test on timeout).
inline json request(client::Client& c, json message, const std::string& id) {
  message["id"] = id;
  c.send(message);
  const auto r = c.wait_reply(id, 10s);
  EXPECT_TRUE(r.has_value()) << "no reply to " << message.dump();
  return r ? r->message : json{{"type", "<timeout>"}};
}

inline void expect_alive(client::Client& c) {
  const json pong = request(c, json{{"type", "ping"}, {"payload", 42}}, "alive");
  EXPECT_EQ(pong["type"], "pong");
  EXPECT_EQ(pong["payload"], 42);
}

}  // namespace marops::testing
