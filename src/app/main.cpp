// clod: one executable, one subcommand per job. `clod --help` lists them; the exit codes are
// the same for every subcommand (README.md, "Exit codes").
#include "app/command_line.hpp"
#include "app/exit_status.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Clod: discrete element simulation of soil-tool interaction"};
  clod::register_commands(app);
  return clod::run_command_line(app, argc, argv);
}
