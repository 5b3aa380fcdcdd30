#pragma once
// `marops plot RESULTS.csv [--columns PATTERN,...] [--out FILE.svg]`: time plots of recorded variables as a
// self-contained SVG (one panel per variable, shared time axis). No plotting library needed.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace marops::app {

void add_plot_command(CLI::App& app, int& exit_code);

// Writes the SVG; returns the number of panels. Throws marops::Error on a bad file or a pattern matching nothing.
int write_svg_plot(const std::string& csv_path, const std::vector<std::string>& column_patterns,
                   const std::string& svg_path, const std::string& title, int max_panels = 16);

}  // namespace marops::app
