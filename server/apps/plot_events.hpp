#pragma once
// The events of a results folder as time markers for marops plot: the folder of a results.csv may hold the resolved
// scenario.json (marops run, --keep-runs and the server's run records write it), whose `events` are markers at their
// time_s labelled by their description or "variable = value", and commands.jsonl (the server's run records), whose
// operator commands are markers at the start of the step that applied them ("variable = value (source)"), those that
// change their variable's value only (a console streams its set-points at 50 Hz, the same value again and again).
#include <string>
#include <vector>

#include "plot/time_plot.hpp"

namespace marops::app {

// The markers of the folder (none when neither file is there); start_s is the time of step 0 (the CSV's first time).
// Throws marops::Error (config) naming the file for a malformed one.
std::vector<plot::TimeMarker> run_markers(const std::string& directory, double start_s);

}  // namespace marops::app
