#pragma once
// `marops inspect SCENARIO [--json]`: every instance of a scenario with its variables and their values after the
// scenario's parameters; `marops types [TYPE...] [--json]`: every component type the simulator knows with its
// declared variables (name, causality, type, unit, start value, range, description), from the model registry.
#include <CLI/CLI.hpp>

namespace marops::app {
void add_inspect_command(CLI::App& app, int& exit_code);
void add_types_command(CLI::App& app, int& exit_code);
}  // namespace marops::app
