#pragma once
// clod repose RUNDIR|STATE.csv [--directions N] [--json] [--plot FILE.png]: the angle of repose
// of the settled pile in a run folder's particles.csv (or any file with its columns; the last
// time is used), measured in N azimuthal directions as the reference study does. Prints a
// table, or with --json one object with mean_angle, angles, spread, ...; --plot draws the
// profiles and fitted lines with tools/plot_repose.py. See docs/repose.md.
#include <CLI/CLI.hpp>

namespace clod {

/// Adds `repose`. A folder or file that holds no measurable pile is an InputError (exit 2).
void register_repose_command(CLI::App& app);

}  // namespace clod
