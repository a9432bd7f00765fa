#pragma once
// What part of a tool lies below a horizontal plane: the soil line of a punch pushed into a
// bed. Its volume, the surface in contact with the soil, the section in the plane and the
// shadow along the direction of travel are the size measures the study reasons with ("contact
// surface", §3.2) and what docs/shapes.md tabulates for the devices at 30, 40 and 50 mm.
#include "geometry/triangle_mesh.hpp"
#include "math/vec3.hpp"

namespace clod {

/// Measures of the part of a closed, outward-oriented mesh below a plane z = level.
struct Immersion {
  double volume = 0.0;          ///< m³ below the plane
  double wetted_area = 0.0;     ///< m²: the mesh surface below the plane (the soil contact)
  double waterline_area = 0.0;  ///< m²: the section of the body in the plane
  double frontal_area = 0.0;    ///< m²: the shadow of the part below the plane along `along`
};

/// The part of `mesh` below z = level. Each triangle is clipped by the plane; the volume is
/// Σ (a − o) · ((b − o) × (c − o)) / 6 over the clipped triangles with o on the plane, so the
/// section (which closes the clipped surface) adds nothing; the section's area follows from the
/// closed surface's Σ n dA = 0 as −Σ n_z dA of the clipped triangles. The frontal area is the
/// area of the union of the clipped triangles projected along `along` (any non-zero vector),
/// found on `rows` scan lines across the projection: exact for a shadow whose width varies
/// linearly between rows, otherwise within O(1/rows²). Exact for any closed mesh otherwise;
/// meaningless for an open one. Throws std::invalid_argument for rows < 1 or a zero `along`.
Immersion immersed_part(const TriangleMesh& mesh, double level, const Vec3& along = {1, 0, 0},
                        int rows = 2000);

/// immersed_part at `depth` above the mesh's lowest point: a punch in its own frame (axis
/// vertical, tip down) pushed `depth` into the soil, its shadow along x (the direction of
/// travel once mounted).
Immersion immersion_from_tip(const TriangleMesh& mesh, double depth, int rows = 2000);

}  // namespace clod
