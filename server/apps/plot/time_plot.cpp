#include "plot/time_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "marops/core/error.hpp"
#include "plot/svg.hpp"

namespace marops::app::plot {

int write_time_plot(const TimeSeries& data, const std::string& title, int max_panels, const std::string& svg_path) {
  if (data.time.empty()) throw_config(svg_path + ": no samples to plot");
  const int panels = std::min<int>(static_cast<int>(data.names.size()), max_panels);
  const double width = 960, panel_h = 150, left = 90, right = 20, top = 40, gap = 36;
  const double height = top + panels * (panel_h + gap) + 20;
  const double t0 = data.time.front(), t1 = std::max(data.time.back(), t0 + 1e-9);
  SvgDocument svg(width, height);
  svg.text(left, 22, title, {{"font-size", 15.0}});
  const double plot_w = width - left - right;
  // Down-sample to at most ~2 points per pixel column to keep the file small.
  const std::size_t stride = std::max<std::size_t>(1, data.time.size() / static_cast<std::size_t>(2 * plot_w));
  for (int p = 0; p < panels; ++p) {
    const auto& v = data.values[static_cast<std::size_t>(p)];
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (double x : v) {
      if (std::isfinite(x)) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    }
    if (!std::isfinite(lo)) lo = hi = 0;
    if (hi - lo < 1e-12 * std::max(1.0, std::fabs(hi))) {
      lo -= 0.5 * std::max(1e-9, std::fabs(lo));
      hi += 0.5 * std::max(1e-9, std::fabs(hi));
    }
    const double y_top = top + p * (panel_h + gap) + 14;
    auto X = [&](double time) { return left + (time - t0) / (t1 - t0) * plot_w; };
    auto Y = [&](double value) { return y_top + panel_h - (value - lo) / (hi - lo) * panel_h; };
    svg.text(left, y_top - 4, data.names[static_cast<std::size_t>(p)], {{"font-weight", "bold"}});
    svg.element("rect", {{"x", left}, {"y", y_top}, {"width", plot_w}, {"height", panel_h}, {"fill", "none"}, {"stroke", "#888"}});
    for (double y : ticks(lo, hi, 4)) {
      svg.element("line", {{"x1", left}, {"x2", left + plot_w}, {"y1", Y(y)}, {"y2", Y(y)}, {"stroke", "#eee"}});
      svg.text(left - 6, Y(y) + 4, tick_label(y), {{"text-anchor", "end"}});
    }
    for (double x : ticks(t0, t1, 8)) svg.text(X(x), y_top + panel_h + 13, tick_label(x), {{"text-anchor", "middle"}});
    std::vector<std::pair<double, double>> points;
    for (std::size_t i = 0; i < v.size(); i += stride) {
      if (std::isfinite(v[i])) points.emplace_back(X(data.time[i]), Y(v[i]));
    }
    svg.polyline(points, {{"stroke", "#1f5fa8"}, {"stroke-width", 1.2}});
  }
  svg.text(left + plot_w / 2, height - 4, "time [s]", {{"text-anchor", "middle"}});
  svg.save(svg_path);
  return panels;
}

}  // namespace marops::app::plot
