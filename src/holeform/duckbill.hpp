#pragma once
// The duckbill jaw (seeder.jaw.model: half): the device's punch cut in two at x = split (or
// y = split, side lateral), one half fixed on the wheel, the other (the +x half unless
// seeder.jaw.side is leading, the +y half if lateral) hinged to it at the root. This is how the
// study's Section 2.9 describes its seeder: "the dynamic hole-forming device rotated about the
// axis of the fixed hole-forming device with a spring connection between them". The soil that
// presses up on the moving half's lower faces, beyond the hinge, turns it open; what presses on
// its outer face holds it shut. docs/holeform.md, "The jaw"; what the soil does to each half:
// docs/results/holeform-duckbill.md.
#include "geometry/mass_properties.hpp"
#include "geometry/triangle_mesh.hpp"
#include "holeform/seeder.hpp"

namespace clod {

struct DuckbillHalves {
  TriangleMesh fixed;      ///< punch frame: root centre at the origin, tip towards −z
  TriangleMesh jaw;        ///< jaw frame: the punch frame moved so the hinge is at the origin
  MassProperties inertia;  ///< of the jaw, in the jaw frame
};

/// Cuts `punch` (punch frame) by the plane x = jaw.split; the jaw is the +x half (side
/// trailing) or the −x half (leading), the fixed half the other. With side lateral the plane
/// is y = jaw.split and the jaw the +y half. The jaw's mass: a sheet of
/// jaw.wall × jaw.density over its outer faces (the cut is open in a sheet-metal half), or the
/// solid half when jaw.wall is 0. Throws std::invalid_argument naming seeder.jaw.split when
/// the plane does not cut the punch in two closed halves.
DuckbillHalves split_duckbill(const TriangleMesh& punch, const SeederParams& seeder);

}  // namespace clod
