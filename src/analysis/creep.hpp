#pragma once
// Whether a settled-looking granular state is at rest or creeping. Kinetic energy cannot tell:
// a cohesive pile that slumps by a millimetre a second has less kinetic energy per particle
// than a pile at rest whose particles vibrate in their contacts. Displacement over a time
// interval can: vibration returns, creep accumulates. Plain data in, one number out.
#include <cstdint>
#include <span>

#include "math/vec3.hpp"

namespace clod {

/// The median distance moved between two snapshots by the particles present in both, matched by
/// id (slots are reordered between snapshots). Both id lists must be sorted ascending, with the
/// positions in the same order. Returns -1 when no particle is in both.
double median_displacement(std::span<const std::int64_t> ids_before,
                           std::span<const Vec3> positions_before,
                           std::span<const std::int64_t> ids_after,
                           std::span<const Vec3> positions_after);

}  // namespace clod
