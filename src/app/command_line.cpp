#include "app/command_line.hpp"

#include <string>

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

namespace clod {

void register_commands(CLI::App& app) {
  app.require_subcommand(1);
  app.set_version_flag("--version", "clod " + std::string(kVersion) + " (" + kGitRevision + ")");
  register_run_command(app);
  register_validate_command(app);
  register_shape_command(app);
  register_repose_command(app);
  register_density_command(app);
  register_holeform_command(app);
  register_report_command(app);
#ifdef CLOD_HAVE_DOE
  register_doe_command(app);
#endif
#ifdef CLOD_HAVE_CALIBRATE
  register_calibrate_command(app);
#endif
}

}  // namespace clod
