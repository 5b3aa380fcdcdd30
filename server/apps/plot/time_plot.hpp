#pragma once
// Time plots of recorded variables: one panel per variable, stacked, on a shared time axis (marops plot, run --plot).
#include <string>
#include <vector>

namespace marops::app::plot {

struct TimeSeries {
  std::vector<double> time;                 // s, increasing
  std::vector<std::string> names;           // one per panel
  std::vector<std::vector<double>> values;  // [variable][sample]; non-finite samples are left out of the line
};

// Writes the SVG with at most max_panels panels (the first variables); returns the number drawn. Throws marops::Error
// (config) when there are no samples, (io) when the file cannot be written.
int write_time_plot(const TimeSeries& data, const std::string& title, int max_panels, const std::string& svg_path);

}  // namespace marops::app::plot
