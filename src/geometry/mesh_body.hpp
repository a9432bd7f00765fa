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
  /// A mechanism (multibody engine) moves this body instead of `motion`: at each coupling
  /// time it hands over a pose and a velocity sample, and until the next one the body moves on
  /// with that constant twist (a screw motion), so the DEM steps in between see a smooth path
  /// whose velocity is exactly the one the contacts use.
  bool driven = false;
  double sample_time = 0.0;
  Pose sample_pose;
  BodyVelocity sample_velocity;

  // The present state, set by place().
  Pose pose;
  BodyVelocity velocity;
  std::vector<Vec3> world;  ///< world positions of local.vertices
  /// Unit normal of each triangle's plane in the world (zero for a degenerate triangle). A point
  /// farther from a triangle's plane than some distance is farther from the triangle too: the
  /// contact search rejects most candidate triangles on that alone, before it looks for the
  /// closest point (docs/performance.md, "Triangles rejected by their plane").
  std::vector<Vec3> world_normal;

  bool moves() const { return driven || motion.kind != PrescribedMotion::Kind::kFixed; }
  Vec3 reference_point() const {
    return pose.position + rotate(pose.orientation, reference_point_local);
  }

  /// Hands a driven body its pose and velocity at time t (from a mechanism) and places it.
  void set_sample(double t, const Pose& p, const BodyVelocity& v) {
    driven = true;
    sample_time = t;
    sample_pose = p;
    sample_velocity = v;
    place(t);
  }

  /// Puts the body where its motion (or, if driven, its last sample moved on) has it at time t.
  void place(double t) {
    if (driven) {
      extrapolate(t - sample_time);
    } else {
      const Pose initial{};
      pose = motion.pose_at(t, initial);
      velocity = motion.velocity_at(t, initial);
    }
    world.resize(local.vertices.size());
    for (std::size_t v = 0; v < world.size(); ++v) {
      world[v] = pose.position + rotate(pose.orientation, local.vertices[v]);
    }
    world_normal.resize(local.triangles.size());
    for (std::size_t k = 0; k < world_normal.size(); ++k) {
      const TriangleIndices& tri = local.triangles[k];
      const Vec3& a = world[tri[0]];
      world_normal[k] = normalized_or_zero(cross(world[tri[1]] - a, world[tri[2]] - a));
    }
  }

 private:
  // Screw motion over tau at the sample's twist: the point `sample_velocity.point` moves with
  // the linear velocity, the body turns about it at the angular velocity.
  void extrapolate(double tau) {
    const Vec3& w = sample_velocity.angular;
    const Quat turn = from_axis_angle(w, norm(w) * tau);
    const Vec3 point = sample_velocity.point + tau * sample_velocity.linear;
    pose.orientation = normalized(turn * sample_pose.orientation);
    pose.position = point + rotate(turn, sample_pose.position - sample_velocity.point);
    velocity = {sample_velocity.linear, w, point};
  }
};

}  // namespace clod
