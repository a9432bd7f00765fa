#include "holeform/devices.hpp"

#include <cctype>
#include <stdexcept>

#include "geometry/stl.hpp"

namespace clod {

HoleformDevice generated_device(const std::string& name, PunchKind kind,
                                const SeederParams& seeder) {
  HoleformDevice d;
  d.name = name;
  d.study = punch_kind_name(kind);
  PunchSpec spec;
  spec.kind = kind;
  spec.size() = {seeder.punch_length, seeder.punch_width, seeder.punch_thickness};
  d.punch = spec;
  return d;
}

void make_device_mesh(HoleformDevice& device) {
  if (device.punch) {
    device.mesh = make_punch(*device.punch);
    return;
  }
  StlReadOptions options;
  options.scale = device.stl_scale;
  TriangleMesh mesh = read_stl(device.stl, options);
  const MeshCheck check = check_closed_and_oriented(mesh);
  if (!check.ok) {
    throw std::runtime_error(
        device.stl + ": the punch must be a closed, outward-oriented solid: " + check.message);
  }
  // The punch frame by the bounding box: the root (the highest point) at z = 0 and the axis
  // through the middle of the box, which is where the seeder puts its mounting point.
  const Aabb box = bounding_box(mesh);
  translate(mesh, {-box.center().x, -box.center().y, -box.max.z});
  device.mesh = std::move(mesh);
}

SeederParams seeder_for_device(const SeederParams& seeder, const HoleformDevice& device) {
  SeederParams s = seeder;
  const Vec3 size = bounding_box(device.mesh).size();
  s.punch_length = size.z;
  s.punch_width = size.x;
  s.punch_thickness = size.y;
  return s;
}

bool valid_device_name(const std::string& name) {
  if (name.empty() || name.front() == '.' || name == "bed" || name == "figures") return false;
  if (name == "blank" || name == "sensitivity") return false;
  if (name.rfind("replicate-", 0) == 0) return false;  // the replicates' folders
  for (const char c : name) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
    if (!ok) return false;
  }
  return true;
}

}  // namespace clod
