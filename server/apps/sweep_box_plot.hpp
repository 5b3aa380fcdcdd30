#pragma once
// A sweep's boxplot.svg (docs/campaigns.md, "Box plot"): the cases arranged as the sweep file's `plot` block says (the
// levels of group_by along the x axis, one colour per combination of the colour_by levels), one panel per statistics
// variable in its display unit (angles in degrees), Tukey's boxes from each case's samples over the window.
#include <string>
#include <vector>

#include "plot/box_plot.hpp"
#include "sweep_design.hpp"
#include "sweep_file.hpp"
#include "sweep_results.hpp"

namespace marops::app {

// The figure's content: groups, colours, panels and boxes (in display units) of the cases. Exposed for the tests.
plot::BoxPlot sweep_box_plot(const Sweep& sweep, const SweepDesign& design, const SweepLayout& layout,
                             const std::vector<CaseResult>& results);

// Writes sweep_box_plot(...) to svg_path. Throws Error(io) when it cannot.
void write_sweep_box_plot(const Sweep& sweep, const SweepDesign& design, const SweepLayout& layout,
                          const std::vector<CaseResult>& results, const std::string& svg_path);

}  // namespace marops::app
