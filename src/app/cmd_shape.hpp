#pragma once
// clod shape KIND [parameters] --out FILE.stl: writes a generated mesh (plate, soil bin,
// cylinder, funnel, the three hole-forming punches) as STL and prints its triangle count,
// bounding box and volume. Parameters in SI metres; defaults are the reference study's.
#include <CLI/CLI.hpp>

namespace clod {

void register_shape_command(CLI::App& app);

}  // namespace clod
