// `marops operability` end to end (docs/campaigns.md, "Operability"): the example study of a lift over the side
// (scenarios/case_studies/operability_side_lift.json: 2 Tp x 4 headings x 2 seeds, 60 s runs), its table's shape and
// bracket, byte-identical outputs from two runs with different job counts, the polar plot read back by an XML parser,
// and a criterion on an unknown variable named by its JSON path.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "cli_support.hpp"

namespace marops::cli_test {
namespace {

namespace fs = std::filesystem;

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream fields(line);
    while (std::getline(fields, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

TEST(OperabilityCli, SideLiftExampleBracketsTheLimitDeterministically) {
  const fs::path dir = temp_dir("operability");
  const std::string example = source("scenarios/case_studies/operability_side_lift.json");
  const Result a = run("operability " + example + " --jobs 2 --out " + (dir / "a").string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  EXPECT_TRUE(contains(a.output, "[8/8] ")) << a.output;  // progress, point by point
  EXPECT_TRUE(contains(a.output, "best heading per Tp:")) << a.output;
  const Result b = run("operability " + example + " --jobs 1 --quiet --out " + (dir / "b").string());
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_EQ(b.output, "");
  for (const char* f : {"operability.csv", "operability_evaluations.csv", "best_heading.csv", "operability_polar.svg",
                        "report.html"}) {
    ASSERT_TRUE(fs::exists(dir / "a" / f)) << f;
    EXPECT_EQ(read_text(dir / "a" / f), read_text(dir / "b" / f)) << f << " differs between --jobs 2 and --jobs 1";
  }

  // report.html: the polar plot inlined, the three tables (a row per CSV line), the operation file, nothing external.
  const std::string html = read_text(dir / "a/report.html");
  const auto count = [&](const std::string& part) {
    std::size_t n = 0;
    for (auto p = html.find(part); p != std::string::npos; p = html.find(part, p + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<svg"), 1u);
  EXPECT_EQ(count("<table>"), 3u);
  std::size_t lines = 0;
  for (const char* f : {"operability.csv", "operability_evaluations.csv", "best_heading.csv"}) {
    lines += csv_rows(read_text(dir / "a" / f)).size();
    EXPECT_TRUE(contains(html, f)) << f;
  }
  EXPECT_EQ(count("<tr>"), lines);
  EXPECT_TRUE(contains(html, "&quot;criteria&quot;")) << "the operation file's text";
  EXPECT_TRUE(contains(html, "Limiting Hs against heading"));
  EXPECT_FALSE(contains(html, "http://"));
  EXPECT_FALSE(contains(html, "https://"));
  EXPECT_FALSE(contains(html, "<script"));

  const auto rows = csv_rows(read_text(dir / "a/operability.csv"));
  ASSERT_EQ(rows.size(), 9u);  // header + 2 Tp x 4 headings
  EXPECT_EQ(read_text(dir / "a/operability.csv").substr(0, read_text(dir / "a/operability.csv").find('\n')),
            "tp_s,heading_deg,outcome,limiting_hs_m,bracket_low_m,bracket_high_m,hs_seed_half_width_m,runs,failed_runs,"
            "limited_by,tip_heave_velocity.at_low,tip_heave_velocity.at_high,roll.at_low,roll.at_high,"
            "slack_margin.at_low,slack_margin.at_high");
  const double min_m = 0.25, max_m = 4.25, tolerance_m = 0.5;  // the example's hs_search
  std::size_t bracketed = 0;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    ASSERT_EQ(row.size(), rows[0].size()) << "row " << r;
    EXPECT_EQ(row[0], r <= 4 ? "6" : "9");
    const std::vector<std::string> headings = {"0", "90", "180", "270"};
    EXPECT_EQ(row[1], headings[(r - 1) % 4]);
    EXPECT_EQ(row[8], "0");  // no failed run
    if (row[2] != "bracketed") continue;
    ++bracketed;
    const double hs = std::stod(row[3]), low = std::stod(row[4]), high = std::stod(row[5]);
    EXPECT_EQ(hs, low);
    EXPECT_GE(low, min_m);
    EXPECT_LE(high, max_m);
    EXPECT_GT(high, low);
    EXPECT_LE(high - low, tolerance_m);
    EXPECT_FALSE(row[9].empty()) << "a bracketed limit names the criterion that limits it";
    // 2 seeds x (2 ends + 3 midpoints: ceil(log2(4 / 0.5)))
    EXPECT_EQ(row[7], "10");
  }
  EXPECT_GE(bracketed, 6u) << read_text(dir / "a/operability.csv");
  const auto best = csv_rows(read_text(dir / "a/best_heading.csv"));
  ASSERT_EQ(best.size(), 3u);
  EXPECT_EQ(best[0], (std::vector<std::string>{"tp_s", "best_heading_deg", "limiting_hs_m", "outcome"}));

  pugi::xml_document svg;
  ASSERT_TRUE(svg.load_file((dir / "a/operability_polar.svg").c_str())) << "operability_polar.svg is not well-formed XML";
  const pugi::xml_node root = svg.child("svg");
  ASSERT_TRUE(root);
  std::size_t curves = 0;
  for (const auto& n : root.children("polyline")) curves += std::string(n.attribute("points").value()).empty() ? 0 : 1;
  EXPECT_EQ(curves, 2u);  // one per Tp
  const auto has_text = [&](const std::string& t) {
    return static_cast<bool>(root.find_child([&](pugi::xml_node n) { return std::string(n.child_value()) == t; }));
  };
  EXPECT_TRUE(has_text("Tp 6 s"));
  EXPECT_TRUE(has_text("Tp 9 s"));
  EXPECT_TRUE(has_text("limiting Hs [m]"));
  EXPECT_TRUE(has_text("90\u00b0"));
  EXPECT_TRUE(has_text("1 m"));
  fs::remove_all(dir);
}

TEST(OperabilityCli, AnUnknownCriterionVariableIsNamedByItsPath) {
  const fs::path dir = temp_dir("operability_bad");
  write_text(dir / "op.json", R"({"scenario": ")" + source("scenarios/examples/vessel_beam_sea.json") + R"(",
    "duration_s": 5, "sea_state": {"hs": ["vesselModel.wave_height"], "tp": ["vesselModel.peak_period"],
    "heading": ["vesselModel.wave_direction"]}, "grid": {"tp_s": [8], "headings_deg": [90]}, "seeds": 1,
    "hs_search": {"min_m": 0.5, "max_m": 2, "tolerance_m": 0.5},
    "criteria": [{"name": "roll", "variable": "vesselModel.rolll", "statistic": "max", "at_most": 0.1}]})");
  const Result r = run("operability " + (dir / "op.json").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, (dir / "op.json").string() + ": /criteria/0/variable: ")) << r.output;
  EXPECT_TRUE(contains(r.output, "rolll")) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out/operability.csv"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace marops::cli_test
