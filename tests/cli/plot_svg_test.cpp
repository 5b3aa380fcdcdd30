// The SVG plot module (server/apps/plot): escaping, and documents an XML parser (pugixml) reads back as written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <pugixml.hpp>

#include "marops/core/error.hpp"
#include "html_document.hpp"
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
  EXPECT_EQ(escape_xml("<&>\"'"), "&lt;&amp;&gt;&quot;&#39;");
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

// Tukey's box of a sample worked by hand: sorted -20 1 2 ... 10 30 (n = 12), ranks h = p (n - 1): p25 at 2.75 is
// 2 + 0.75 (3 - 2) = 2.75, the median 5.5, p75 at 8.25 is 8.25; IQR 5.5, fences 2.75 - 8.25 = -5.5 and 8.25 + 8.25 =
// 16.5: whiskers at 1 and 10, -20 and 30 beyond.
TEST(Svg, TukeyBoxWhiskersAndOutliersOfAHandComputedSample) {
  const BoxSummary b = tukey_box({7, 30, 1, 9, 2, 10, -20, 3, 8, 4, 6, 5}, 50);
  EXPECT_DOUBLE_EQ(b.p25, 2.75);
  EXPECT_DOUBLE_EQ(b.median, 5.5);
  EXPECT_DOUBLE_EQ(b.p75, 8.25);
  EXPECT_EQ(b.whisker_low, 1.0);
  EXPECT_EQ(b.whisker_high, 10.0);
  EXPECT_EQ(b.outliers, (std::vector<double>{-20, 30}));
  EXPECT_EQ(b.outliers_below, 1u);
  EXPECT_EQ(b.outliers_above, 1u);
  // A sample on a fence is inside: 16.5 is the high whisker, not an outlier.
  const BoxSummary on = tukey_box({7, 16.5, 1, 9, 2, 10, -20, 3, 8, 4, 6, 5}, 50);
  EXPECT_EQ(on.whisker_high, 16.5);
  EXPECT_EQ(on.outliers, (std::vector<double>{-20}));
  // One value: a box of no height, no outlier.
  const BoxSummary one = tukey_box({4}, 50);
  EXPECT_EQ(one.whisker_low, 4.0);
  EXPECT_EQ(one.whisker_high, 4.0);
  EXPECT_TRUE(one.outliers.empty());
}

TEST(Svg, TukeyBoxKeepsABoundedSpreadOfManyOutliers) {
  std::vector<double> v(1000, 0.0);  // quartiles 0, IQR 0: every non-zero sample is an outlier
  for (int k = 1; k <= 300; ++k) v.push_back(k);
  for (int k = 1; k <= 3; ++k) v.push_back(-k);
  const BoxSummary b = tukey_box(v, 10);
  EXPECT_EQ(b.whisker_low, 0.0);
  EXPECT_EQ(b.whisker_high, 0.0);
  EXPECT_EQ(b.outliers_below, 3u);
  EXPECT_EQ(b.outliers_above, 300u);
  ASSERT_EQ(b.outliers.size(), 3u + 10u);  // all three below, ten of the 300 above
  EXPECT_EQ(b.outliers[0], -3.0);
  EXPECT_EQ(b.outliers[3], 1.0);      // the one next to the whisker
  EXPECT_EQ(b.outliers.back(), 300.0);  // and the extreme
  EXPECT_TRUE(std::is_sorted(b.outliers.begin(), b.outliers.end()));
}

BoxPlot grouped_plot() {
  BoxPlot p;
  p.title = "sweep <a&b>.json";
  p.group_caption = "direction_deg";
  p.groups = {"0", "45", "90"};
  p.colour_caption = "sea_state";
  p.colours = {"slight", hostile};
  p.panels = {"roll [deg]", "pitch [deg]"};
  p.units = {"deg", "deg"};
  for (std::size_t g = 0; g < 3; ++g) {
    for (std::size_t c = 0; c < 2; ++c) {
      BoxCase bc;
      bc.label = "case " + std::to_string(g * 2 + c);
      bc.group = g;
      bc.colour = c;
      const BoxSummary b = tukey_box({7, 30, 1, 9, 2, 10, -20, 3, 8, 4, 6, 5}, 50);
      if (g * 2 + c != 3) bc.boxes = {b, b};  // case 3 failed
      p.cases.push_back(bc);
    }
  }
  return p;
}

TEST(Svg, BoxPlotHasTheGroupsTheColoursAndALegend) {
  const std::string path = ::testing::TempDir() + "marops_box_plot.svg";
  write_box_plot(grouped_plot(), path);
  const auto doc = parse_file(path);
  const auto root = doc.child("svg");
  EXPECT_EQ(std::string(root.child("text").child_value()), "sweep <a&b>.json");
  // Per panel the three group labels, in order.
  const auto labels = root.select_nodes("//text[@class='group-label']");
  ASSERT_EQ(labels.size(), 2u * 3u);
  EXPECT_EQ(std::string(labels[0].node().child_value()), "0");
  EXPECT_EQ(std::string(labels[2].node().child_value()), "90");
  // Five boxes per panel (one case failed), in two colours; a legend entry per colour with its label.
  const auto boxes = root.select_nodes("//rect[@class='box']");
  ASSERT_EQ(boxes.size(), 2u * 5u);
  std::set<std::string> fills;
  for (const auto& b : boxes) fills.insert(b.node().attribute("fill").value());
  EXPECT_EQ(fills.size(), 2u);
  const auto legend = root.select_nodes("//rect[@class='legend']");
  ASSERT_EQ(legend.size(), 2u);
  for (const auto& l : legend) EXPECT_EQ(fills.count(l.node().attribute("fill").value()), 1u);
  EXPECT_TRUE(root.find_child([](pugi::xml_node n) { return std::string(n.child_value()) == hostile; }));
  EXPECT_TRUE(root.find_child([](pugi::xml_node n) { return std::string(n.child_value()) == "sea_state"; }));
  EXPECT_EQ(root.select_nodes("//text[@class='failed']").size(), 2u);
  // Whiskers above and below each box, the two outliers of each.
  EXPECT_EQ(root.select_nodes("//line[@class='whisker']").size(), 2u * 5u * 2u);
  EXPECT_EQ(root.select_nodes("//circle[@class='outlier']").size(), 2u * 5u * 2u);
  // The boxes of a group sit left to right in case order, the groups too.
  double last = -1;
  for (std::size_t k = 0; k < 5; ++k) {
    const double x = boxes[k].node().attribute("x").as_double();
    EXPECT_GT(x, last);
    last = x;
  }
  std::remove(path.c_str());
}

// The whisker ends are drawn where the panel's scale puts them: the whisker lines end at the box and at the whisker
// values, and the outlier circles lie further out than the whisker ends.
TEST(Svg, BoxPlotDrawsWhiskersToTheirEndsAndOutliersBeyond) {
  BoxPlot p = grouped_plot();
  p.panels.resize(1);
  for (auto& c : p.cases) {
    if (!c.boxes.empty()) c.boxes.resize(1);
  }
  const auto doc = parse(([&] {
    const std::string path = ::testing::TempDir() + "marops_box_ends.svg";
    write_box_plot(p, path);
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    std::remove(path.c_str());
    return s.str();
  })());
  const auto root = doc.child("svg");
  const auto whiskers = root.select_nodes("//line[@class='whisker']");
  const auto box = root.select_nodes("//rect[@class='box']")[0].node();
  const double box_top = box.attribute("y").as_double(), box_bottom = box_top + box.attribute("height").as_double();
  const double low_end = whiskers[0].node().attribute("y1").as_double();  // at whisker_low = 1
  const double high_end = whiskers[1].node().attribute("y2").as_double();  // at whisker_high = 10
  EXPECT_NEAR(whiskers[0].node().attribute("y2").as_double(), box_bottom, 0.01);  // 6 significant digits
  EXPECT_NEAR(whiskers[1].node().attribute("y1").as_double(), box_top, 0.01);
  // Linear scale: (p25 - whisker_low) / (whisker_high - p75) = 1.75 / 1.75 in value, so equal lengths in pixels.
  EXPECT_NEAR(low_end - box_bottom, box_top - high_end, 0.01);
  const auto circles = root.select_nodes("//circle[@class='outlier']");
  ASSERT_EQ(circles.size(), 2u * 5u);
  EXPECT_GT(circles[0].node().attribute("cy").as_double(), low_end);   // -20: below (larger y)
  EXPECT_LT(circles[1].node().attribute("cy").as_double(), high_end);  // 30: above
}

TEST(Svg, TimePlotMarksEventsAtTheirTimes) {
  const std::string path = ::testing::TempDir() + "marops_time_markers.svg";
  TimeSeries t;
  for (int i = 0; i <= 100; ++i) t.time.push_back(0.1 * i);  // 0 to 10 s
  t.names = {"a [m]", "b [deg]"};
  t.units = {"m", "deg"};
  t.values = {std::vector<double>(101, 1.0), std::vector<double>(101, 2.0)};
  t.markers = {{5.0, "slew stop"}, {2.0, hostile}, {2.0, "DP on"}, {12.0, "after the end"}};
  write_time_plot(t, "events", 16, path);
  const auto doc = parse_file(path);
  const auto root = doc.child("svg");
  // width 960, left 90, right 20: x = 90 + t / 10 * 850; one line per panel and time (equal times share one).
  const auto lines = root.select_nodes("//line[@class='event-marker']");
  ASSERT_EQ(lines.size(), 2u * 2u);
  std::multiset<double> xs;
  for (const auto& l : lines) {
    EXPECT_EQ(l.node().attribute("x1").as_double(), l.node().attribute("x2").as_double());
    xs.insert(l.node().attribute("x1").as_double());
  }
  EXPECT_EQ(xs, (std::multiset<double>{260, 260, 515, 515}));
  const auto labels = root.select_nodes("//text[@class='event-label']");
  ASSERT_EQ(labels.size(), 2u);  // in the first panel only
  EXPECT_EQ(std::string(labels[0].node().child_value()), hostile.substr(0, 37) + "...; DP on");
  EXPECT_EQ(std::string(labels[1].node().child_value()), "slew stop");
  EXPECT_TRUE(root.find_child([](pugi::xml_node n) { return std::string(n.child_value()) == "[deg]"; }));
  EXPECT_TRUE(root.find_child([](pugi::xml_node n) { return std::string(n.child_value()) == "time [s]"; }));
  std::remove(path.c_str());
}

TEST(Html, EscapesAHostileNameEverywhere) {
  EXPECT_EQ(marops::app::escape_html(hostile),
            "a&lt;b &amp; c&gt;d &quot;quoted&quot; &#39;single&#39; &lt;/text&gt;&lt;script&gt;x&lt;/script&gt;");
  marops::app::HtmlDocument page(hostile);
  page.heading(hostile);
  page.paragraph(hostile);
  page.preformatted(hostile);
  page.table({{"name", hostile}, {"1.5", hostile}});
  const std::string html = page.str();
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("'single'"), std::string::npos);
  std::size_t escaped = 0;
  for (std::size_t at = html.find(marops::app::escape_html(hostile)); at != std::string::npos;
       at = html.find(marops::app::escape_html(hostile), at + 1)) {
    ++escaped;
  }
  EXPECT_EQ(escaped, 2u + 3u + 2u);  // title and h1, h2, p, pre, two cells
  EXPECT_NE(html.find("<td class='n'>1.5</td>"), std::string::npos);
}

TEST(Html, InlinesSvgWithoutItsNamespaceAndParsesCsv) {
  SvgDocument svg(10, 10);
  svg.text(1, 2, hostile);
  marops::app::HtmlDocument page("figure");
  page.svg(svg.str());
  const std::string html = page.str();
  EXPECT_EQ(html.find("http"), std::string::npos);
  EXPECT_NE(html.find("<svg width='10'"), std::string::npos);
  EXPECT_NE(html.find(escape_xml(hostile)), std::string::npos);
  const auto rows = marops::app::parse_csv("a,b,c\n1,,\"x, \"\"y\"\"\"\n");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1], (std::vector<std::string>{"1", "", "x, \"y\""}));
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
