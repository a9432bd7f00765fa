#pragma once
// A tool in the scene: a triangle mesh in its body frame, its material, how it moves, and
// where it is now. The body frame is the world frame at the start, so a mesh is given in world
// coordinates and its motion moves it from there.
#include <string>
#include <vector>

#include "geometry/triangle_mesh.hpp"
#include "motion/prescribed_motion.hpp"

namespace clod {

struct MeshBody {
  std::string name;
  TriangleMesh local;  ///< vertices in the body frame (= world frame at the start), m
  int material = 0;
  PrescribedMotion motion;     ///< kFixed for a static tool
  Vec3 reference_point_local;  ///< torques in forces.csv are about this body point (m)
  bool write_vtk = true;       ///< include in the VTK series

  // The present state, set by place().
  Pose pose;
  BodyVelocity velocity;
  std::vector<Vec3> world;  ///< world positions of local.vertices

  bool moves() const { return motion.kind != PrescribedMotion::Kind::kFixed; }
  Vec3 reference_point() const {
    return pose.position + rotate(pose.orientation, reference_point_local);
  }

  /// Puts the body where its motion has it at time t.
  void place(double t) {
    const Pose initial{};
    pose = motion.pose_at(t, initial);
    velocity = motion.velocity_at(t, initial);
    world.resize(local.vertices.size());
    for (std::size_t v = 0; v < world.size(); ++v) {
      world[v] = pose.position + rotate(pose.orientation, local.vertices[v]);
    }
  }
};

}  // namespace clod
