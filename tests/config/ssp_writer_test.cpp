// SSP export (sim_core/config/src/ssp_writer.cpp): a scenario written as an .ssd (with resources/ beside it) and as an
// .ssp, read back by marops's own reader into the same components, connections, parameter values, times, seed and
// tolerance, and run to the same results; what SSP cannot carry is refused, naming it.
#include "marops/config/ssp_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "marops/config/ssp.hpp"
#include "marops/core/observer.hpp"
#include "marops/models/register.hpp"
#include "scenario_fixture.hpp"

namespace marops {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Native components of three kinds: an own step, a connection with factor and offset, an array parameter, an integer
// and a boolean-free mix of values, a seed beyond 2^63 and a start time.
const char* mixed = R"({
  "name": "mixed", "description": "export test", "base_step_s": 0.001, "start_time_s": 0.5, "duration_s": 2.0,
  "seed": 18446744073709551615, "tolerance": 1e-7,
  "components": [
    { "name": "msd", "type": "MassSpringDamper", "step_s": 0.002,
      "integrator": { "method": "bdf", "relative_tolerance": 1e-9, "absolute_tolerance": 3e-12, "max_steps": 700 },
      "parameters": { "m": 1.0000000000000002, "k": 4, "c": 0.1, "x0": -0.3 } },
    { "name": "push", "type": "SignalGenerator", "parameters": { "kind": 1, "amplitude": 2.0, "start_time": 0.7 } },
    { "name": "ahc", "type": "AHCController", "parameters": { "tipVelocity": [0.5, -0.25, 1e-17] } }
  ],
  "connections": [ { "from": "push.y", "to": "msd.force", "factor": 0.1, "offset": -0.001 } ],
  "recording": { "variables": ["msd.x", "push.*"], "decimation": 3 },
  "notes": "free text"
})";

using test_support::read_text;

using test_support::has;

// The parameters of a component entry, array values element by element ("name[1]"), numbers as doubles.
std::map<std::string, json> flat_parameters(const json& component) {
  std::map<std::string, json> out;
  if (!component.contains("parameters")) return out;
  for (const auto& [name, value] : component["parameters"].items()) {
    const auto put = [&](const std::string& n, const json& v) { out[n] = v.is_number() ? json(v.get<double>()) : v; };
    if (value.is_array()) {
      for (std::size_t k = 0; k < value.size(); ++k) put(name + "[" + std::to_string(k + 1) + "]", value[k]);
    } else {
      put(name, value);
    }
  }
  return out;
}

class SspWriter : public test_support::ScenarioFixture {
 protected:
  SspWriter() : ScenarioFixture("ssp_writer_test") {}
  Scenario load(const std::string& file) { return load_scenario(file, models::builtin_registry()); }
  std::string refusal(const std::string& text, const SspWriteOptions& o = {}) {
    const std::string file = write("r.json", text);
    return test_support::error_message([&] { write_ssp(load(file), (dir_ / "r.ssp").string(), o); });
  }
  // Every variable of a whole run, as CSV bytes.
  std::string run_csv(const std::string& scenario, const std::string& csv) {
    Scenario s = load(scenario);
    s.execution->add_observer(std::make_shared<CsvRecorder>(csv, std::vector<std::string>{"*"}, 1));
    initialize_scenario(s);
    s.execution->run_until(s.start_time + s.duration);
    s.execution->terminate();
    return read_text(csv);
  }
};

TEST_F(SspWriter, TheReaderGetsBackTheScenariosComponentsConnectionsAndValues) {
  const std::string file = write("mixed.json", mixed);
  const Scenario scenario = load(file);
  const SspWriteSummary summary = write_ssp(scenario, (dir_ / "out" / "mixed.ssd").string());
  EXPECT_EQ(summary.components, 3u);
  EXPECT_EQ(summary.connections, 1u);
  EXPECT_EQ(summary.values, 10u);  // 4 + 3 + the array's 3 elements
  EXPECT_TRUE(fs::exists(dir_ / "out" / "resources" / "msd.ssv"));

  const std::string ssd = read_text(dir_ / "out" / "mixed.ssd");
  EXPECT_TRUE(has(ssd, R"(source="marops:MassSpringDamper")")) << ssd;
  EXPECT_TRUE(has(ssd, R"(<ssc:LinearTransformation factor="0.10000000000000001" offset="-0.001" />)")) << ssd;
  EXPECT_TRUE(has(ssd, R"(stepSize="0.002")")) << ssd;
  EXPECT_TRUE(has(ssd, R"(seed="18446744073709551615")")) << ssd;
  EXPECT_TRUE(has(ssd, "<ssc:Unit name=\"N.s/m\">\n      <ssc:BaseUnit kg=\"1\" s=\"-1\" />")) << ssd;
  EXPECT_TRUE(has(read_text(dir_ / "out" / "resources" / "msd.ssv"), R"(<ssv:Real value="1.0000000000000002" />)"));

  for (const std::string out : {"out/mixed.ssd", "mixed.ssp"}) {
    if (out == "mixed.ssp") write_ssp(scenario, (dir_ / out).string());
    const SspDocument back = read_ssp_document((dir_ / out).string(), (dir_ / "cache").string());
    const json& d = back.scenario;
    const json& r = scenario.resolved;
    EXPECT_EQ(d["name"], "mixed") << out;
    EXPECT_EQ(d["description"], "export test") << out;
    EXPECT_EQ(d["base_step_s"].get<double>(), 0.001) << out;
    EXPECT_EQ(d["start_time_s"].get<double>(), 0.5) << out;
    EXPECT_EQ(d["duration_s"].get<double>(), 2.0) << out;
    EXPECT_EQ(d["seed"].get<std::uint64_t>(), 18446744073709551615ull) << out;
    EXPECT_EQ(d["tolerance"].get<double>(), 1e-7) << out;
    EXPECT_EQ(d["recording"], r["recording"]) << out;
    ASSERT_EQ(d["components"].size(), r["components"].size()) << out;
    for (std::size_t i = 0; i < d["components"].size(); ++i) {
      const json& a = d["components"][i];
      const json& b = r["components"][i];
      EXPECT_EQ(a["name"], b["name"]) << out;
      EXPECT_EQ(a["type"], b["type"]) << out;
      EXPECT_EQ(a.contains("step_s"), b.contains("step_s")) << out << " " << a.dump();
      if (b.contains("step_s")) {
        EXPECT_EQ(a["step_s"].get<double>(), b["step_s"].get<double>());
      }
      EXPECT_EQ(flat_parameters(a), flat_parameters(b)) << out << " " << a.dump() << " vs " << b.dump();
      EXPECT_EQ(a.value("integrator", json()), b.value("integrator", json())) << out << " " << a.dump();  // marops's annotation
    }
    ASSERT_EQ(d["connections"].size(), 1u);
    EXPECT_EQ(d["connections"][0]["from"], "push.y");
    EXPECT_EQ(d["connections"][0]["to"], "msd.force");
    EXPECT_EQ(d["connections"][0]["factor"].get<double>(), 0.1);
    EXPECT_EQ(d["connections"][0]["offset"].get<double>(), -0.001);
  }

  // And the system runs the same, bit for bit.
  const std::string json_csv = run_csv(file, (dir_ / "json.csv").string());
  EXPECT_GT(json_csv.size(), 10000u);
  EXPECT_EQ(run_csv((dir_ / "out" / "mixed.ssd").string(), (dir_ / "ssd.csv").string()), json_csv);
}

TEST_F(SspWriter, SectionsAreCarriedDroppedOrRefusedByName) {
  const std::string with_events = R"({ "name": "e", "base_step_s": 0.01, "duration_s": 1,
    "components": [ { "name": "msd", "type": "MassSpringDamper" } ],
    "events": [ { "time_s": 0.5, "set": "msd.force", "value": 1.0 } ],
    "recording": { "variables": ["msd.x"] } })";
  // Events (like operator inputs, environment and alarms) travel as JSON in marops's annotation and read back as
  // they are; a scene (it names files) is refused, tests/cli/cli_export_ssp_test.cpp.
  std::string m = refusal(with_events);
  EXPECT_EQ(m, "no error");
  EXPECT_EQ(read_ssp_document((dir_ / "r.ssp").string(), (dir_ / "cache0").string()).scenario["events"],
            load((dir_ / "r.json").string()).resolved["events"]);
  SspWriteOptions drop;
  drop.drop = {"events"};
  EXPECT_EQ(refusal(with_events, drop), "no error");
  const json dropped = read_ssp_document((dir_ / "r.ssp").string(), (dir_ / "cache").string()).scenario;
  EXPECT_EQ(dropped["recording"], json::parse(R"({"variables": ["msd.x"]})"));
  EXPECT_FALSE(dropped.contains("events"));
  drop.drop = {"events", "recording"};  // the recording may be left out too
  EXPECT_EQ(refusal(with_events, drop), "no error");
  EXPECT_FALSE(read_ssp_document((dir_ / "r.ssp").string(), (dir_ / "cache2").string()).scenario.contains("recording"));
  drop.drop = {"events", "notes"};
  m = refusal(with_events, drop);
  EXPECT_TRUE(has(m, "--drop notes: not a section that can be left out (events, recording, operator_inputs, environment, alarms, scene)")) << m;

  // An instance written as an exported FMU cannot keep its integrator block (the FMU has its model's default).
  SspWriteOptions as_fmu;
  as_fmu.fmus = {{"v", (dir_ / "v.fmu").string()}};
  m = refusal(R"({ "name": "i", "base_step_s": 0.01, "components": [ { "name": "msd", "type": "MassSpringDamper" },
    { "name": "v", "type": "MassSpringDamper", "integrator": { "method": "bdf" } } ] })", as_fmu);
  EXPECT_TRUE(has(m, "r.json: /components/1/integrator: an exported FMU does not carry its instance's integrator block")) << m;

  const std::string file = write("m.json", mixed);
  m = test_support::error_message([&] { write_ssp(load(file), (dir_ / "m.fmu").string()); });
  EXPECT_TRUE(has(m, "m.fmu: expected a file name ending in .ssp (a System Structure Package) or .ssd")) << m;
}

TEST_F(SspWriter, TheReaderChecksMaropsAnnotationsAtTheirLine) {
  std::ifstream in(std::string(MAROPS_SOURCE_DIR) + "/tests/config/data/ssp/msd.ssd");
  std::stringstream b;
  b << in.rdbuf();
  const std::string msd = b.str();
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string text = msd;
    const auto pos = text.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    if (pos != std::string::npos) text.replace(pos, from.size(), to);
    const std::string file = write("a.ssd", text);
    return test_support::error_message([&] { read_ssp_document(file); });
  };
  const std::string experiment = R"(baseStep="0.001")";
  std::string m = with(experiment, experiment + R"( seed="-1")");
  EXPECT_TRUE(has(m, "a.ssd:56: seed '-1': expected an integer from 0 to 2^64 - 1")) << m;
  m = with(experiment, experiment + R"( tolerance="0")");
  EXPECT_TRUE(has(m, "a.ssd:56: tolerance must be > 0")) << m;
  m = with(experiment + "/>", experiment + R"(><marops:Recording decimation="0"/></marops:Experiment>)");
  EXPECT_TRUE(has(m, "a.ssd:56: decimation must be an integer >= 1")) << m;
  const std::string component = R"(source="marops:MassSpringDamper">)";
  m = with(component, component + R"(<ssd:Annotations><ssc:Annotation type="org.marops.component"/></ssd:Annotations>)");
  EXPECT_TRUE(has(m, "a.ssd:10: annotation org.marops.component without stepSize (the component's step in seconds), isolation, timeout_s or an Integrator")) << m;
  m = with(component, component + R"(<ssd:Annotations><ssc:Annotation type="org.marops.component" stepSize="-1"/></ssd:Annotations>)");
  EXPECT_TRUE(has(m, "a.ssd:10: stepSize must be > 0")) << m;
  EXPECT_EQ(with(component, component + R"(<ssd:Annotations><ssc:Annotation type="other"/></ssd:Annotations>)"), "no error");
}

}  // namespace

}  // namespace marops
