#include "sweep_box_plot.hpp"

#include <filesystem>

#include "plot_columns.hpp"

namespace marops::app {

namespace {

// Each box value times factor (> 0, so the order is kept).
plot::BoxSummary scaled(plot::BoxSummary b, double factor) {
  for (double* x : {&b.p25, &b.median, &b.p75, &b.whisker_low, &b.whisker_high}) *x *= factor;
  for (double& x : b.outliers) x *= factor;
  return b;
}

}  // namespace

plot::BoxPlot sweep_box_plot(const Sweep& sweep, const SweepDesign& design, const SweepLayout& layout,
                             const std::vector<CaseResult>& results) {
  plot::BoxPlot p;
  p.title = std::filesystem::path(sweep.file).filename().string();
  std::vector<double> factors;  // to the display unit, per variable
  for (std::size_t v = 0; v < layout.variables.size(); ++v) {
    const auto [unit, factor] = display_unit(v < layout.units.size() ? layout.units[v] : std::string(), true);
    p.panels.push_back(panel_title(layout.variables[v], unit));
    p.units.push_back(unit == "1" ? std::string() : unit);
    factors.push_back(factor);
  }
  const auto& cases = design.cases;
  if (sweep.plot.group_by) {
    const Factor& g = sweep.factors[*sweep.plot.group_by];
    p.group_caption = g.name;
    for (const auto& level : g.levels) p.groups.push_back(level.first);
  } else {  // no factors: one group per case
    p.group_caption = sweep.sampling ? "sample" : "case";
    if (!sweep.seeds.empty()) p.group_caption += "/seed";
    for (const auto& c : cases) p.groups.push_back(c.short_label);
  }
  // The colour classes: the combinations of the colour_by levels, the first factor varying slowest.
  p.colours = {""};
  for (std::size_t f : sweep.plot.colour_by) {
    const Factor& factor = sweep.factors[f];
    p.colour_caption += (p.colour_caption.empty() ? "" : ", ") + factor.name;
    std::vector<std::string> next;
    for (const auto& prefix : p.colours) {
      for (const auto& level : factor.levels) next.push_back(prefix + (prefix.empty() ? "" : ", ") + level.first);
    }
    p.colours = std::move(next);
  }
  for (std::size_t c = 0; c < cases.size(); ++c) {
    plot::BoxCase b;
    b.label = cases[c].label;
    b.group = sweep.plot.group_by ? cases[c].level_index[*sweep.plot.group_by] : c;
    for (std::size_t f : sweep.plot.colour_by) b.colour = b.colour * sweep.factors[f].levels.size() + cases[c].level_index[f];
    if (results[c].error.empty()) {
      for (std::size_t v = 0; v < results[c].boxes.size(); ++v) b.boxes.push_back(scaled(results[c].boxes[v], factors[v]));
    }
    p.cases.push_back(std::move(b));
  }
  return p;
}

void write_sweep_box_plot(const Sweep& sweep, const SweepDesign& design, const SweepLayout& layout,
                          const std::vector<CaseResult>& results, const std::string& svg_path) {
  plot::write_box_plot(sweep_box_plot(sweep, design, layout, results), svg_path);
}

}  // namespace marops::app
