#pragma once
// Polar plots: a radius against a direction, several labelled curves (marops operability's operability_polar.svg:
// the limiting significant wave height against the heading, one curve per peak period).
#include <string>
#include <vector>

namespace marops::app::plot {

struct PolarPoint {
  double angle_deg = 0;  // 0 at the top, increasing clockwise (a compass); any value, drawn modulo 360
  double radius = 0;     // >= 0; NaN leaves the point out
  bool open = false;     // drawn as an open marker (e.g. a value at the end of a search range)
};

struct PolarSeries {
  std::string name;  // legend entry
  std::vector<PolarPoint> points;  // joined in angle order; the curve closes when the points go round the circle
};

// Writes the SVG: rings at the radial ticks from 0 to radius_max labelled with radial_unit, spokes every 30 degrees
// labelled in degrees, angle_label and radial_label (with its unit) as axis captions, the curves and a legend
// (note, when not empty, under it). Throws marops::Error (config) when radius_max is not positive, (io) when the
// file cannot be written.
void write_polar_plot(const std::string& svg_path, const std::string& title, const std::string& angle_label,
                      const std::string& radial_label, const std::string& radial_unit, double radius_max,
                      const std::vector<PolarSeries>& series, const std::string& note);

}  // namespace marops::app::plot
