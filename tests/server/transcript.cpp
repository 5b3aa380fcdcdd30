// Records a real marops.v1 session for the schema check (tests/protocol/validate_schemas.py): an in-process server
// on an ephemeral port, two clients exercising every message type, and every message sent and received written as
// one JSON line {"direction": "sent" | "received", "message": {...}} to the file given as the only argument.
// Deliberately malformed messages are sent too (to provoke errors) but not written as "sent".
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>

#include "test_server.hpp"
#include "ws_client.hpp"

namespace {

using nlohmann::json;
using namespace std::chrono_literals;
using marops::client::Client;

class Transcript {
 public:
  explicit Transcript(const std::string& path) : out_(path) {}
  void write(const char* direction, const json& message) {
    std::lock_guard<std::mutex> lock(mutex_);
    out_ << json{{"direction", direction}, {"message", message}}.dump() << '\n';
  }
  bool ok() const { return static_cast<bool>(out_); }

 private:
  std::mutex mutex_;
  std::ofstream out_;
};

struct Recorded {
  Recorded(Transcript& t, const std::string& url) : transcript(t) {
    client.set_observer([this](const marops::client::Received& r) {
      transcript.write("received", r.message);
      return true;
    });
    client.connect(url);
  }
  // Sends and waits for the reply with this id; throws when none comes.
  json request(json message, const std::string& id) {
    message["id"] = id;
    transcript.write("sent", message);
    client.send(message);
    const auto r = client.wait_reply(id, 10s);
    if (!r) throw std::runtime_error("no reply to " + message.dump());
    return r->message;
  }
  void wait(const std::string& type) {
    if (!client.wait_type(type, 10s)) throw std::runtime_error("no " + type + " message");
  }
  Transcript& transcript;
  Client client;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: protocol_transcript OUT.jsonl\n";
    return 2;
  }
  Transcript transcript(argv[1]);
  if (!transcript.ok()) {
    std::cerr << "cannot write " << argv[1] << "\n";
    return 2;
  }
  int status = 0;
  try {
    marops::testing::TestServer server;
    const std::string url = server.url();
    {
      Recorded a(transcript, url), b(transcript, url);
      a.client.send(json{{"type", "ping"}, {"id", "early"}});  // before hello: hello_required
      a.client.wait_reply("early", 10s);
      a.request(json{{"type", "hello"}, {"protocol", "marops.v1"}, {"client", "schema-a"}}, "h");
      b.request(json{{"type", "hello"}, {"protocol", "marops.v1"}, {"client", "schema-b"}}, "h");
      a.request(json{{"type", "status"}}, "st");
      a.request(json{{"type", "ping"}, {"payload", {{"k", 1}}}}, "p");
      a.request(json{{"type", "subscribe"}, {"variables", {"msd.*"}}, {"rate_hz", 20.0}}, "sub");
      a.wait("telemetry");
      a.request(json{{"type", "unsubscribe"}}, "unsub");
      a.request(json{{"type", "setpoint"}, {"values", {{"msd.force", 1.0}}}}, "sp0");  // not_controller
      a.request(json{{"type", "control_acquire"}}, "acq");
      b.request(json{{"type", "control_acquire"}}, "acq");  // lease_held
      a.request(json{{"type", "setpoint"}, {"values", {{"msd.force", 0.5}}}}, "sp");
      a.wait("alarm");  // not refreshed: the dead-man
      a.request(json{{"type", "environment"}, {"wave_height_m", 1.0}, {"wave_direction_deg", 90.0}}, "env");  // unsupported
      a.request(json{{"type", "sim"}, {"command", "pause"}}, "pause");
      a.request(json{{"type", "sim"}, {"command", "step"}, {"steps", 3}}, "step");
      a.request(json{{"type", "sim"}, {"command", "set_rtf"}, {"rtf", 2.0}}, "rtf");
      a.request(json{{"type", "sim"}, {"command", "resume"}}, "resume");
      a.request(json{{"type", "sim"}, {"command", "reset"}}, "reset");  // the scenario message comes before the ack
      a.request(json{{"type", "sim"}, {"command", "load"}, {"scenario", "server_test"}}, "load");
      a.request(json{{"type", "control_release"}}, "rel");
      a.client.send(std::string("{not json"));
      a.client.send(json{{"type", "teleport"}, {"id", "bad"}});
      a.client.wait_reply("bad", 10s);
      a.wait("status");  // pushed at 1 Hz
    }
  } catch (const std::exception& e) {
    std::cerr << "protocol_transcript: " << e.what() << "\n";
    status = 1;
  }
  return status;
}
