#pragma once
// An operability study's report.html (docs/campaigns.md, "Operability"): one self-contained page with the polar plot
// inlined, the tables of operability.csv, best_heading.csv and operability_evaluations.csv, the operation file's and
// the scenario file's text and the marops version.
#include <string>

#include "operability_file.hpp"

namespace marops::app {

// Reads the outputs from out_dir (written before by write_operability_outputs), writes out_dir/report.html.
// Throws Error(io) when a file cannot be read or written.
void write_operability_report(const Operation& op, const std::string& out_dir);

}  // namespace marops::app
