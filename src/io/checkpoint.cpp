#include "io/checkpoint.hpp"

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "version.hpp"

namespace clod {

namespace {

constexpr char kMagic[8] = {'C', 'L', 'O', 'D', 'C', 'K', 'P', 'T'};

class Writer {
 public:
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void vector(const std::vector<T>& v) {
    value(static_cast<std::uint64_t>(v.size()));
    bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void text(const std::string& s) {
    value(static_cast<std::uint64_t>(s.size()));
    bytes_ += s;
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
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

}  // namespace

void write_checkpoint(const std::string& path, const SimulationState& s, const std::string& digest,
                      const std::string& physics_digest) {
  Writer w;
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
  w.value(static_cast<std::uint64_t>(s.listed_count));
  w.vector(s.wall_history);
  w.vector(s.neighbors.offsets);
  w.vector(s.neighbors.partner);
  w.vector(s.neighbors.history);
  w.value(static_cast<std::uint64_t>(s.neighbors.builds));
  w.value(static_cast<std::uint64_t>(s.factories.size()));
  for (const std::string& f : s.factories) w.text(f);
  w.vector(s.mesh_contacts.offsets);
  w.vector(s.mesh_contacts.candidate_mesh);
  w.vector(s.mesh_contacts.candidate_triangle);
  w.vector(s.mesh_contacts.slot_base);
  w.vector(s.mesh_contacts.slots);
  w.vector(s.mesh_contacts.world_at_build);
  // The payload's FNV-1a 64 digest as its last 16 hex digits: a damaged file is refused on
  // reading instead of restarting into a different run.
  write_file_atomically(path, w.bytes() + fnv1a_digest(w.bytes()));
}

LoadedCheckpoint read_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the checkpoint (check the path)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string bytes = buffer.str();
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
  s.mesh_contacts.slots = r.vector<MeshContactSlot>();
  s.mesh_contacts.world_at_build = r.vector<Vec3>();
  if (!r.done()) throw InputError(path + ": unexpected data after the checkpoint's end");
  const std::size_t n = p.position.size();
  for (std::size_t size : {p.velocity.size(), p.radius.size(), p.id.size(),
                           p.rolling_resistance.size(), s.reference_position.size()}) {
    if (size != n) throw InputError(path + ": inconsistent particle arrays; the file is damaged");
  }
  if (s.neighbors.offsets.size() != n + 1) {
    throw InputError(path + ": neighbour list does not match the particles; the file is damaged");
  }
  return out;
}

}  // namespace clod
