#pragma once
// Mass, centre of mass and inertia of a body given by its triangle mesh: a solid of uniform
// density, or a shell of uniform areal density (a sheet-metal part such as a punch's moving
// half). Exact for the polyhedron: integrals over the tetrahedra each triangle spans with the
// origin, or over the triangles themselves. Plain geometry on plain data.
#include <cstddef>

#include "geometry/triangle_mesh.hpp"

namespace clod {

struct MassProperties {
  double mass = 0.0;  ///< kg
  Vec3 centre;        ///< centre of mass (m), in the mesh's frame
  /// Inertia tensor about the centre of mass, in the mesh's axes (kg m²): the diagonal and the
  /// products of inertia I_xy = −∫ x y dm, ...
  double ixx = 0.0, iyy = 0.0, izz = 0.0, ixy = 0.0, ixz = 0.0, iyz = 0.0;
};

/// A closed, outward-oriented mesh filled with `density` (kg/m³).
MassProperties solid_mass_properties(const TriangleMesh& mesh, double density);

/// The triangles [first, last) of `mesh` as a thin sheet of `areal_density` (kg/m²: the
/// material's density times the sheet's thickness). The mesh need not be closed.
MassProperties shell_mass_properties(const TriangleMesh& mesh, double areal_density,
                                     std::size_t first, std::size_t last);

}  // namespace clod
