#pragma once
// clod density RUNDIR|STATE.csv [--margin M] [--depth-fraction F] [--particle-density RHO]
// [--json]: the bulk density of a settled bed (analysis/bulk_density), a ring knife's figure
// to set beside the study's 1.37 g/cm^3 (Section 2.3). Particle densities come from the run
// folder's scene.yaml, or from --particle-density.
#include <CLI/CLI.hpp>

namespace clod {

/// Adds `density`. Errors end the command with exit status 2 (bad input).
void register_density_command(CLI::App& app);

}  // namespace clod
