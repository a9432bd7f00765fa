#include "mbd/mujoco_mechanism.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>

#include "core/error.hpp"

namespace clod {

struct MujocoMechanism::Engine {
  mjModel* model = nullptr;
  mjData* data = nullptr;
  ~Engine() {
    if (data) mj_deleteData(data);
    if (model) mj_deleteModel(model);
  }
};

namespace {

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "(none)" : s;
}

// FNV-1a 64 of the compiled model (MuJoCo's MJB bytes), as 16 hex digits: a checkpoint from
// another model, or from the same scene after its MJCF file was edited, is refused.
std::string model_digest(const mjModel* m) {
  std::vector<unsigned char> bytes(static_cast<std::size_t>(mj_sizeModel(m)));
  mj_saveModel(m, nullptr, bytes.data(), static_cast<int>(bytes.size()));
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

std::vector<double> copy_of(const mjtNum* v, int n) {
  return {v, v + n};
}

// Copies a saved array back into mjData, refusing one whose size does not fit the model.
void copy_back(const std::vector<double>& from, mjtNum* to, int n, const char* what,
               const std::string& file) {
  if (from.size() != static_cast<std::size_t>(n)) {
    throw InputError(file + ": the checkpoint's mechanism state has " +
                     std::to_string(from.size()) + " " + what + " values, this model " +
                     std::to_string(n) + "; restart with the mechanism that wrote it");
  }
  std::copy(from.begin(), from.end(), to);
}

std::vector<std::string> names_of(const mjModel* m, int type, int count) {
  std::vector<std::string> names;
  for (int i = 0; i < count; ++i) {
    const char* n = mj_id2name(m, type, i);
    if (n && *n) names.emplace_back(n);
  }
  return names;
}

}  // namespace

MujocoMechanism::MujocoMechanism(const std::string& mjcf_path, const Vec3& gravity,
                                 std::vector<JointDrive> drives)
    : engine_(std::make_unique<Engine>()), file_(mjcf_path) {
  char error[1024] = "";
  engine_->model = mj_loadXML(mjcf_path.c_str(), nullptr, error, sizeof error);
  if (!engine_->model) {
    throw InputError(mjcf_path + ": MuJoCo could not load the mechanism: " + error);
  }
  mjModel* m = engine_->model;
  m->opt.gravity[0] = gravity.x;
  m->opt.gravity[1] = gravity.y;
  m->opt.gravity[2] = gravity.z;
  engine_->data = mj_makeData(m);
  for (JointDrive& spec : drives) {
    const int j = joint(spec.joint);
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) {
      throw InputError(mjcf_path + ": drive of joint '" + spec.joint +
                       "': only hinge and slide joints can be driven");
    }
    Drive d{spec, m->jnt_qposadr[j], m->jnt_dofadr[j], 0.0};
    d.initial = engine_->data->qpos[d.qpos];
    // A driven joint follows its prescription whatever the loads: a very large armature keeps
    // its acceleration near zero within a sub-step (so the other bodies feel the prescribed
    // motion, Coriolis terms included), and apply_drives() resets it exactly at every sub-step.
    double total_mass = 0.0;
    for (int b = 0; b < m->nbody; ++b) total_mass += m->body_mass[b];
    m->dof_armature[d.dof] = 1e6 * std::max(1.0, total_mass);
    drives_.push_back(d);
  }
  apply_drives(0.0);
  mj_forward(m, engine_->data);
  model_digest_ = model_digest(m);
}

MujocoMechanism::~MujocoMechanism() = default;
MujocoMechanism::MujocoMechanism(MujocoMechanism&&) noexcept = default;
MujocoMechanism& MujocoMechanism::operator=(MujocoMechanism&&) noexcept = default;

int MujocoMechanism::body(const std::string& name) const {
  const int id = mj_name2id(engine_->model, mjOBJ_BODY, name.c_str());
  if (id < 0) {
    throw InputError(file_ + ": no body named '" + name + "'; the mechanism has " +
                     join(body_names()));
  }
  return id;
}

int MujocoMechanism::joint(const std::string& name) const {
  const int id = mj_name2id(engine_->model, mjOBJ_JOINT, name.c_str());
  if (id < 0) {
    throw InputError(file_ + ": no joint named '" + name + "'; the mechanism has " +
                     join(joint_names()));
  }
  return id;
}

std::vector<std::string> MujocoMechanism::body_names() const {
  return names_of(engine_->model, mjOBJ_BODY, engine_->model->nbody);
}

std::vector<std::string> MujocoMechanism::joint_names() const {
  return names_of(engine_->model, mjOBJ_JOINT, engine_->model->njnt);
}

double MujocoMechanism::time() const {
  return engine_->data->time;
}
double MujocoMechanism::time_step() const {
  return engine_->model->opt.timestep;
}

Pose MujocoMechanism::body_pose(int b) const {
  const mjtNum* p = engine_->data->xpos + 3 * b;
  const mjtNum* q = engine_->data->xquat + 4 * b;
  return {{p[0], p[1], p[2]}, normalized(Quat{q[0], q[1], q[2], q[3]})};
}

BodyVelocity MujocoMechanism::body_velocity(int b) const {
  // mjOBJ_XBODY: the body frame's origin (mjOBJ_BODY would give the centre of mass); world
  // orientation. MuJoCo orders the result [angular; linear].
  mjtNum v[6];
  mj_objectVelocity(engine_->model, engine_->data, mjOBJ_XBODY, b, v, 0);
  const mjtNum* p = engine_->data->xpos + 3 * b;
  return {{v[3], v[4], v[5]}, {v[0], v[1], v[2]}, {p[0], p[1], p[2]}};
}

Vec3 MujocoMechanism::body_com(int b) const {
  const mjtNum* c = engine_->data->xipos + 3 * b;
  return {c[0], c[1], c[2]};
}

double MujocoMechanism::body_mass(int b) const {
  return engine_->model->body_mass[b];
}

JointState MujocoMechanism::joint_state(int j) const {
  const mjModel* m = engine_->model;
  return {engine_->data->qpos[m->jnt_qposadr[j]], engine_->data->qvel[m->jnt_dofadr[j]]};
}

double MujocoMechanism::applied_joint_force(int j) const {
  const mjModel* m = engine_->model;
  mjData* d = engine_->data;
  std::vector<mjtNum> qfrc(static_cast<std::size_t>(m->nv), 0.0);
  for (int b = 1; b < m->nbody; ++b) {
    const mjtNum* w = d->xfrc_applied + 6 * b;
    if (w[0] == 0.0 && w[1] == 0.0 && w[2] == 0.0 && w[3] == 0.0 && w[4] == 0.0 && w[5] == 0.0)
      continue;
    // xfrc_applied acts at the body's centre of mass; J^T of that point maps it onto the dofs.
    mj_applyFT(m, d, w, w + 3, d->xipos + 3 * b, b, qfrc.data());
  }
  return qfrc[static_cast<std::size_t>(m->jnt_dofadr[j])];
}

double MujocoMechanism::joint_inertia(int j) const {
  const mjModel* m = engine_->model;
  return engine_->data->qM[m->dof_Madr[m->jnt_dofadr[j]]];
}

void MujocoMechanism::set_body_wrench(int b, const Vec3& force, const Vec3& torque) {
  mjtNum* w = engine_->data->xfrc_applied + 6 * b;
  w[0] = force.x;
  w[1] = force.y;
  w[2] = force.z;
  w[3] = torque.x;
  w[4] = torque.y;
  w[5] = torque.z;
}

void MujocoMechanism::apply_drives(double t) {
  for (const Drive& d : drives_) {
    const double tau = std::max(0.0, t - d.spec.start_time);
    engine_->data->qpos[d.qpos] = d.initial + d.spec.rate * tau;
    engine_->data->qvel[d.dof] = t >= d.spec.start_time ? d.spec.rate : 0.0;
  }
}

void MujocoMechanism::advance(double span) {
  if (!(span > 0.0)) return;
  mjModel* m = engine_->model;
  mjData* d = engine_->data;
  const double target = d->time + span;
  const int substeps = std::max(1, static_cast<int>(std::ceil(span / m->opt.timestep - 1e-9)));
  const double saved_step = m->opt.timestep;
  m->opt.timestep = span / substeps;
  for (int k = 0; k < substeps; ++k) {
    apply_drives(d->time);
    mj_step(m, d);
    if (d->warning[mjWARN_BADQACC].number > 0 || d->warning[mjWARN_BADQPOS].number > 0 ||
        d->warning[mjWARN_BADQVEL].number > 0) {
      m->opt.timestep = saved_step;
      throw ResultError(file_ +
                        ": the mechanism became unstable at t = " + std::to_string(d->time) +
                        " s (NaN or huge accelerations); lower <option timestep>, add "
                        "joint damping or soften the loads");
    }
  }
  m->opt.timestep = saved_step;
  d->time = target;  // no drift from summing sub-steps
  apply_drives(d->time);
  mj_forward(m, d);
}

MujocoState MujocoMechanism::save() const {
  const mjModel* m = engine_->model;
  const mjData* d = engine_->data;
  MujocoState s;
  s.model_digest = model_digest_;
  s.time = d->time;
  s.qpos = copy_of(d->qpos, m->nq);
  s.qvel = copy_of(d->qvel, m->nv);
  s.act = copy_of(d->act, m->na);
  s.qacc_warmstart = copy_of(d->qacc_warmstart, m->nv);
  s.ctrl = copy_of(d->ctrl, m->nu);
  s.qfrc_applied = copy_of(d->qfrc_applied, m->nv);
  s.xfrc_applied = copy_of(d->xfrc_applied, 6 * m->nbody);
  s.mocap_pos = copy_of(d->mocap_pos, 3 * m->nmocap);
  s.mocap_quat = copy_of(d->mocap_quat, 4 * m->nmocap);
  s.userdata = copy_of(d->userdata, m->nuserdata);
  return s;
}

void MujocoMechanism::restore(const MujocoState& s) {
  const mjModel* m = engine_->model;
  mjData* d = engine_->data;
  if (s.model_digest != model_digest_) {
    throw InputError(file_ + ": the checkpoint was written with another mechanism model (" +
                     s.model_digest + ", this one " + model_digest_ +
                     "); restart with the MJCF files that wrote it");
  }
  d->time = s.time;
  copy_back(s.qpos, d->qpos, m->nq, "qpos", file_);
  copy_back(s.qvel, d->qvel, m->nv, "qvel", file_);
  copy_back(s.act, d->act, m->na, "act", file_);
  copy_back(s.qacc_warmstart, d->qacc_warmstart, m->nv, "qacc_warmstart", file_);
  copy_back(s.ctrl, d->ctrl, m->nu, "ctrl", file_);
  copy_back(s.qfrc_applied, d->qfrc_applied, m->nv, "qfrc_applied", file_);
  copy_back(s.xfrc_applied, d->xfrc_applied, 6 * m->nbody, "xfrc_applied", file_);
  copy_back(s.mocap_pos, d->mocap_pos, 3 * m->nmocap, "mocap_pos", file_);
  copy_back(s.mocap_quat, d->mocap_quat, 4 * m->nmocap, "mocap_quat", file_);
  copy_back(s.userdata, d->userdata, m->nuserdata, "userdata", file_);
  // The derived quantities (body poses and velocities, mass matrix) as advance() left them.
  // mj_forward also leaves its own solution in the warm start (mj_fwdConstraint does), solved
  // from the saved warm start rather than from the one before it: put back the saved bits.
  mj_forward(m, d);
  copy_back(s.qacc_warmstart, d->qacc_warmstart, m->nv, "qacc_warmstart", file_);
}

}  // namespace clod
