#pragma once
// Time plots of recorded variables: one panel per variable, stacked, on a shared time axis (marops plot, run --plot),
// the run's events as vertical lines with a short label.
#include <string>
#include <vector>

namespace marops::app::plot {

// Something that happened at a time (an event of the scenario, an operator's command): a dashed vertical line across
// every panel, its label (cut to 40 characters; labels at the same time joined) along the line in the first panel,
// left out where it would overlap the previous label (closer than 12 px).
struct TimeMarker {
  double time_s = 0;
  std::string label;
};

struct TimeSeries {
  std::vector<double> time;                 // s, increasing
  std::vector<std::string> names;           // one per panel
  std::vector<std::vector<double>> values;  // [variable][sample]; non-finite samples are left out of the line
  std::vector<std::string> units;           // per panel, the y axis caption ("[deg]"); empty or missing: none
  std::vector<TimeMarker> markers;          // any order; those outside the time range are left out
};

// Writes the SVG with at most max_panels panels (the first variables); returns the number drawn. Throws marops::Error
// (config) when there are no samples, (io) when the file cannot be written.
int write_time_plot(const TimeSeries& data, const std::string& title, int max_panels, const std::string& svg_path);

}  // namespace marops::app::plot
