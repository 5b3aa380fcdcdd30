#include "plot/line_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "marops/core/error.hpp"
#include "plot/svg.hpp"

namespace marops::app::plot {

void write_line_plot(const std::vector<LinePanel>& panels, const std::string& title, const std::string& x_label,
                     const std::string& svg_path) {
  if (panels.empty()) throw_config(svg_path + ": no panels to plot");
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0;
  for (const auto& p : panels) {
    for (const auto& s : p.series) {
      for (double x : s.x) {
        if (std::isfinite(x)) x0 = std::min(x0, x), x1 = std::max(x1, x);
      }
    }
  }
  if (!std::isfinite(x0)) throw_config(svg_path + ": no finite points to plot");
  if (x1 - x0 < 1e-12) x1 = x0 + 1.0;
  const double width = 960, panel_h = 170, left = 100, right = 170, top = 40, gap = 52;
  const double height = top + static_cast<double>(panels.size()) * (panel_h + gap) + 10;
  const double plot_w = width - left - right;
  SvgDocument svg(width, height);
  svg.text(left, 22, title, {{"font-size", 15.0}});
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const LinePanel& p = panels[k];
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& s : p.series) {
      for (double y : s.y) {
        if (std::isfinite(y)) lo = std::min(lo, y), hi = std::max(hi, y);
      }
    }
    if (!std::isfinite(lo)) lo = hi = 0;
    if (hi - lo < 1e-12 * std::max(1.0, std::fabs(hi))) {
      lo -= 0.5 * std::max(1e-9, std::fabs(lo));
      hi += 0.5 * std::max(1e-9, std::fabs(hi));
    }
    const double y_top = top + static_cast<double>(k) * (panel_h + gap) + 14;
    auto X = [&](double x) { return left + (x - x0) / (x1 - x0) * plot_w; };
    auto Y = [&](double y) { return y_top + panel_h - (y - lo) / (hi - lo) * panel_h; };
    svg.text(left, y_top - 4, p.title, {{"font-weight", "bold"}});
    svg.element(
        "rect",
        {{"x", left}, {"y", y_top}, {"width", plot_w}, {"height", panel_h}, {"fill", "none"}, {"stroke", "#888"}});
    for (double y : ticks(lo, hi, 4)) {
      svg.element("line", {{"x1", left}, {"x2", left + plot_w}, {"y1", Y(y)}, {"y2", Y(y)}, {"stroke", "#eee"}});
      svg.text(left - 6, Y(y) + 4, tick_label(y), {{"text-anchor", "end"}});
    }
    for (double x : ticks(x0, x1, 8)) svg.text(X(x), y_top + panel_h + 13, tick_label(x), {{"text-anchor", "middle"}});
    svg.text(left + plot_w / 2, y_top + panel_h + 28, x_label, {{"text-anchor", "middle"}});
    const double ly = y_top + panel_h / 2;
    svg.text(18, ly, p.y_label, {{"text-anchor", "middle"}, {"transform", "rotate(-90 18 " + format_number(ly) + ")"}});
    for (std::size_t s = 0; s < p.series.size(); ++s) {
      const LineSeries& line = p.series[s];
      const char* colour = series_colour(s);
      std::vector<std::pair<double, double>> points;
      for (std::size_t i = 0; i < std::min(line.x.size(), line.y.size()); ++i) {
        if (std::isfinite(line.x[i]) && std::isfinite(line.y[i])) points.emplace_back(X(line.x[i]), Y(line.y[i]));
      }
      if (line.dashed) {
        svg.polyline(points, {{"stroke", colour}, {"stroke-width", 1.2}, {"stroke-dasharray", "5 3"}});
      } else {
        svg.polyline(points, {{"stroke", colour}, {"stroke-width", 1.2}});
      }
      const double legend_y = y_top + 12 + 14 * static_cast<double>(s);
      svg.element("line", {{"x1", left + plot_w + 10},
                           {"x2", left + plot_w + 30},
                           {"y1", legend_y - 4},
                           {"y2", legend_y - 4},
                           {"stroke", colour},
                           {"stroke-width", 2.0}});
      svg.text(left + plot_w + 34, legend_y, line.name);
    }
  }
  svg.save(svg_path);
}

}  // namespace marops::app::plot
