#pragma once
// A sweep's report.html (docs/campaigns.md, "Outputs"): one self-contained page with the box plot inlined, the tables
// of sweep.csv and sweep_seeds.csv, the sweep file's and the scenario file's text and the marops version.
#include <string>

#include "sweep_file.hpp"

namespace marops::app {

// Reads sweep.csv (and sweep_seeds.csv when there) from out_dir and box_svg (none when empty), writes report_path.
// Throws Error(io) when a file cannot be read or written.
void write_sweep_report(const Sweep& sweep, const std::string& out_dir, const std::string& box_svg,
                        const std::string& report_path);

}  // namespace marops::app
