#include "io/checkpoint.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <fstream>
#include <span>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "version.hpp"

namespace clod {

namespace {

constexpr char kMagic[8] = {'C', 'L', 'O', 'D', 'C', 'K', 'P', 'T'};

// Streams the payload into the file as it goes, with its digest: a checkpoint is as large as
// the state (about 120 MB for 200,000 particles), and assembling it in memory first (twice,
// with the digest appended) was the peak of a whole run's memory.
class Writer {
 public:
  explicit Writer(AtomicFile& file) : file_(file) {}
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes({reinterpret_cast<const char*>(&v), sizeof v});
  }
  template <class T>
  void vector(const std::vector<T>& v) {
    value(static_cast<std::uint64_t>(v.size()));
    elements(std::span<const T>(v));
  }
  /// The elements alone, without their count.
  template <class T>
  void elements(std::span<const T> v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes({reinterpret_cast<const char*>(v.data()), v.size_bytes()});
  }
  void text(const std::string& s) {
    value(static_cast<std::uint64_t>(s.size()));
    bytes(s);
  }
  /// The payload's digest so far.
  std::string digest() const { return digest_.hex(); }

 private:
  void bytes(std::string_view b) {
    digest_.add(b);
    file_.write(b);
  }
  AtomicFile& file_;
  Fnv1a digest_;
};

class Reader {
 public:
  Reader(std::string bytes, std::string path) : bytes_(std::move(bytes)), path_(std::move(path)) {}
  template <class T>
  T value() {
    T v;
    need(sizeof v);
    std::memcpy(&v, bytes_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  template <class T>
  std::vector<T> vector() {
    const auto n = value<std::uint64_t>();
    // n comes from the file: n * sizeof(T) must not wrap around before it is checked.
    if (n > (bytes_.size() - at_) / sizeof(T)) need(bytes_.size() - at_ + 1);
    std::vector<T> v(n);
    if (n > 0) std::memcpy(v.data(), bytes_.data() + at_, n * sizeof(T));  // data() may be null
    at_ += n * sizeof(T);
    return v;
  }
  std::string text() {
    const auto n = value<std::uint64_t>();
    need(n);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - at_) {
      throw InputError(path_ + ": checkpoint is truncated at byte " + std::to_string(at_) +
                       "; use an earlier checkpoint");
    }
  }
  std::string bytes_;
  std::string path_;
  std::size_t at_ = 0;
};

// Field by field, never a struct at once: padding bytes would make two identical states
// different files.
void write_vec3(Writer& w, const Vec3& v) {
  w.value(v.x);
  w.value(v.y);
  w.value(v.z);
}

Vec3 read_vec3(Reader& r) {
  const double x = r.value<double>(), y = r.value<double>(), z = r.value<double>();
  return {x, y, z};
}

// A list's history, whole entries as in a std::vector<ContactHistory>: the same bytes from a
// saved state and from the live list, which keeps its fields apart (PairHistory), unpacked a
// chunk at a time so that the live state is not copied whole.
void write_pair_history(Writer& w, const std::vector<ContactHistory>& history) {
  w.vector(history);
}

void write_pair_history(Writer& w, const PairHistory& history) {
  w.value(static_cast<std::uint64_t>(history.size()));
  std::array<ContactHistory, 1024> chunk;
  for (std::size_t first = 0; first < history.size(); first += chunk.size()) {
    const std::span<ContactHistory> part(chunk.data(),
                                         std::min(chunk.size(), history.size() - first));
    history.unpack(first, part);
    w.elements(std::span<const ContactHistory>(part));
  }
}

// MeshContactSlot has 4 padding bytes after its mesh index, which hold whatever the memory
// held: written as a block, two identical states would give different files.
void write_slots(Writer& w, const std::vector<MeshContactSlot>& slots) {
  static_assert(sizeof(ContactHistory) == 8 * sizeof(double), "ContactHistory has no padding");
  w.value(static_cast<std::uint64_t>(slots.size()));
  for (const MeshContactSlot& slot : slots) {
    w.value(slot.mesh);
    write_vec3(w, slot.normal);
    w.value(slot.history);
  }
}

std::vector<MeshContactSlot> read_slots(Reader& r) {
  const auto n = r.value<std::uint64_t>();
  std::vector<MeshContactSlot> slots;
  for (std::uint64_t k = 0; k < n; ++k) {  // one by one: a damaged count meets the file's end
    MeshContactSlot slot;
    slot.mesh = r.value<std::int32_t>();
    slot.normal = read_vec3(r);
    slot.history = r.value<ContactHistory>();
    slots.push_back(slot);
  }
  return slots;
}

void write_mechanism(Writer& w, const MechanismState& m) {
  const MujocoState& j = m.mujoco;
  w.text(j.model_digest);
  w.value(j.time);
  for (const std::vector<double>* v :
       {&j.qpos, &j.qvel, &j.act, &j.qacc_warmstart, &j.ctrl, &j.qfrc_applied, &j.xfrc_applied,
        &j.mocap_pos, &j.mocap_quat, &j.userdata}) {
    w.vector(*v);
  }
  w.value(m.next_exchange);
  w.value(m.steps_in_interval);
  w.value(static_cast<std::uint64_t>(m.bodies.size()));
  for (const CoupledBodyState& b : m.bodies) {
    w.value(b.body);
    for (const Vec3* v : {&b.force_sum, &b.torque_sum, &b.external_force, &b.external_torque,
                          &b.last_force, &b.last_torque}) {
      write_vec3(w, *v);
    }
  }
  w.value(static_cast<std::uint64_t>(m.meshes.size()));
  for (const DrivenMeshState& s : m.meshes) {
    w.value(s.mesh);
    w.value(s.sample_time);
    write_vec3(w, s.pose.position);
    for (double q :
         {s.pose.orientation.w, s.pose.orientation.x, s.pose.orientation.y, s.pose.orientation.z}) {
      w.value(q);
    }
    write_vec3(w, s.velocity.linear);
    write_vec3(w, s.velocity.angular);
    write_vec3(w, s.velocity.point);
  }
}

MechanismState read_mechanism(Reader& r) {
  MechanismState m;
  MujocoState& j = m.mujoco;
  j.model_digest = r.text();
  j.time = r.value<double>();
  for (std::vector<double>* v :
       {&j.qpos, &j.qvel, &j.act, &j.qacc_warmstart, &j.ctrl, &j.qfrc_applied, &j.xfrc_applied,
        &j.mocap_pos, &j.mocap_quat, &j.userdata}) {
    *v = r.vector<double>();
  }
  m.next_exchange = r.value<double>();
  m.steps_in_interval = r.value<std::int64_t>();
  // Entries are read one by one (each read checks what is left), so a damaged count runs
  // into the end of the file instead of asking for an absurd allocation.
  const auto bodies = r.value<std::uint64_t>();
  for (std::uint64_t k = 0; k < bodies; ++k) {
    CoupledBodyState b;
    b.body = r.value<std::int32_t>();
    for (Vec3* v : {&b.force_sum, &b.torque_sum, &b.external_force, &b.external_torque,
                    &b.last_force, &b.last_torque}) {
      *v = read_vec3(r);
    }
    m.bodies.push_back(b);
  }
  const auto meshes = r.value<std::uint64_t>();
  for (std::uint64_t k = 0; k < meshes; ++k) {
    DrivenMeshState s;
    s.mesh = r.value<std::uint64_t>();
    s.sample_time = r.value<double>();
    s.pose.position = read_vec3(r);
    s.pose.orientation.w = r.value<double>();
    s.pose.orientation.x = r.value<double>();
    s.pose.orientation.y = r.value<double>();
    s.pose.orientation.z = r.value<double>();
    s.velocity.linear = read_vec3(r);
    s.velocity.angular = read_vec3(r);
    s.velocity.point = read_vec3(r);
    m.meshes.push_back(s);
  }
  return m;
}

/// One writer for SimulationState and SimulationStateView (same member names).
template <class State>
void write_state(const std::string& path, const State& s, const std::string& digest,
                 const std::string& physics_digest,
                 const std::optional<MechanismState>& mechanism) {
  AtomicFile file(path);
  Writer w(file);
  for (char c : kMagic) w.value(c);
  w.value(kCheckpointFormat);
  w.text(kVersion);
  w.text(digest);
  w.text(physics_digest);
  w.value(s.time);
  w.value(s.step);
  w.value(s.skin);
  w.value(static_cast<std::uint64_t>(s.lost));
  const Particles& p = s.particles;
  w.value(p.next_id());
  w.vector(p.position);
  w.vector(p.velocity);
  w.vector(p.angular_velocity);
  w.vector(p.force);
  w.vector(p.torque);
  w.vector(p.rolling_resistance);
  w.vector(p.radius);
  w.vector(p.mass);
  w.vector(p.inertia);
  w.vector(p.inv_mass);
  w.vector(p.inv_inertia);
  w.vector(p.material);
  w.vector(p.tag);
  w.vector(p.id);
  w.vector(s.reference_position);
  w.vector(s.listed_radius);
  w.value(static_cast<std::uint64_t>(s.listed_count));
  w.vector(s.wall_history);
  w.vector(s.neighbors.offsets);
  w.vector(s.neighbors.partner);
  write_pair_history(w, s.neighbors.history);
  w.value(static_cast<std::uint64_t>(s.neighbors.builds));
  w.value(static_cast<std::uint64_t>(s.factories.size()));
  for (const std::string& f : s.factories) w.text(f);
  w.vector(s.mesh_contacts.offsets);
  w.vector(s.mesh_contacts.candidate_mesh);
  w.vector(s.mesh_contacts.candidate_triangle);
  w.vector(s.mesh_contacts.slot_base);
  write_slots(w, s.mesh_contacts.slots);
  w.vector(s.mesh_contacts.world_at_build);
  w.vector(s.mesh_contacts.reference_position);
  w.value(s.mesh_contacts.skin);
  w.value(static_cast<std::uint8_t>(mechanism ? 1 : 0));
  if (mechanism) write_mechanism(w, *mechanism);
  // The payload's FNV-1a 64 digest as its last 16 hex digits: a damaged file is refused on
  // reading instead of restarting into a different run.
  file.write(w.digest());
  file.commit();
}

}  // namespace

void write_checkpoint(const std::string& path, const SimulationState& state,
                      const std::string& digest, const std::string& physics_digest,
                      const std::optional<MechanismState>& mechanism) {
  write_state(path, state, digest, physics_digest, mechanism);
}

void write_checkpoint(const std::string& path, const SimulationStateView& state,
                      const std::string& digest, const std::string& physics_digest,
                      const std::optional<MechanismState>& mechanism) {
  write_state(path, state, digest, physics_digest, mechanism);
}

LoadedCheckpoint read_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the checkpoint (check the path)");
  // Straight into one string of the file's size (a stringstream and its copy were two more).
  in.seekg(0, std::ios::end);
  const std::streamoff file_size = in.tellg();
  in.seekg(0, std::ios::beg);
  std::string bytes;
  if (file_size >= 0) {
    bytes.resize(static_cast<std::size_t>(file_size));
    if (file_size > 0 && !in.read(bytes.data(), file_size)) {
      throw InputError(path + ": cannot read the checkpoint (check the file)");
    }
  } else {  // not seekable (a pipe): read it as it comes
    in.clear();
    std::stringstream buffer;
    buffer << in.rdbuf();
    bytes = buffer.str();
  }
  return parse_checkpoint(std::move(bytes), path);
}

LoadedCheckpoint parse_checkpoint(std::string bytes, const std::string& path) {
  constexpr std::size_t kDigest = 16;  // hex digits of the FNV-1a 64 payload digest
  if (bytes.size() < sizeof kMagic + kDigest ||
      bytes.compare(0, sizeof kMagic, kMagic, sizeof kMagic) != 0) {
    throw InputError(path + ": not a Clod checkpoint");
  }
  // The format first: a file from another format has another layout (format 2 had no digest),
  // and calling it damaged would send the user looking for a fault that is not there.
  std::uint32_t format = 0;
  std::memcpy(&format, bytes.data() + sizeof kMagic, sizeof format);
  if (format != kCheckpointFormat) {
    throw InputError(path + ": checkpoint in format " + std::to_string(format) + "; this is Clod " +
                     kVersion + ", which reads format " + std::to_string(kCheckpointFormat) +
                     " only: restart it with the Clod that wrote it, or start the run "
                     "again");
  }
  const std::string stored = bytes.substr(bytes.size() - kDigest);
  bytes.resize(bytes.size() - kDigest);
  if (fnv1a_digest(bytes) != stored) {
    throw InputError(path +
                     ": checkpoint is damaged (its checksum does not match its "
                     "contents); use an earlier checkpoint or start the run again");
  }
  Reader r(std::move(bytes), path);
  for (char c : kMagic) {
    if (r.value<char>() != c) throw InputError(path + ": not a Clod checkpoint");
  }
  r.value<std::uint32_t>();  // the format, checked above
  LoadedCheckpoint out;
  out.clod_version = r.text();
  if (out.clod_version != kVersion) {
    throw InputError(path + ": checkpoint written by Clod " + out.clod_version + " (format " +
                     std::to_string(format) + "); this is Clod " + kVersion + " (format " +
                     std::to_string(kCheckpointFormat) +
                     "): restart it with that version, or start the run again");
  }
  out.scene_digest = r.text();
  out.physics_digest = r.text();
  SimulationState& s = out.state;
  s.time = r.value<double>();
  s.step = r.value<std::int64_t>();
  s.skin = r.value<double>();
  s.lost = r.value<std::uint64_t>();
  Particles& p = s.particles;
  p.set_next_id(r.value<std::int64_t>());
  p.position = r.vector<Vec3>();
  p.velocity = r.vector<Vec3>();
  p.angular_velocity = r.vector<Vec3>();
  p.force = r.vector<Vec3>();
  p.torque = r.vector<Vec3>();
  p.rolling_resistance = r.vector<double>();
  p.radius = r.vector<double>();
  p.mass = r.vector<double>();
  p.inertia = r.vector<double>();
  p.inv_mass = r.vector<double>();
  p.inv_inertia = r.vector<double>();
  p.material = r.vector<int>();
  p.tag = r.vector<int>();
  p.id = r.vector<std::int64_t>();
  s.reference_position = r.vector<Vec3>();
  s.listed_radius = r.vector<double>();
  s.listed_count = r.value<std::uint64_t>();
  s.wall_history = r.vector<ContactHistory>();
  s.neighbors.offsets = r.vector<std::size_t>();
  s.neighbors.partner = r.vector<std::uint32_t>();
  s.neighbors.history = r.vector<ContactHistory>();
  s.neighbors.builds = r.value<std::uint64_t>();
  const auto factories = r.value<std::uint64_t>();
  for (std::uint64_t k = 0; k < factories; ++k) s.factories.push_back(r.text());
  s.mesh_contacts.offsets = r.vector<std::uint32_t>();
  s.mesh_contacts.candidate_mesh = r.vector<std::uint32_t>();
  s.mesh_contacts.candidate_triangle = r.vector<std::uint32_t>();
  s.mesh_contacts.slot_base = r.vector<std::int32_t>();
  s.mesh_contacts.slots = read_slots(r);
  s.mesh_contacts.world_at_build = r.vector<Vec3>();
  s.mesh_contacts.reference_position = r.vector<Vec3>();
  s.mesh_contacts.skin = r.value<double>();
  const auto has_mechanism = r.value<std::uint8_t>();
  if (has_mechanism > 1) throw InputError(path + ": checkpoint is damaged (mechanism)");
  if (has_mechanism == 1) out.mechanism = read_mechanism(r);
  if (!r.done()) throw InputError(path + ": unexpected data after the checkpoint's end");
  const std::size_t n = p.position.size();
  for (std::size_t size :
       {p.velocity.size(), p.radius.size(), p.id.size(), p.rolling_resistance.size(),
        s.reference_position.size(), s.listed_radius.size()}) {
    if (size != n) throw InputError(path + ": inconsistent particle arrays; the file is damaged");
  }
  if (s.neighbors.offsets.size() != n + 1) {
    throw InputError(path + ": neighbour list does not match the particles; the file is damaged");
  }
  return out;
}

}  // namespace clod
