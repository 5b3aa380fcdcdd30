// The SVG plot module (server/apps/plot): escaping, and documents an XML parser (pugixml) reads back as written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <pugixml.hpp>

#include "marops/core/error.hpp"
#include "plot/box_plot.hpp"
#include "plot/line_plot.hpp"
#include "plot/svg.hpp"
#include "plot/time_plot.hpp"

namespace {

using namespace marops::app::plot;

const std::string hostile = "a<b & c>d \"quoted\" 'single' </text><script>x</script>";

pugi::xml_document parse(const std::string& text) {
  pugi::xml_document doc;
  const auto result = doc.load_string(text.c_str());
  EXPECT_TRUE(result) << result.description() << " at offset " << result.offset;
  return doc;
}

pugi::xml_document parse_file(const std::string& path) {
  pugi::xml_document doc;
  const auto result = doc.load_file(path.c_str());
  EXPECT_TRUE(result) << path << ": " << result.description() << " at offset " << result.offset;
  return doc;
}

std::size_t count(const pugi::xml_node& root, const char* tag) {
  return root.select_nodes((std::string("//") + tag).c_str()).size();
}

TEST(Svg, EscapesTheFiveXmlCharacters) {
  EXPECT_EQ(escape_xml("plain text 1.5 [m/s]"), "plain text 1.5 [m/s]");
  EXPECT_EQ(escape_xml("<&>\"'"), "&lt;&amp;&gt;&quot;&apos;");
  EXPECT_EQ(escape_xml("&amp;"), "&amp;amp;");  // already-escaped text is escaped again: what was given is shown
}

TEST(Svg, TextAndAttributesReadBackAsGiven) {
  SvgDocument svg(100, 50);
  svg.text(10, 20, hostile, {{"font-weight", "bold"}, {"data-note", hostile}});
  svg.element("rect", {{"x", 1.5}, {"y", 2.0}, {"width", 3.0}, {"height", 4.0}, {"fill", "none"}});
  svg.polyline({{0.0, 1.0}, {2.0, 3.0}}, {{"stroke", "#1f5fa8"}});
  const auto doc = parse(svg.str());
  const auto root = doc.child("svg");
  ASSERT_TRUE(root);
  EXPECT_STREQ(root.attribute("xmlns").value(), "http://www.w3.org/2000/svg");
  EXPECT_STREQ(root.attribute("width").value(), "100");
  const auto text = root.child("text");
  EXPECT_EQ(std::string(text.child_value()), hostile);
  EXPECT_EQ(std::string(text.attribute("data-note").value()), hostile);
  EXPECT_EQ(count(root, "script"), 0u);  // no markup leaked out of the text
  EXPECT_STREQ(root.find_child_by_attribute("rect", "fill", "none").attribute("x").value(), "1.5");
  EXPECT_STREQ(root.child("polyline").attribute("points").value(), "0,1 2,3 ");
}

TEST(Svg, Ticks) {
  EXPECT_EQ(tick_step(10.0, 5), 2.0);
  EXPECT_EQ(tick_step(0.7, 4), 0.2);
  EXPECT_EQ(tick_step(0.0, 4), 1.0);
  const auto t = ticks(-0.3, 1.05, 4);
  ASSERT_FALSE(t.empty());
  EXPECT_NEAR(t.front(), -0.2, 1e-12);
  EXPECT_LE(t.back(), 1.05);
  // A span tiny against the magnitude: the step is below the spacing of doubles there, yet the list stays bounded.
  EXPECT_LE(ticks(1e15, 1e15 + 1e-3, 4).size(), 17u);
  EXPECT_EQ(tick_label(1e-15), "0");
  EXPECT_EQ(tick_label(1234.567), "1235");
}

TEST(Svg, TimePlotIsWellFormedWithAnyNames) {
  TimeSeries data;
  data.time = {0.0, 0.5, 1.0, 1.5};
  data.names = {"crane.a<b>", "x&y"};
  data.values = {{0.0, 1.0, 0.5, -1.0}, {2.0, 2.0, std::nan(""), 2.0}};
  const std::string path = ::testing::TempDir() + "marops_time_plot.svg";
  EXPECT_EQ(write_time_plot(data, "title \"<run>\" & co", 16, path), 2);
  const auto doc = parse_file(path);
  const auto root = doc.child("svg");
  EXPECT_EQ(count(root, "polyline"), 2u);
  EXPECT_EQ(std::string(root.child("text").child_value()), "title \"<run>\" & co");
  EXPECT_TRUE(root.find_child([](pugi::xml_node n) { return std::string(n.child_value()) == "crane.a<b>"; }));
  // The non-finite sample is left out of the second line: 3 points.
  const auto second = root.select_nodes("//polyline")[1].node();
  const std::string points = second.attribute("points").value();
  EXPECT_EQ(std::count(points.begin(), points.end(), ','), 3);
  std::remove(path.c_str());
}

TEST(Svg, BoxPlotIsWellFormedAndEscapesLabels) {
  const std::string path = ::testing::TempDir() + "marops_box_plot.svg";
  const std::vector<std::vector<BoxSummary>> boxes = {{{0, 1, 2, 3, 4}}, {{1, 2, 2.5, 3, 5}}};
  write_box_plot(path, "sweep <a&b>.json", "sea/heading", {"slight/<45>", "rough&90"}, {"vessel.roll"}, boxes);
  const auto doc = parse_file(path);
  const auto root = doc.child("svg");
  EXPECT_EQ(std::string(root.child("text").child_value()), "sweep <a&b>.json");
  EXPECT_TRUE(root.find_child([](pugi::xml_node n) { return std::string(n.child_value()) == "slight/<45>"; }));
  EXPECT_TRUE(root.find_child([](pugi::xml_node n) { return std::string(n.child_value()) == "rough&90"; }));
  // Per case: a whisker line, a box and a median line; plus the background and the panel frame.
  EXPECT_EQ(count(root, "rect"), 2u + 2u);
  EXPECT_EQ(count(root, "line"), 4u);
  std::remove(path.c_str());
}

}  // namespace

TEST(Svg, LinePlotHasOnePolylinePerSeriesAndUnitLabels) {
  std::vector<LinePanel> panels(2);
  panels[0] = {"A33 (heave-heave)", "A33 [kg]", {{"A33(w)", {0.2, 1.0, 3.0}, {5e5, 4e5, 6e5}, false},
                                                 {"A(inf)", {0.2, 3.0}, {7e5, 7e5}, true}}};
  panels[1] = {hostile, "B33 [kg/s]", {{hostile, {0.2, 1.0, 3.0}, {0.0, 2e5, std::nan("")}, false}}};
  const std::string path = ::testing::TempDir() + "line_plot.svg";
  write_line_plot(panels, "title", "wave frequency w [rad/s]", path);
  const auto doc = parse_file(path);
  EXPECT_EQ(count(doc, "polyline"), 3u);
  std::size_t x_labels = 0, units = 0, hostile_texts = 0;
  for (const auto& t : doc.select_nodes("//text")) {
    const std::string s = t.node().child_value();
    x_labels += s == "wave frequency w [rad/s]";
    units += s == "A33 [kg]" || s == "B33 [kg/s]";
    hostile_texts += s == hostile;
  }
  EXPECT_EQ(x_labels, 2u);
  EXPECT_EQ(units, 2u);
  EXPECT_EQ(hostile_texts, 2u);  // panel title and legend, escaped and read back as given
  std::remove(path.c_str());
  EXPECT_THROW(write_line_plot({}, "t", "x", path), marops::Error);
}
