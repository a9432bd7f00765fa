#include "mbd/coupling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/error.hpp"

namespace clod {

MechanismCoupling::MechanismCoupling(Simulation& simulation, MujocoMechanism mechanism,
                                     std::vector<MeshBinding> bindings, double interval)
    : simulation_(simulation), mechanism_(std::move(mechanism)), interval_(interval) {
  if (!(interval > 0.0)) throw std::invalid_argument("coupling interval must be > 0");
  if (std::abs(mechanism_.time() - simulation_.time()) > 1e-12) {
    throw std::invalid_argument("mechanism and simulation must start at the same time");
  }
  bind(bindings);
  hand_poses_to_meshes();
  next_exchange_ = simulation_.time() + interval_;
}

MechanismCoupling::MechanismCoupling(Simulation& simulation, MujocoMechanism mechanism,
                                     std::vector<MeshBinding> bindings, double interval,
                                     const MechanismState& state)
    : simulation_(simulation), mechanism_(std::move(mechanism)), interval_(interval) {
  if (!(interval > 0.0)) throw std::invalid_argument("coupling interval must be > 0");
  bind(bindings);  // from the mechanism as loaded, at t = 0, as the interrupted run did
  restore(state);
}

MechanismCoupling::BoundBody& MechanismCoupling::bound(int body) {
  auto it = std::find_if(bodies_.begin(), bodies_.end(),
                         [&](const BoundBody& x) { return x.body == body; });
  if (it != bodies_.end()) return *it;
  BoundBody b;
  b.body = body;
  b.initial = mechanism_.body_pose(body);
  // The meshes' local frame is the world frame at t = 0.
  b.com_in_mesh_frame = mechanism_.body_com(body);
  bodies_.push_back(b);
  return bodies_.back();
}

void MechanismCoupling::bind(const std::vector<MeshBinding>& bindings) {
  for (const MeshBinding& b : bindings) {
    if (b.mesh >= simulation_.meshes().size()) throw std::out_of_range("mesh binding");
    bound(b.body).meshes.push_back(b.mesh);
  }
}

void MechanismCoupling::set_external_wrench(int body, const Vec3& force, const Vec3& torque) {
  BoundBody& b = bound(body);
  b.external_force = force;
  b.external_torque = torque;
}

MechanismState MechanismCoupling::save() const {
  MechanismState s;
  s.mujoco = mechanism_.save();
  s.next_exchange = next_exchange_;
  s.steps_in_interval = steps_in_interval_;
  for (const BoundBody& b : bodies_) {
    s.bodies.push_back({b.body, b.force_sum, b.torque_sum, b.external_force, b.external_torque,
                        b.last.force, b.last.torque});
    for (std::size_t m : b.meshes) {
      const MeshBody& mesh = simulation_.meshes()[m];
      s.meshes.push_back({m, mesh.sample_time, mesh.sample_pose, mesh.sample_velocity});
    }
  }
  return s;
}

void MechanismCoupling::restore(const MechanismState& s) {
  mechanism_.restore(s.mujoco);
  if (std::abs(mechanism_.time() - simulation_.time()) > interval_) {
    throw InputError("the checkpoint's mechanism is at t = " + std::to_string(mechanism_.time()) +
                     " s, its particles at t = " + std::to_string(simulation_.time()) +
                     " s; the file is damaged");
  }
  // The same bodies with the same meshes: anything else would continue another coupling.
  std::size_t meshes = 0;
  for (const BoundBody& b : bodies_) meshes += b.meshes.size();
  if (s.bodies.size() < bodies_.size() || s.meshes.size() != meshes) {
    throw InputError(
        "the checkpoint's mechanism binds other bodies or meshes than this scene's; restart "
        "with the scene that wrote it");
  }
  for (const CoupledBodyState& saved : s.bodies) {
    BoundBody& b = bound(saved.body);  // adds a body that had only an external wrench
    b.force_sum = saved.force_sum;
    b.torque_sum = saved.torque_sum;
    b.external_force = saved.external_force;
    b.external_torque = saved.external_torque;
    b.last = {saved.last_force, saved.last_torque};
  }
  for (const DrivenMeshState& saved : s.meshes) {
    const bool bound_here = std::any_of(bodies_.begin(), bodies_.end(), [&](const BoundBody& b) {
      return std::find(b.meshes.begin(), b.meshes.end(), saved.mesh) != b.meshes.end();
    });
    if (!bound_here) {
      throw InputError("the checkpoint's mechanism drives mesh " + std::to_string(saved.mesh) +
                       ", which this scene does not bind; restart with the scene that "
                       "wrote it");
    }
    // The sample as handed over at the last exchange, not a new one taken now: between
    // exchanges the mesh moves on from it (and a new one would be taken at another time).
    simulation_.restore_mesh_sample(static_cast<std::size_t>(saved.mesh), saved.sample_time,
                                    saved.pose, saved.velocity);
  }
  next_exchange_ = s.next_exchange;
  steps_in_interval_ = static_cast<int>(s.steps_in_interval);
}

Wrench MechanismCoupling::last_wrench(int body) const {
  for (const BoundBody& b : bodies_) {
    if (b.body == body) return b.last;
  }
  return {};
}

void MechanismCoupling::hand_poses_to_meshes() {
  for (const BoundBody& b : bodies_) {
    if (b.meshes.empty()) continue;
    // Mesh pose = body pose now composed with the inverse of the body pose at t = 0.
    const Pose now = mechanism_.body_pose(b.body);
    const Quat turn = normalized(now.orientation * conjugate(b.initial.orientation));
    const Pose mesh_pose{now.position - rotate(turn, b.initial.position), turn};
    const BodyVelocity velocity = mechanism_.body_velocity(b.body);
    for (std::size_t m : b.meshes) simulation_.drive_mesh(m, mesh_pose, velocity);
  }
}

bool MechanismCoupling::after_step() {
  // Accumulate the particles' wrench on each body about its centre of mass where it is now.
  for (BoundBody& b : bodies_) {
    for (std::size_t m : b.meshes) {
      const MeshBody& mesh = simulation_.meshes()[m];
      const Wrench w = simulation_.mesh_wrench(m);
      const Vec3 com = mesh.pose.position + rotate(mesh.pose.orientation, b.com_in_mesh_frame);
      b.force_sum += w.force;
      b.torque_sum += w.torque + cross(mesh.reference_point() - com, w.force);
    }
  }
  ++steps_in_interval_;
  const double half_dt = 0.5 * simulation_.settings().time_step;
  if (simulation_.time() < next_exchange_ - half_dt) return false;

  const double inv = 1.0 / std::max(1, steps_in_interval_);
  for (BoundBody& b : bodies_) {
    b.last = {inv * b.force_sum, inv * b.torque_sum};
    mechanism_.set_body_wrench(b.body, b.last.force + b.external_force,
                               b.last.torque + b.external_torque);
    b.force_sum = b.torque_sum = Vec3{};
  }
  steps_in_interval_ = 0;
  mechanism_.advance(simulation_.time() - mechanism_.time());
  hand_poses_to_meshes();
  next_exchange_ += interval_;
  return true;
}

}  // namespace clod
