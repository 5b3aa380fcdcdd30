#include "plot/time_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "marops/core/error.hpp"
#include "plot/svg.hpp"

namespace marops::app::plot {

namespace {

constexpr std::size_t max_marker_label = 40;

std::string short_label(const std::string& label) {
  if (label.size() <= max_marker_label) return label;
  std::size_t cut = max_marker_label - 3;
  while (cut > 0 && (static_cast<unsigned char>(label[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 character
  return label.substr(0, cut) + "...";
}

// The markers inside [t0, t1] by time, the labels of equal times joined.
std::vector<TimeMarker> markers_in(std::vector<TimeMarker> markers, double t0, double t1) {
  std::stable_sort(markers.begin(), markers.end(), [](const TimeMarker& a, const TimeMarker& b) { return a.time_s < b.time_s; });
  std::vector<TimeMarker> out;
  for (auto& m : markers) {
    if (!(m.time_s >= t0 && m.time_s <= t1)) continue;
    if (!out.empty() && out.back().time_s == m.time_s) out.back().label += "; " + short_label(m.label);
    else out.push_back({m.time_s, short_label(m.label)});
  }
  return out;
}

}  // namespace

int write_time_plot(const TimeSeries& data, const std::string& title, int max_panels, const std::string& svg_path) {
  if (data.time.empty()) throw_config(svg_path + ": no samples to plot");
  const int panels = std::min<int>(static_cast<int>(data.names.size()), max_panels);
  const double width = 960, panel_h = 150, left = 90, right = 20, top = 40, gap = 36;
  const double height = top + panels * (panel_h + gap) + 20;
  const double t0 = data.time.front(), t1 = std::max(data.time.back(), t0 + 1e-9);
  SvgDocument svg(width, height);
  svg.text(left, 22, title, {{"font-size", 15.0}});
  const double plot_w = width - left - right;
  const std::vector<TimeMarker> markers = markers_in(data.markers, t0, t1);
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
    const std::size_t k = static_cast<std::size_t>(p);
    if (k < data.units.size() && !data.units[k].empty()) {
      const double ly = y_top + panel_h / 2;
      svg.text(28, ly, "[" + data.units[k] + "]",
               {{"text-anchor", "middle"}, {"transform", "rotate(-90 28 " + format_number(ly) + ")"}});
    }
    double labelled_x = -1e300;  // a label only where it does not overlap the previous one
    for (const auto& m : markers) {
      svg.element("line", {{"x1", X(m.time_s)}, {"x2", X(m.time_s)}, {"y1", y_top}, {"y2", y_top + panel_h},
                           {"stroke", "#d35400"}, {"stroke-dasharray", "4 3"}, {"class", "event-marker"}});
      if (p != 0 || X(m.time_s) - labelled_x < 12) continue;
      labelled_x = X(m.time_s);
      const std::string at = format_number(X(m.time_s) + 3) + " " + format_number(y_top + 4);
      svg.text(X(m.time_s) + 3, y_top + 4, m.label, {{"transform", "rotate(90 " + at + ")"}, {"font-size", 9.0},
                                                     {"fill", "#d35400"}, {"class", "event-label"}});
    }
  }
  svg.text(left + plot_w / 2, height - 4, "time [s]", {{"text-anchor", "middle"}});
  svg.save(svg_path);
  return panels;
}

}  // namespace marops::app::plot
