#pragma once
// `marops operability OPERATION.json`: the limiting significant wave height of an operation per peak period and
// heading, by bisection over Hs with replications (docs/campaigns.md, "Operability").
#include <CLI/CLI.hpp>

namespace marops::app {

void add_operability_command(CLI::App& app, int& exit_code);

}  // namespace marops::app
