// clod: one executable, one subcommand per job. `clod --help` lists them.
#include <CLI/CLI.hpp>

#include <cstdio>

#include "app/cmd_density.hpp"
#include "app/cmd_holeform.hpp"
#include "app/cmd_report.hpp"
#include "app/cmd_repose.hpp"
#include "app/cmd_shape.hpp"
#include "app/commands.hpp"
#include "version.hpp"
#ifdef CLOD_HAVE_DOE
#include "app/cmd_doe.hpp"
#endif
#ifdef CLOD_HAVE_CALIBRATE
#include "app/cmd_calibrate.hpp"
#endif

int main(int argc, char** argv) {
  CLI::App app{"Clod: discrete element simulation of soil-tool interaction"};
  app.require_subcommand(1);
  app.set_version_flag("--version",
                       "clod " + std::string(clod::kVersion) + " (" + clod::kGitRevision + ")");
  clod::register_run_command(app);
  clod::register_validate_command(app);
  clod::register_shape_command(app);
  clod::register_repose_command(app);
  clod::register_density_command(app);
  clod::register_holeform_command(app);
  clod::register_report_command(app);
#ifdef CLOD_HAVE_DOE
  clod::register_doe_command(app);
#endif
#ifdef CLOD_HAVE_CALIBRATE
  clod::register_calibrate_command(app);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return 0;
}
