#pragma once
// The one place where an error becomes an exit code: core/error.hpp has the policy, README.md's
// "Exit codes" the table. main.cpp runs clod through it, and the command tests do too.
#include <CLI/CLI.hpp>

namespace clod {

/// Parses `argv` and runs the chosen subcommand. Prints the error of a failed command to stderr
/// as "clod SUBCOMMAND: error: ..." and returns its exit code: 0 success, 1 the result failed
/// (ResultError), 2 bad input or usage (InputError, CLI11's parse errors, an unknown command),
/// 3 refused to protect existing data (RefusedError), 4 internal error (InternalError, out of
/// memory, any other exception).
int run_command_line(CLI::App& app, int argc, const char* const* argv);

}  // namespace clod
