#include "plot/polar_plot.hpp"

#include <algorithm>
#include <cmath>

#include "marops/core/error.hpp"
#include "marops/core/math/constants.hpp"
#include "plot/svg.hpp"

namespace marops::app::plot {

namespace {

using math::pi;

double wrapped(double deg) {
  const double a = std::fmod(deg, 360.0);
  return a < 0 ? a + 360.0 : a;
}

}  // namespace

void write_polar_plot(const std::string& svg_path, const std::string& title, const std::string& angle_label,
                      const std::string& radial_label, const std::string& radial_unit, double radius_max,
                      const std::vector<PolarSeries>& series, const std::string& note) {
  if (!(radius_max > 0) || !std::isfinite(radius_max)) throw_config(svg_path + ": the polar plot needs a positive radius");
  const double cx = 300, cy = 310, outer = 220, width = 880, height = 600;
  const auto at = [&](double deg, double r) {
    const double a = wrapped(deg) * pi / 180.0, rr = std::clamp(r, 0.0, radius_max) / radius_max * outer;
    return std::pair{cx + rr * std::sin(a), cy - rr * std::cos(a)};
  };
  SvgDocument svg(width, height);
  svg.text(20, 24, title, {{"font-size", 15.0}});
  // Rings at the radial ticks, the outer one at radius_max; spokes every 30 degrees.
  for (double r : ticks(0, radius_max, 4)) {
    if (r <= 0) continue;
    svg.element("circle", {{"cx", cx}, {"cy", cy}, {"r", r / radius_max * outer}, {"fill", "none"}, {"stroke", "#ddd"}});
    svg.text(cx + 4, cy - r / radius_max * outer - 3, tick_label(r) + " " + radial_unit, {{"fill", "#555"}});
  }
  svg.element("circle", {{"cx", cx}, {"cy", cy}, {"r", outer}, {"fill", "none"}, {"stroke", "#888"}});
  for (int deg = 0; deg < 360; deg += 30) {
    const auto [x, y] = at(deg, radius_max);
    svg.element("line", {{"x1", cx}, {"y1", cy}, {"x2", x}, {"y2", y}, {"stroke", "#ddd"}});
    const double a = deg * pi / 180.0;
    svg.text(cx + (outer + 16) * std::sin(a), cy - (outer + 16) * std::cos(a) + 4, std::to_string(deg) + "\u00b0",
             {{"text-anchor", "middle"}});
  }
  const double ly = cy - outer / 2;
  svg.text(cx - 8, ly, radial_label, {{"text-anchor", "middle"}, {"fill", "#555"},
                                      {"transform", "rotate(-90 " + format_number(cx - 8) + " " + format_number(ly) + ")"}});
  svg.text(cx, cy + outer + 44, angle_label, {{"text-anchor", "middle"}});
  for (std::size_t s = 0; s < series.size(); ++s) {
    const char* colour = series_colour(s);
    std::vector<PolarPoint> points;
    for (const auto& p : series[s].points) {
      if (std::isfinite(p.radius) && std::isfinite(p.angle_deg)) points.push_back(p);
    }
    std::stable_sort(points.begin(), points.end(),
                     [](const PolarPoint& a, const PolarPoint& b) { return wrapped(a.angle_deg) < wrapped(b.angle_deg); });
    std::vector<std::pair<double, double>> line;
    for (const auto& p : points) line.push_back(at(p.angle_deg, p.radius));
    // Closed when the points go round: the gap across 360 is no wider than the widest gap between neighbours.
    if (points.size() >= 3) {
      double widest = 0;
      for (std::size_t k = 1; k < points.size(); ++k) {
        widest = std::max(widest, wrapped(points[k].angle_deg) - wrapped(points[k - 1].angle_deg));
      }
      const double across = wrapped(points.front().angle_deg) + 360.0 - wrapped(points.back().angle_deg);
      if (across <= widest + 1e-9) line.push_back(line.front());
    }
    svg.polyline(line, {{"stroke", colour}, {"stroke-width", 2.0}});
    for (std::size_t k = 0; k < points.size(); ++k) {
      svg.element("circle", {{"cx", line[k].first}, {"cy", line[k].second}, {"r", 4.0},
                             {"fill", points[k].open ? "white" : colour}, {"stroke", colour}, {"stroke-width", 1.5}});
    }
    const double legend_y = 70 + 18 * static_cast<double>(s);
    svg.element("line", {{"x1", 580.0}, {"x2", 604.0}, {"y1", legend_y - 4}, {"y2", legend_y - 4}, {"stroke", colour},
                         {"stroke-width", 2.0}});
    svg.element("circle", {{"cx", 592.0}, {"cy", legend_y - 4}, {"r", 4.0}, {"fill", colour}, {"stroke", colour}});
    svg.text(610, legend_y, series[s].name);
  }
  if (!note.empty()) {
    const double y = 70 + 18 * static_cast<double>(series.size()) + 10;
    svg.element("circle", {{"cx", 592.0}, {"cy", y - 4}, {"r", 4.0}, {"fill", "white"}, {"stroke", "#444"},
                           {"stroke-width", 1.5}});
    svg.text(610, y, note);
  }
  svg.save(svg_path);
}

}  // namespace marops::app::plot
