#pragma once
// Line plots against a shared x quantity: stacked panels, several labelled series each, axis labels with units
// (marops hydro --plot: added mass, damping, excitation and RAOs against frequency).
#include <string>
#include <vector>

namespace marops::app::plot {

struct LineSeries {
  std::string name;  // legend entry
  std::vector<double> x, y;
  bool dashed = false;
};

struct LinePanel {
  std::string title;
  std::string y_label;  // with its unit, e.g. "A33 [kg]"
  std::vector<LineSeries> series;
};

// Writes the SVG: one panel per entry, x_label (with its unit) under every panel. Throws marops::Error (config) when
// there is no panel or no finite point, (io) when the file cannot be written.
void write_line_plot(const std::vector<LinePanel>& panels, const std::string& title, const std::string& x_label,
                     const std::string& svg_path);

}  // namespace marops::app::plot
