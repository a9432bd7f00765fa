#pragma once
// The clod program: every subcommand on one CLI11 app (main.cpp runs it with
// run_command_line, app/exit_status.hpp).
#include <CLI/CLI.hpp>

namespace clod {

/// Adds every subcommand of clod to `app`, with --version.
void register_commands(CLI::App& app);

}  // namespace clod
