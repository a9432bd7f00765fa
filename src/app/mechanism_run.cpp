#include "app/mechanism_run.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>

#include "io/scene_error.hpp"

namespace clod {

void check_mechanism_restart(bool scene_has_mechanism, bool checkpoint_has_mechanism,
                             const std::string& checkpoint) {
  if (scene_has_mechanism && !checkpoint_has_mechanism) {
    throw SceneError(checkpoint +
                     ": has no mechanism state (its run had no mechanism:), and the scene has "
                     "one; restart with the scene that wrote it, or run from the start");
  }
  if (!scene_has_mechanism && checkpoint_has_mechanism) {
    throw SceneError(checkpoint +
                     ": was written by a run with a mechanism, and the scene has none; restart "
                     "with the scene that wrote it");
  }
}

MechanismRun::MechanismRun(const MechanismSpec& spec, const Vec3& gravity, Simulation& simulation,
                           const MechanismState* restart)
    : restarted_(restart != nullptr) {
  try {
    std::vector<JointDrive> drives;
    for (const JointDriveSpec& d : spec.drives) drives.push_back({d.joint, d.rate, d.start_time});
    MujocoMechanism mechanism(spec.mjcf_path, gravity, drives);
    std::vector<MeshBinding> bindings;
    for (const auto& [mesh_name, body_name] : spec.bodies) {
      std::size_t mesh = 0;
      while (simulation.meshes()[mesh].name != mesh_name) ++mesh;  // checked by the loader
      bindings.push_back({mesh, mechanism.body(body_name)});
      if (std::find(bodies_.begin(), bodies_.end(), bindings.back().body) == bodies_.end()) {
        bodies_.push_back(bindings.back().body);
        body_labels_.push_back(body_name);
      }
    }
    const double interval =
        spec.coupling_interval > 0.0 ? spec.coupling_interval : simulation.settings().time_step;
    if (interval < simulation.settings().time_step * (1.0 - 1e-9)) {
      throw SceneError(spec.where + ": coupling_interval " + std::to_string(interval) +
                       " s is below the DEM time step; use 0 (every step) or a multiple of it");
    }
    for (const std::string& name : mechanism.joint_names())
      joints_.push_back(mechanism.joint(name));
    coupling_ = restart ? std::make_unique<MechanismCoupling>(simulation, std::move(mechanism),
                                                              bindings, interval, *restart)
                        : std::make_unique<MechanismCoupling>(simulation, std::move(mechanism),
                                                              bindings, interval);
  } catch (const SceneError&) {
    throw;
  } catch (const std::exception& e) {
    throw SceneError(spec.where + ": " + e.what());
  }
}

void MechanismRun::open_output(const std::string& out_dir) {
  csv_.open(std::filesystem::path(out_dir) / "mechanism.csv");
  const MujocoMechanism& m = coupling_->mechanism();
  csv_ << "time";
  const auto names = m.joint_names();
  for (const std::string& j : names) csv_ << "," << j << ".position," << j << ".rate";
  // The soil's generalised force on each joint (N m or N), e.g. its opening torque on a jaw.
  for (const std::string& j : names) csv_ << "," << j << ".soil";
  for (const std::string& n : body_labels_) {
    for (const char* c : {"fx", "fy", "fz", "tx", "ty", "tz"}) csv_ << "," << n << "." << c;
  }
  csv_ << "\n";
  // The row at the checkpoint's time is the interrupted run's last; a restart continues after.
  if (!restarted_) write_row();
}

void MechanismRun::after_step() {
  if (coupling_->after_step() && csv_.is_open()) write_row();
}

namespace {

// Shortest text that reads back as the same double: the joint state in mechanism.csv is then
// exact, and a restarted run can be compared with the uninterrupted one as text.
void write_exact(std::ostream& out, double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  out << ',';
  out.write(buffer, result.ptr - buffer);
}

}  // namespace

void MechanismRun::write_row() {
  const MujocoMechanism& m = coupling_->mechanism();
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.9g", m.time());
  csv_ << buffer;
  for (int j : joints_) {
    const JointState s = m.joint_state(j);
    write_exact(csv_, s.position);
    write_exact(csv_, s.velocity);
  }
  for (int j : joints_) {
    std::snprintf(buffer, sizeof buffer, ",%.6g", m.applied_joint_force(j));
    csv_ << buffer;
  }
  for (int b : bodies_) {
    const Wrench w = coupling_->last_wrench(b);
    for (double v : {w.force.x, w.force.y, w.force.z, w.torque.x, w.torque.y, w.torque.z}) {
      std::snprintf(buffer, sizeof buffer, ",%.6g", v);
      csv_ << buffer;
    }
  }
  csv_ << "\n";
}

}  // namespace clod
