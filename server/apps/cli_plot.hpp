#pragma once
// `marops plot RESULTS.csv [--columns PATTERN,...] [--max-panels N] [--deg] [--out FILE.svg]`: time plots of recorded
// variables as a self-contained SVG (one panel per variable, shared time axis, titles with units). The columns and
// units follow plot_columns.hpp (glob patterns plot outputs, not parameters or inputs); the run's events and commands
// are vertical lines (plot_events.hpp). No plotting library needed.
#include <CLI/CLI.hpp>
#include <cstddef>
#include <string>
#include <vector>

namespace marops::app {

void add_plot_command(CLI::App& app, int& exit_code);

struct PlotRequest {
  std::vector<std::string> patterns;  // names or glob patterns; empty: every column
  int max_panels = 16;
  bool degrees = false;  // angles (units starting with rad) in degrees
  bool events = true;    // the run's events and commands as vertical lines (plot_events.hpp)
  std::string title;
};

struct PlotReport {
  int panels = 0;
  std::size_t matched = 0;             // columns that matched (more than panels when the limit cut them)
  std::size_t not_outputs_skipped = 0;  // parameters and inputs a glob matched and left out
  std::size_t markers = 0;             // events and commands found next to the CSV (those in the time range are drawn)
  bool units_known = false;            // variables.json was found next to the CSV
};

// Writes the SVG. Throws marops::Error on a bad file or when no column is left to plot.
PlotReport write_svg_plot(const std::string& csv_path, const std::string& svg_path, const PlotRequest& request);

// What a user is told about a plot: "N panels", and when columns were left out, how many and why.
std::string describe_plot(const PlotReport& report);

}  // namespace marops::app
