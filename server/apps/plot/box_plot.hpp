#pragma once
// Box plots of a sweep's statistics: one panel per variable, one box per case (marops sweep's boxplot.svg).
#include <string>
#include <vector>

namespace marops::app::plot {

// The five numbers a box shows: whiskers min and max, box p25 to p75, a line at the median.
struct BoxSummary {
  double min = 0, p25 = 0, median = 0, p75 = 0, max = 0;
};

// boxes[case][variable], an empty boxes[case] for a case that failed (drawn as "failed" in its place); case_labels
// name the boxes (under them, rotated), case_caption says what the labels are (the
// factor names). Throws marops::Error (io) when the file cannot be written.
void write_box_plot(const std::string& svg_path, const std::string& title, const std::string& case_caption,
                    const std::vector<std::string>& case_labels, const std::vector<std::string>& variable_names,
                    const std::vector<std::vector<BoxSummary>>& boxes);

}  // namespace marops::app::plot
