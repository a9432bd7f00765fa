#pragma once
// The evolving state of a mechanism run as plain data, for checkpoints: what MuJoCo's mj_step
// reads from mjData, and what the DEM-MBD coupling keeps between DEM steps. Header only, no
// MuJoCo types, so that the checkpoint reader (src/io) needs neither MuJoCo nor clod_mbd.
#include <cstdint>
#include <string>
#include <vector>

#include "math/vec3.hpp"
#include "motion/prescribed_motion.hpp"

namespace clod {

/// The inputs of mj_step in MuJoCo 2.2 (Debian's libmujoco 2.2.2, which has no mj_getState):
/// everything in mjData that mj_step reads rather than recomputes. All the rest of mjData
/// (kinematics, inertia, contacts, constraint forces, sensors) is recomputed by mj_forward from
/// these (qacc too: mj_step solves for it before anything reads it). The solver's warm start is
/// among them: the constraint solver stops at a tolerance, so where it starts changes the bits
/// of its answer.
struct MujocoState {
  std::string model_digest;  ///< FNV-1a of the compiled model (MJB): a different model is refused
  double time = 0.0;
  std::vector<double> qpos, qvel, act, qacc_warmstart;
  std::vector<double> ctrl, qfrc_applied, xfrc_applied, mocap_pos, mocap_quat, userdata;
};

/// What the coupling accumulates for one body over the present interval.
struct CoupledBodyState {
  std::int32_t body = 0;
  Vec3 force_sum, torque_sum;  ///< over the DEM steps of the present interval
  Vec3 external_force, external_torque;
  Vec3 last_force, last_torque;  ///< the mean wrench handed over at the last exchange
};

/// The pose and velocity sample a mechanism last handed to a mesh (MeshBody::set_sample).
struct DrivenMeshState {
  std::uint64_t mesh = 0;
  double sample_time = 0.0;
  Pose pose;
  BodyVelocity velocity;
};

struct MechanismState {
  MujocoState mujoco;
  double next_exchange = 0.0;  ///< s
  std::int64_t steps_in_interval = 0;
  std::vector<CoupledBodyState> bodies;
  std::vector<DrivenMeshState> meshes;
};

}  // namespace clod
