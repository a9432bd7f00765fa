#pragma once
// Two-way DEM-MBD coupling, explicit and staggered, at a fixed coupling interval D:
//   1. at t_k the mechanism hands every bound mesh its pose and velocity (the body's motion
//      since t = 0 applied to the mesh, which is given in world coordinates at t = 0);
//   2. the DEM steps over [t_k, t_k + D] with the meshes moving on at that twist, and the
//      particles' wrench on each body (summed over its meshes, taken about the body's centre
//      of mass as it moves) is averaged over those steps;
//   3. the mechanism advances over the same span under that mean wrench (plus any external
//      wrench), sub-stepping with its own time step; back to 1.
// The mean, not the last step's wrench, goes to the mechanism: its impulse over the interval is
// then exactly the DEM's, so momentum is exchanged without loss whatever D is. The error is the
// one-interval lag of the pose; halving D halves it (tests/mbd checks both).
#include <cstddef>
#include <string>
#include <vector>

#include "mbd/mujoco_mechanism.hpp"
#include "solver/simulation.hpp"

namespace clod {

/// A mesh of the simulation moved by a body of the mechanism.
struct MeshBinding {
  std::size_t mesh = 0;
  int body = 0;
};

class MechanismCoupling {
 public:
  /// Binds the meshes, places them where the mechanism has its bodies now (the simulation and
  /// the mechanism start at the same time), and starts the first interval. interval > 0.
  MechanismCoupling(Simulation& simulation, MujocoMechanism mechanism,
                    std::vector<MeshBinding> bindings, double interval);
  /// A restart: `mechanism` is built as for a fresh run (its pose at t = 0 gives the meshes'
  /// frame), `simulation` is restored from the checkpoint, and the coupling continues from
  /// `state` (save() of the run that wrote it) as if it had never stopped. Throws
  /// std::runtime_error if the state was saved from another mechanism or other bindings.
  MechanismCoupling(Simulation& simulation, MujocoMechanism mechanism,
                    std::vector<MeshBinding> bindings, double interval,
                    const MechanismState& state);

  /// Everything that the next steps depend on: MuJoCo's state, the wrench sums and step count
  /// of the present interval, the next exchange time and the samples the meshes move on with.
  MechanismState save() const;

  /// Call after every Simulation::step(): accumulates the wrench and, at the end of an
  /// interval, advances the mechanism and moves the meshes. Returns true when it exchanged.
  bool after_step();

  /// A constant world-frame force (through the body's centre of mass) and torque added to the
  /// DEM wrench on a body: external loads for tests and for load cases.
  void set_external_wrench(int body, const Vec3& force, const Vec3& torque);

  const MujocoMechanism& mechanism() const { return mechanism_; }
  MujocoMechanism& mechanism() { return mechanism_; }
  double interval() const { return interval_; }
  /// Mean DEM force and torque (about the centre of mass) on a body over the last interval.
  Wrench last_wrench(int body) const;

 private:
  struct BoundBody {
    int body = 0;
    std::vector<std::size_t> meshes;
    Pose initial;                // body pose at t = 0 (the meshes' local frame)
    Vec3 com_in_mesh_frame;      // centre of mass in the meshes' local frame
    Vec3 force_sum, torque_sum;  // over the steps of the present interval
    Vec3 external_force, external_torque;
    Wrench last;
  };
  void bind(const std::vector<MeshBinding>& bindings);
  BoundBody& bound(int body);
  void hand_poses_to_meshes();
  void restore(const MechanismState& state);

  Simulation& simulation_;
  MujocoMechanism mechanism_;
  std::vector<BoundBody> bodies_;
  double interval_ = 0.0;
  double next_exchange_ = 0.0;
  int steps_in_interval_ = 0;
};

}  // namespace clod
