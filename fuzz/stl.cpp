#include "geometry/stl.hpp"

#include "geometry/triangle_mesh.hpp"
#include "harness.hpp"

namespace clod::fuzz {

void stl(std::string_view bytes) {
  // Both ways a scene reads a mesh: welding bitwise-equal corners (the default) and within a
  // tolerance, each followed by the topology checks of a solid and of a surface.
  for (const double tolerance : {0.0, 1e-6}) {
    try {
      StlReadOptions options;
      options.merge_tolerance = tolerance;
      const TriangleMesh mesh = parse_stl(bytes, "fuzz.stl", options);
      check_closed_and_oriented(mesh);
      check_oriented_surface(mesh);
    } catch (const InputError&) {
    }
  }
}

}  // namespace clod::fuzz
