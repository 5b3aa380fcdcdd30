// `marops plot` and `marops run --plot`: which columns a glob plots (outputs, not parameters or inputs), what is said when the
// panel limit cuts the selection, units in the titles, angles in degrees with --deg, the run's events and commands
// as vertical lines.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace marops::cli_test;  // cli_support.hpp

std::size_t count_of(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto p = text.find(part); p != std::string::npos; p = text.find(part, p + 1)) ++n;
  return n;
}

}  // namespace

TEST(CliPlot, GlobPlotsOutputsNotParametersWithUnits) {
  // msd.* records 5 parameters (m, k, c, x0, v0), the input force and the outputs x, v, a: a glob plots the outputs.
  const fs::path out = temp_dir("plot_glob");
  const Result r = run("run " + source("scenarios/examples/mass_spring_damper.json") + " --record 'msd.*' --plot --out " +
                       out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "(3 panels; 6 parameters and inputs left out (a glob plots outputs))")) << r.output;
  const std::string svg = read_text(out / "plot.svg");
  EXPECT_EQ(count_of(svg, "<polyline"), 3u);
  for (const char* title : {">msd.x [m]<", ">msd.v [m/s]<", ">msd.a [m/s2]<"}) {
    EXPECT_TRUE(contains(svg, title)) << title << "\n" << svg;
  }
  EXPECT_FALSE(contains(svg, ">msd.k")) << svg;
  EXPECT_FALSE(contains(svg, ">msd.force")) << svg;

  // The panel limit is said, with how many matched; a plain name plots a parameter.
  const std::string csv = (out / "results.csv").string();
  const Result cut = run("plot " + csv + " --columns 'msd.*' --max-panels 2 --out " + (out / "cut.svg").string());
  ASSERT_EQ(cut.exit_code, 0) << cut.output;
  EXPECT_TRUE(contains(cut.output, "2 panels; 3 columns matched, the first 2 are drawn")) << cut.output;
  const Result named = run("plot " + csv + " --columns msd.k,msd.force,msd.x --out " + (out / "named.svg").string());
  ASSERT_EQ(named.exit_code, 0) << named.output;
  EXPECT_TRUE(contains(read_text(out / "named.svg"), ">msd.k [N/m]<"));
  EXPECT_TRUE(contains(read_text(out / "named.svg"), ">msd.force [N]<"));
  const Result only_parameters = run("plot " + csv + " --columns 'msd.?0' --out " + (out / "none.svg").string());
  EXPECT_EQ(only_parameters.exit_code, 2) << only_parameters.output;
  EXPECT_TRUE(contains(only_parameters.output, "2 parameters or inputs matched; a glob plots outputs only")) << only_parameters.output;
  fs::remove_all(out);
}

TEST(CliPlot, DegreesForAngles) {
  // A hand-written record: an angle from 0 to 200 deg (in rad), a rate, and a length that --deg leaves alone.
  const fs::path dir = temp_dir("plot_deg");
  write_text(dir / "results.csv", "time,v.roll,v.rate,v.x\n0,0,0,0\n1,3.4906585039886591,0.5,2\n");
  write_text(dir / "variables.json", R"({"columns": [{"name": "v.roll", "causality": "output", "unit": "rad"},
    {"name": "v.rate", "causality": "output", "unit": "rad/s"}, {"name": "v.x", "causality": "output", "unit": "m"}]})");
  const Result r = run("plot " + (dir / "results.csv").string() + " --deg");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string svg = read_text(dir / "plot.svg");
  EXPECT_TRUE(contains(svg, ">v.roll [deg]<")) << svg;
  EXPECT_TRUE(contains(svg, ">v.rate [deg/s]<")) << svg;
  EXPECT_TRUE(contains(svg, ">v.x [m]<")) << svg;
  EXPECT_TRUE(contains(svg, ">200<")) << "the axis ends at 200 deg\n" << svg;
  const Result radians = run("plot " + (dir / "results.csv").string());
  ASSERT_EQ(radians.exit_code, 0) << radians.output;
  EXPECT_TRUE(contains(read_text(dir / "plot.svg"), ">v.roll [rad]<"));
  // Without variables.json (a file from elsewhere) the plot works and says what it cannot know.
  fs::remove(dir / "variables.json");
  const Result bare = run("plot " + (dir / "results.csv").string());
  ASSERT_EQ(bare.exit_code, 0) << bare.output;
  EXPECT_TRUE(contains(bare.output, "no variables.json next to the CSV")) << bare.output;
  fs::remove_all(dir);
}

TEST(CliPlot, EventsAndCommandsAreMarkedAtTheirTimes) {
  // A run folder by hand: 0 to 10 s, two scenario events (one with a description) and two logged operator commands
  // from step 14 of 0.5 s (7 s). The plot is 960 wide with the time axis from x 90 to 940: x = 90 + 85 t.
  const fs::path dir = temp_dir("plot_events");
  write_text(dir / "results.csv", "time,push.y\n0,0\n5,1\n10,2\n");
  write_text(dir / "variables.json", R"({"columns": [{"name": "push.y", "causality": "output", "unit": "N"}]})");
  write_text(dir / "scenario.json", R"({"base_step_s": 0.5, "events": [
    {"time_s": 2, "set": "push.offset", "value": 1, "description": "push <on>"},
    {"time_s": 5, "set": "push.offset", "value": 0}]})");
  // The second command repeats the value: not a change, not marked.
  write_text(dir / "commands.jsonl", R"({"step":14,"variable":"push.offset","value":2,"source":"c1"})" "\n"
                                     R"({"step":15,"variable":"push.offset","value":2,"source":"c1"})" "\n");
  const Result r = run("plot " + (dir / "results.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "3 events and commands marked")) << r.output;
  const std::string svg = read_text(dir / "plot.svg");
  EXPECT_EQ(count_of(svg, "class='event-marker'"), 3u) << svg;
  for (const char* x : {"<line x1='260' x2='260'", "<line x1='515' x2='515'", "<line x1='685' x2='685'"}) {
    EXPECT_TRUE(contains(svg, x)) << x << "\n" << svg;
  }
  for (const char* label : {">push &lt;on&gt;<", ">push.offset = 0<", ">push.offset = 2 (c1)<", ">[N]<", ">time [s]<"}) {
    EXPECT_TRUE(contains(svg, label)) << label << "\n" << svg;
  }
  const Result without = run("plot " + (dir / "results.csv").string() + " --no-events");
  ASSERT_EQ(without.exit_code, 0) << without.output;
  EXPECT_EQ(count_of(read_text(dir / "plot.svg"), "event-marker"), 0u);
  fs::remove_all(dir);
}
