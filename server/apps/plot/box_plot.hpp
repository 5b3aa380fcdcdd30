#pragma once
// Box plots of a sweep's statistics (marops sweep's boxplot.svg, docs/campaigns.md "Box plot"): one panel per variable;
// along the x axis the groups (the levels of one factor), in each group one box per case, coloured by its colour
// class (the levels of the other factors) with a legend. Tukey's boxes: p25 to p75, a line at the median, whiskers
// to the furthest sample within 1.5 IQR of the box, the samples beyond drawn as points.
#include <cstddef>
#include <string>
#include <vector>

namespace marops::app::plot {

// One box: the quartiles, the whisker ends (the smallest sample >= p25 - 1.5 IQR, the largest <= p75 + 1.5 IQR) and
// the outliers beyond them (possibly a subsample, see outliers_below/above for the counts of all of them).
struct BoxSummary {
  double p25 = 0, median = 0, p75 = 0, whisker_low = 0, whisker_high = 0;
  std::vector<double> outliers;  // ascending
  std::size_t outliers_below = 0, outliers_above = 0;  // all the samples beyond each whisker
};

// A box's five numbers and outliers from samples (n >= 1), the quartiles by the project's percentile definition
// (math::percentile_of_sorted, as the sweep's p25/median/p75 columns). When more than max_outliers_per_side samples
// lie beyond a whisker, that side keeps max_outliers_per_side of them at evenly spaced ranks, always the one next to
// the whisker and the extreme (so min and max stay exact); max_outliers_per_side >= 2.
BoxSummary tukey_box(std::vector<double> samples, std::size_t max_outliers_per_side);

struct BoxCase {
  std::string label;              // the case, in the SVG's <title> of its box
  std::size_t group = 0;          // index into BoxPlot::groups
  std::size_t colour = 0;         // index into BoxPlot::colours
  std::vector<BoxSummary> boxes;  // one per variable; empty for a case that failed (drawn as "failed" in its place)
};

struct BoxPlot {
  std::string title;
  std::string group_caption;   // what the groups are (the factor's name), under the x axis
  std::vector<std::string> groups;
  std::string colour_caption;  // what the colours are (the factors' names), the legend's title
  std::vector<std::string> colours;  // legend entries; one colour class draws no legend
  std::vector<std::string> panels;   // one per variable: its name and display unit, "roll [deg]"
  std::vector<std::string> units;    // per panel, the y axis caption ("deg"); empty or missing: none
  std::vector<BoxCase> cases;        // in drawing order within each group
};

// Writes the SVG. Throws marops::Error (io) when the file cannot be written.
void write_box_plot(const BoxPlot& plot, const std::string& svg_path);

}  // namespace marops::app::plot
