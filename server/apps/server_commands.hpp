#pragma once
// Subcommands of the server side of `marops` (serve, console, replay). main.cpp calls add_server_commands once.
#include <CLI/CLI.hpp>

namespace marops::app {

// Adds the server's subcommands to app. Each subcommand's callback sets exit_code.
void add_server_commands(CLI::App& app, int& exit_code);

}  // namespace marops::app
