#include "plot/box_plot.hpp"

#include <algorithm>
#include <cmath>

#include "marops/core/math/percentile.hpp"
#include "plot/svg.hpp"

namespace marops::app::plot {

namespace {

// Keeps at most n of the sorted values [first, last), at evenly spaced ranks with both ends.
void keep_spread(std::vector<double>::const_iterator first, std::vector<double>::const_iterator last, std::size_t n,
                 std::vector<double>& out) {
  const auto count = static_cast<std::size_t>(last - first);
  if (count <= n) {
    out.insert(out.end(), first, last);
    return;
  }
  for (std::size_t k = 0; k < n; ++k) out.push_back(first[static_cast<std::ptrdiff_t>(k * (count - 1) / (n - 1))]);
}

}  // namespace

BoxSummary tukey_box(std::vector<double> v, std::size_t max_outliers_per_side) {
  std::sort(v.begin(), v.end());
  BoxSummary b;
  b.p25 = math::percentile_of_sorted(v, 0.25);
  b.median = math::percentile_of_sorted(v, 0.5);
  b.p75 = math::percentile_of_sorted(v, 0.75);
  const double reach = 1.5 * (b.p75 - b.p25);
  const auto low = std::lower_bound(v.begin(), v.end(), b.p25 - reach);   // the first sample within reach
  const auto high = std::upper_bound(v.begin(), v.end(), b.p75 + reach);  // one past the last within reach
  b.whisker_low = *low;  // p25 itself is within reach and lies between two samples, so low < high
  b.whisker_high = *(high - 1);
  b.outliers_below = static_cast<std::size_t>(low - v.begin());
  b.outliers_above = static_cast<std::size_t>(v.end() - high);
  const std::size_t n = std::max<std::size_t>(2, max_outliers_per_side);
  keep_spread(v.cbegin(), std::vector<double>::const_iterator(low), n, b.outliers);
  keep_spread(std::vector<double>::const_iterator(high), v.cend(), n, b.outliers);
  return b;
}

void write_box_plot(const BoxPlot& p, const std::string& svg_path) {
  const double box_w = 14, box_gap = 4, group_gap = 26, left = 80, top = 40, panel_h = 260, bottom = 70;
  const double legend_w = p.colours.size() > 1 ? 190 : 20;
  // The x of each case's box: the groups in order, the cases of a group side by side.
  std::vector<double> x_of(p.cases.size());
  std::vector<double> group_mid(p.groups.size(), 0);
  double x = left + group_gap / 2;
  for (std::size_t g = 0; g < p.groups.size(); ++g) {
    const double start = x;
    for (std::size_t c = 0; c < p.cases.size(); ++c) {
      if (p.cases[c].group != g) continue;
      x_of[c] = x;
      x += box_w + box_gap;
    }
    group_mid[g] = (start + x - box_gap) / 2;
    x += group_gap - box_gap;
  }
  double plot_right = x + group_gap / 2 - box_gap;
  for (const auto& t : p.panels) plot_right = std::max(plot_right, left + 6.5 * static_cast<double>(t.size()));
  const double width = plot_right + legend_w;
  const double height = top + static_cast<double>(p.panels.size()) * (panel_h + bottom);
  SvgDocument svg(width, height);
  svg.text(left, 22, p.title, {{"font-size", 15.0}});
  for (std::size_t v = 0; v < p.panels.size(); ++v) {
    double lo = 1e300, hi = -1e300;
    for (const auto& c : p.cases) {
      if (c.boxes.empty()) continue;  // a failed case
      const BoxSummary& b = c.boxes[v];
      lo = std::min({lo, b.whisker_low, b.outliers.empty() ? lo : b.outliers.front()});
      hi = std::max({hi, b.whisker_high, b.outliers.empty() ? hi : b.outliers.back()});
    }
    if (!(hi >= lo)) lo = hi = 0;  // every case failed
    if (!(hi > lo)) {
      lo -= 1;
      hi += 1;
    }
    const double pad = 0.04 * (hi - lo);
    lo -= pad;
    hi += pad;
    const double y0 = top + static_cast<double>(v) * (panel_h + bottom) + 14;
    auto Y = [&](double y) { return y0 + panel_h - (y - lo) / (hi - lo) * panel_h; };
    svg.text(left, y0 - 4, p.panels[v], {{"font-weight", "bold"}});
    svg.element("rect", {{"x", left}, {"y", y0}, {"width", plot_right - left}, {"height", panel_h}, {"fill", "none"},
                         {"stroke", "#888"}});
    for (double y : ticks(lo, hi, 5)) {
      svg.element("line", {{"x1", left}, {"x2", plot_right}, {"y1", Y(y)}, {"y2", Y(y)}, {"stroke", "#eee"}});
      svg.text(left - 6, Y(y) + 4, tick_label(y), {{"text-anchor", "end"}});
    }
    const double ly = y0 + panel_h / 2;
    if (v < p.units.size() && !p.units[v].empty()) {
      svg.text(30, ly, "[" + p.units[v] + "]", {{"text-anchor", "middle"}, {"transform", "rotate(-90 30 " + format_number(ly) + ")"}});
    }
    for (std::size_t g = 0; g < p.groups.size(); ++g) {
      svg.text(group_mid[g], y0 + panel_h + 16, p.groups[g], {{"text-anchor", "middle"}, {"class", "group-label"}});
    }
    svg.text((left + plot_right) / 2, y0 + panel_h + 36, p.group_caption, {{"text-anchor", "middle"}});
    svg.text(left, y0 + panel_h + 54, "box p25 to p75, line at the median, whiskers to the furthest sample within 1.5 IQR, "
                                      "points beyond",
             {{"fill", "#555"}, {"font-size", 10.0}});
    for (std::size_t c = 0; c < p.cases.size(); ++c) {
      const BoxCase& bc = p.cases[c];
      const double xl = x_of[c], xm = xl + box_w / 2;
      if (bc.boxes.empty()) {
        svg.text(0, 0, "failed: " + bc.label,
                 {{"transform", "translate(" + format_number(xm + 4) + "," + format_number(y0 + panel_h - 6) + ") rotate(-90)"},
                  {"fill", "#c0392b"}, {"class", "failed"}});
        continue;
      }
      const BoxSummary& b = bc.boxes[v];
      const char* colour = series_colour(bc.colour);
      svg.element("line", {{"x1", xm}, {"x2", xm}, {"y1", Y(b.whisker_low)}, {"y2", Y(b.p25)}, {"stroke", "#444"},
                           {"class", "whisker"}});
      svg.element("line", {{"x1", xm}, {"x2", xm}, {"y1", Y(b.p75)}, {"y2", Y(b.whisker_high)}, {"stroke", "#444"},
                           {"class", "whisker"}});
      for (double w : {b.whisker_low, b.whisker_high}) {
        svg.element("line", {{"x1", xl + 3}, {"x2", xl + box_w - 3}, {"y1", Y(w)}, {"y2", Y(w)}, {"stroke", "#444"}});
      }
      svg.element("rect", {{"x", xl}, {"y", Y(b.p75)}, {"width", box_w}, {"height", std::max(1.0, Y(b.p25) - Y(b.p75))},
                           {"fill", colour}, {"fill-opacity", 0.45}, {"stroke", colour}, {"class", "box"},
                           {"data-case", bc.label}, {"data-outliers-below", static_cast<double>(b.outliers_below)},
                           {"data-outliers-above", static_cast<double>(b.outliers_above)}});
      svg.element("line", {{"x1", xl}, {"x2", xl + box_w}, {"y1", Y(b.median)}, {"y2", Y(b.median)}, {"stroke", "#222"},
                           {"stroke-width", 2.0}});
      for (double o : b.outliers) {
        svg.element("circle", {{"cx", xm}, {"cy", Y(o)}, {"r", 2.2}, {"fill", "none"}, {"stroke", colour},
                               {"class", "outlier"}});
      }
    }
  }
  if (p.colours.size() > 1) {
    const double lx = plot_right + 14;
    svg.text(lx, top + 30, p.colour_caption, {{"font-weight", "bold"}});
    for (std::size_t k = 0; k < p.colours.size(); ++k) {
      const double y = top + 48 + 18 * static_cast<double>(k);
      svg.element("rect", {{"x", lx}, {"y", y - 10}, {"width", 14.0}, {"height", 12.0}, {"fill", series_colour(k)},
                           {"fill-opacity", 0.45}, {"stroke", series_colour(k)}, {"class", "legend"}});
      svg.text(lx + 20, y, p.colours[k]);
    }
  }
  svg.save(svg_path);
}

}  // namespace marops::app::plot
