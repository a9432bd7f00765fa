#pragma once
// A mechanism simulated by MuJoCo (https://mujoco.org), loaded from an MJCF file: bodies,
// joints with springs, dampers and limits, and joints driven at a prescribed rate (the seeder's
// forward travel and wheel rotation). Clod only talks to it in world-frame quantities:
//   body pose and velocity out, force and torque on a body in, advance by a time span.
// Why MuJoCo: Debian packages it (libmujoco-dev), it reads a standard format, its integrator
// and constraint solver are well tested, and its C API lets us sub-step it to the DEM time.
#include <memory>
#include <string>
#include <vector>

#include "math/vec3.hpp"
#include "mbd/mechanism_state.hpp"
#include "motion/prescribed_motion.hpp"

namespace clod {

/// A joint moved at a prescribed rate: q(t) = q(start_time) + rate * (t - start_time) for
/// t >= start_time (rad/s for hinges, m/s for slides), held at its initial value before.
struct JointDrive {
  std::string joint;
  double rate = 0.0;
  double start_time = 0.0;
};

/// The state of one joint: position (rad or m) and rate.
struct JointState {
  double position = 0.0;
  double velocity = 0.0;
};

class MujocoMechanism {
 public:
  /// Loads `mjcf_path`; gravity overrides the file's so DEM and MBD agree. Throws
  /// InputError naming the file (and MuJoCo's message) if it cannot be loaded, and
  /// naming the joint (with the joints the model has) if a drive names no hinge/slide joint.
  MujocoMechanism(const std::string& mjcf_path, const Vec3& gravity,
                  std::vector<JointDrive> drives);
  ~MujocoMechanism();
  MujocoMechanism(MujocoMechanism&&) noexcept;
  MujocoMechanism& operator=(MujocoMechanism&&) noexcept;
  MujocoMechanism(const MujocoMechanism&) = delete;
  MujocoMechanism& operator=(const MujocoMechanism&) = delete;

  /// Body and joint indices by name; throw with the list of names the model has.
  int body(const std::string& name) const;
  int joint(const std::string& name) const;
  std::vector<std::string> body_names() const;
  std::vector<std::string> joint_names() const;

  double time() const;
  double time_step() const;  ///< MuJoCo's own step (the file's <option timestep>)
  Pose body_pose(int body) const;
  /// Velocity of the body; `point` is the body frame's origin.
  BodyVelocity body_velocity(int body) const;
  Vec3 body_com(int body) const;  ///< world position of the body's centre of mass
  double body_mass(int body) const;
  JointState joint_state(int joint) const;
  /// The generalised force (N m at a hinge, N at a slide) that the body wrenches set with
  /// set_body_wrench (the soil's, in a coupled run) exert on a joint's degree of freedom: what
  /// the soil does to open a jaw about its hinge, free of gravity, springs and inertia.
  double applied_joint_force(int joint) const;
  /// Diagonal of the mass matrix at a hinge or slide joint (kg m^2 or kg, armature included):
  /// for a joint whose body chain has no other moving dof, its moment of inertia.
  double joint_inertia(int joint) const;

  /// Sets the world-frame force and torque (about the body's centre of mass) on a body; they
  /// act until changed.
  void set_body_wrench(int body, const Vec3& force, const Vec3& torque_about_com);

  /// Advances by `span` seconds in equal sub-steps no longer than time_step(); driven joints
  /// follow their prescription at every sub-step. Throws if MuJoCo reports an unstable state.
  void advance(double span);

  /// Everything mj_step reads from mjData (see MujocoState), for checkpoints. restore() takes
  /// it into a mechanism built from the same files as for a fresh run, and throws
  /// std::runtime_error naming the file if it was saved from another model.
  MujocoState save() const;
  void restore(const MujocoState& state);

 private:
  void apply_drives(double t);

  struct Engine;
  std::unique_ptr<Engine> engine_;
  std::string file_;
  std::string model_digest_;  // of the compiled model as run (gravity and armatures set)
  struct Drive {
    JointDrive spec;
    int qpos = 0, dof = 0;
    double initial = 0.0;
  };
  std::vector<Drive> drives_;
};

}  // namespace clod
