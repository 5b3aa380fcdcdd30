// The simulation host: a model fault puts the run in the failed state (seen by clients, refused commands, reset
// recovers) while the server stays up; range checks from the variable's min/max; run records.
#include <fstream>

#include "marops/config/column_infos.hpp"
#include "marops/core/error.hpp"
#include "marops/core/native_component.hpp"
#include "marops/models/register.hpp"
#include "server_fixture.hpp"

using namespace marops::testing;

namespace {

// Faults in the step after its input `trip` (0..1) is set to 1.
class TestFaulty : public marops::NativeComponent {
 public:
  TestFaulty() : NativeComponent("TestFaulty", "faults on demand") {
    real("trip", &trip_, marops::Causality::input, "", "1 makes the next step fail").range(0.0, 1.0);
  }

 protected:
  void on_step(marops::time_ns, marops::time_ns) override {
    if (trip_ > 0.5) marops::throw_model("tripped on purpose");
  }

 private:
  double trip_ = 0.0;
};

const marops::ComponentRegistry& test_registry() {
  static const marops::ComponentRegistry registry = [] {
    marops::ComponentRegistry r;
    marops::models::register_reference_models(r);
    r.add("TestFaulty", [] { return std::make_unique<TestFaulty>(); });
    return r;
  }();
  return registry;
}

struct FaultyServer {
  FaultyServer() : runs(fresh_temp_dir("faulty")) {
    marops::server::HostOptions o;
    o.scenarios_dir = test_data("");
    o.runs_dir = runs.string();
    o.registry = &test_registry();
    host = std::make_unique<marops::server::SimulationHost>(o);
    host->load_initial(test_data("faulty_test.json"));
    marops::server::ServerOptions so;
    so.port = 0;
    so.quiet = true;
    server = std::make_unique<marops::server::WsServer>(*host, so);
    server->start();
    host->start();
  }
  ~FaultyServer() {
    host->stop();
    server->stop();
    std::filesystem::remove_all(runs);
  }
  std::string url() const { return "ws://127.0.0.1:" + std::to_string(server->port()) + "/ws"; }
  std::filesystem::path runs;
  std::unique_ptr<marops::server::SimulationHost> host;
  std::unique_ptr<marops::server::WsServer> server;
};

}  // namespace

TEST(SimHost, ModelFaultGoesToFailedAndResetRecovers) {
  FaultyServer s;
  marops::client::Client c;
  c.connect(s.url());
  c.hello("fault");
  request(c, json{{"type", "control_acquire"}}, "acq");
  // The variable's declared range is enforced at the edge.
  json e = request(c, json{{"type", "setpoint"}, {"values", {{"fuse.trip", 2.0}}}}, "range");
  EXPECT_EQ(e["code"], "out_of_range");
  EXPECT_EQ(e["field"], "values/fuse.trip");
  EXPECT_NE(e["message"].get<std::string>().find("outside its range [0, 1]"), std::string::npos) << e["message"];
  ASSERT_EQ(request(c, json{{"type", "setpoint"}, {"values", {{"fuse.trip", 1.0}}}}, "trip")["type"], "ack");
  const auto failed = c.wait_for([](const json& m) { return m["type"] == "status" && m["state"] == "failed"; }, 10s);
  ASSERT_TRUE(failed);
  EXPECT_NE(failed->message["failure"].get<std::string>().find("tripped on purpose"), std::string::npos);
  EXPECT_NE(failed->message["failure"].get<std::string>().find("fuse"), std::string::npos);
  EXPECT_EQ(request(c, json{{"type", "sim"}, {"command", "resume"}}, "resume")["code"], "sim_failed");
  expect_alive(c);
  // Reset rebuilds from the scenario: running again, from the start.
  ASSERT_EQ(request(c, json{{"type", "sim"}, {"command", "reset"}}, "reset")["type"], "ack");
  // The ack means the reset is queued; the simulation thread rebuilds at its next boundary and pushes a status.
  const auto running = c.wait_for([](const json& m) { return m["type"] == "status" && m["state"] == "running"; }, 10s);
  ASSERT_TRUE(running);
  EXPECT_TRUE(running->message["failure"].is_null());
  // The failed run's record says so.
  bool found_failed_run = false;
  for (const auto& entry : std::filesystem::directory_iterator(s.runs)) {
    std::ifstream in(entry.path() / "run.json");
    if (!in) continue;
    const json run = json::parse(in);
    if (run["failed"] == true) {
      found_failed_run = true;
      EXPECT_NE(run["failure"].get<std::string>().find("tripped"), std::string::npos);
    }
  }
  EXPECT_TRUE(found_failed_run);
}

TEST(SimHost, ResolvesScenarioNamesInsideTheFolderOnly) {
  marops::server::HostOptions o;
  o.scenarios_dir = test_data("");
  o.runs_dir = "";
  marops::server::SimulationHost host(o);
  EXPECT_TRUE(host.resolve_scenario_name("server_test"));
  EXPECT_TRUE(host.resolve_scenario_name("server_test.json"));
  EXPECT_FALSE(host.resolve_scenario_name("missing"));
  EXPECT_FALSE(host.resolve_scenario_name("../data/server_test"));
  EXPECT_FALSE(host.resolve_scenario_name("/etc/passwd"));
  EXPECT_FALSE(host.resolve_scenario_name(""));
}

TEST(SimHost, RunFolderHoldsScenarioResultsCommandsAndRunInfo) {
  std::filesystem::path run_dir;
  {
    TestServer s;
    auto c = connect(s);
    request(*c, json{{"type", "control_acquire"}}, "acq");
    request(*c, json{{"type", "subscribe"}, {"variables", {"msd.force"}}}, "sub");
    request(*c, json{{"type", "setpoint"}, {"values", {{"msd.force", 1.5}}}}, "sp");
    ASSERT_TRUE(c->wait_for([](const json& m) { return m["type"] == "telemetry" && m["values"][0] == 1.5; }, 5s));
    run_dir = s.runs() / s.host().status().run_id;
    s.stop();
    EXPECT_TRUE(std::filesystem::exists(run_dir / "scenario.json"));
    EXPECT_TRUE(std::filesystem::exists(run_dir / "results.csv"));
    // variables.json as marops run writes it: every recorded column with its causality and unit, for marops plot.
    const marops::config::ColumnInfos columns = marops::config::read_column_infos((run_dir / "variables.json").string());
    ASSERT_EQ(columns.count("msd.force"), 1u);
    EXPECT_EQ(columns.at("msd.force").causality, marops::Causality::input);
    EXPECT_EQ(columns.at("msd.force").unit, "N");
    std::ifstream log(run_dir / "commands.jsonl");
    std::string line;
    ASSERT_TRUE(std::getline(log, line));
    const json first = json::parse(line);
    EXPECT_EQ(first["variable"], "msd.force");
    EXPECT_EQ(first["value"], 1.5);
    EXPECT_GE(first["step"].get<std::int64_t>(), 0);
    std::ifstream info(run_dir / "run.json");
    const json run = json::parse(info);
    EXPECT_GT(run["steps"].get<std::int64_t>(), first["step"].get<std::int64_t>());
    EXPECT_EQ(run["failed"], false);
  }
}
