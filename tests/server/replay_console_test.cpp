// Replay reproduces a session byte for byte; the console drives a server from a profile and measures round trips.
#include <fstream>
#include <sstream>

#include "console.hpp"
#include "marops/core/error.hpp"
#include "marops/models/register.hpp"
#include "replay.hpp"
#include "server_fixture.hpp"

using namespace marops::testing;

namespace {
std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(Replay, ReproducesASessionByteForByte) {
  TestServer s({}, test_data("server_test.json"), false, 4.0);  // 4x real time: a shorter test, same determinism
  auto c = connect(s);
  request(*c, json{{"type", "control_acquire"}}, "acq");
  request(*c, json{{"type", "subscribe"}, {"variables", {"msd.force", "gen.offset"}}}, "sub");
  // Set-points at steps chosen by the wall clock: whatever steps they land on, the log records them.
  for (double force : {1.0, -2.0, 0.5, 3.0}) {
    request(*c, json{{"type", "setpoint"}, {"values", {{"msd.force", force}, {"gen.offset", force / 2}}}}, "sp");
    ASSERT_TRUE(c->wait_for([&](const json& m) { return m["type"] == "telemetry" && m["values"][0] == force; }, 5s));
    for (int i = 0; i < 5; ++i) c->wait_type("telemetry", 5s);
  }
  request(*c, json{{"type", "control_release"}}, "rel");  // zeroes the set-points: also logged
  for (int i = 0; i < 5; ++i) c->wait_type("telemetry", 5s);
  const auto run_dir = s.runs() / s.host().status().run_id;
  s.stop();

  marops::app::ReplayOptions options;
  options.run_dir = run_dir.string();
  const auto result = marops::app::replay_run(options);
  EXPECT_GE(result.commands, 10u);  // 8 set-point values + 2 zeroes on release
  EXPECT_FALSE(result.failed);
  ASSERT_TRUE(result.identical.has_value());
  EXPECT_TRUE(*result.identical) << result.difference;
  const std::string original = read_file(run_dir / "results.csv");
  EXPECT_EQ(read_file(result.output), original);
  // Guard against a trivial pass: the forces did move the mass.
  EXPECT_GT(std::count(original.begin(), original.end(), '\n'), 20);
  EXPECT_NE(original.find(",3,"), std::string::npos);

  // Without the commands the results differ: the replay really applies them.
  const auto bare = fresh_temp_dir("bare");
  for (const char* f : {"scenario.json", "run.json", "results.csv"}) std::filesystem::copy_file(run_dir / f, bare / f);
  std::ofstream(bare / "commands.jsonl").close();
  marops::app::ReplayOptions bare_options;
  bare_options.run_dir = bare.string();
  const auto bare_result = marops::app::replay_run(bare_options);
  ASSERT_TRUE(bare_result.identical.has_value());
  EXPECT_FALSE(*bare_result.identical);
  std::filesystem::remove_all(bare);
}

TEST(Console, ProfileDrivesTheServerAndMeasuresRoundTrips) {
  TestServer s;
  auto observer = connect(s, "observer");
  request(*observer, json{{"type", "subscribe"}, {"variables", {"msd.force"}}}, "sub");
  marops::app::ConsoleOptions options;
  options.url = s.url();
  options.profile = test_data("console_profile.json");
  std::ostringstream log;
  const auto report = marops::app::run_console(options, log);
  EXPECT_EQ(report.errors, 0) << report.first_error;
  // 1.2 s at 50 Hz: ticks 0..60, then the final zero.
  EXPECT_EQ(report.setpoints_sent, 62);
  EXPECT_GT(report.telemetry_frames, 0);
  // The ramp changes the value at almost every tick; every change that reached a step boundary is one sample.
  EXPECT_GE(report.latency_samples, 30);
  EXPECT_LE(report.latency_p50_s, report.latency_p99_s);
  EXPECT_LE(report.latency_p99_s, report.latency_max_s);
  EXPECT_GT(report.latency_p50_s, 0.0);
  EXPECT_EQ(report.step_gaps, 0);
  // The observer saw the ramp's peak region (3 N at 0.6 s; linear between ticks) and the final zero.
  double peak = 0.0;
  bool saw_zero_after_peak = false;
  for (int i = 0; i < 1000; ++i) {
    const auto f = observer->next(200ms);
    if (!f) break;
    if (f->message["type"] != "telemetry") continue;
    const double v = f->message["values"][0].get<double>();
    peak = std::max(peak, v);
    if (peak > 2.9 && v == 0.0) saw_zero_after_peak = true;
  }
  EXPECT_NEAR(peak, 3.0, 1e-9);
  EXPECT_TRUE(saw_zero_after_peak);
  std::ostringstream printed;
  marops::app::print_console_report(report, printed);
  EXPECT_NE(printed.str().find("p99"), std::string::npos);
}

TEST(Console, ProfileErrorsNameTheFileAndPath) {
  const auto dir = fresh_temp_dir("profile");
  std::ofstream(dir / "bad.json") << R"({"keyframes": [{"t_s": 1, "values": {"force": 1}}, {"t_s": 0.5, "values": {}}]})";
  try {
    marops::app::load_console_profile((dir / "bad.json").string());
    FAIL();
  } catch (const marops::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/keyframes/1/t_s"), std::string::npos) << e.what();
  }
  const auto p = marops::app::load_console_profile(test_data("console_profile.json"));
  ASSERT_EQ(p.variables.size(), 1u);
  EXPECT_EQ(p.variables[0], "msd.force");
  EXPECT_DOUBLE_EQ(p.values_at(0.3)[0], 1.5);   // halfway up the linear ramp
  EXPECT_DOUBLE_EQ(p.values_at(5.0)[0], 0.0);   // held after the last keyframe
  std::filesystem::remove_all(dir);
}

TEST(DefaultScenario, ServesTheCraneScenarioWhenItExists) {
  const std::string crane = std::string(MAROPS_SOURCE_DIR) + "/scenarios/gunnerus_crane.json";
  if (!std::filesystem::exists(crane)) GTEST_SKIP() << "scenarios/gunnerus_crane.json is not there yet";
  const auto& registry = marops::models::builtin_registry();
  if (!registry.contains("Crane") || !registry.contains("VesselModel")) {
    GTEST_SKIP() << "the crane and vessel models are not built (partial MAROPS_MODEL_AREAS)";
  }
  TestServer s({}, crane);
  auto c = connect(s);
  const json status = request(*c, json{{"type", "status"}}, "st");
  EXPECT_EQ(status["state"], "running");
  const json sub = request(*c, json{{"type", "subscribe"}, {"variables", {"crane.craneSetPoint1[1]"}}}, "sub");
  ASSERT_EQ(sub["type"], "subscribed");
  request(*c, json{{"type", "control_acquire"}}, "acq");
  EXPECT_EQ(request(*c, json{{"type", "setpoint"}, {"values", {{"crane.craneSetPoint1[1]", 0.2}}}}, "sp")["type"], "ack");
  EXPECT_TRUE(c->wait_for([](const json& m) { return m["type"] == "telemetry" && m["values"][0] == 0.2; }, 10s));
}
