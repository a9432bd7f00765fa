#pragma once
// Subcommands of the clod executable; each registers itself on the CLI11 app.
#include <CLI/CLI.hpp>

namespace clod {

void register_run_command(CLI::App& app);
void register_validate_command(CLI::App& app);

}  // namespace clod
