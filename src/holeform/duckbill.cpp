#include "holeform/duckbill.hpp"

#include <stdexcept>
#include <string>

#include "geometry/mesh_split.hpp"

namespace clod {

DuckbillHalves split_duckbill(const TriangleMesh& punch, const SeederParams& seeder) {
  const JawParams& j = seeder.jaw;
  const double length = -bounding_box(punch).min.z;  // the root is at z = 0, the tip below
  if (!(j.hinge_depth < length)) {
    throw std::invalid_argument("seeder.jaw.hinge_depth = " + std::to_string(j.hinge_depth) +
                                " m lies below the punch's tip (" + std::to_string(length) +
                                " m below the root); choose a depth between 0 and the length");
  }
  MeshSplit halves;
  try {
    halves = j.side == JawSide::lateral ? split_mesh(punch, {0, j.split, 0}, {0, 1, 0})
                                        : split_mesh(punch, {j.split, 0, 0}, {1, 0, 0});
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("seeder.jaw.split = " + std::to_string(j.split) +
                                " m: the cut cannot make the punch's two halves (" + e.what() +
                                "); choose a split inside the punch's " +
                                (j.side == JawSide::lateral ? "thickness" : "width"));
  }
  const bool leading = j.side == JawSide::leading;
  MeshPart& fixed = leading ? halves.above : halves.below;
  MeshPart& moving = leading ? halves.below : halves.above;
  DuckbillHalves d;
  d.fixed = std::move(fixed.mesh);
  d.jaw = std::move(moving.mesh);
  translate(d.jaw, -1.0 * jaw_hinge_in_punch(seeder));
  d.inertia = j.wall > 0.0 ? shell_mass_properties(d.jaw, j.density * j.wall, 0, moving.cap_begin)
                           : solid_mass_properties(d.jaw, j.density);
  return d;
}

}  // namespace clod
