#pragma once
// Scene meshes -> placed, checked triangle meshes (STL files or generated shapes).
#include "geometry/triangle_mesh.hpp"
#include "io/scene_spec.hpp"

namespace clod {

/// The mesh of one scene entry in world coordinates at t = 0, checked as the entry asks
/// (closed and outward-oriented for solids; consistently oriented for open surfaces).
/// Throws SceneError naming the entry.
TriangleMesh build_mesh(const MeshSpec& spec);

}  // namespace clod
