#include "io/mechanism_loader.hpp"

#include <filesystem>

#include "io/scene_key_tables.hpp"

namespace clod {

MechanismSpec parse_mechanism(const YamlReader& r, const std::string& scene_dir,
                              const std::vector<MeshSpec>& meshes) {
  r.allow_only(key_names(mechanism_keys()));
  MechanismSpec spec;
  spec.where = r.file() + ":" + std::to_string(r.line()) + ": mechanism";
  const std::filesystem::path mjcf(r.text("mjcf"));
  spec.mjcf_path =
      mjcf.is_absolute() ? mjcf.string() : (scene_dir / mjcf).lexically_normal().string();
  if (scene_dir.empty() && !mjcf.is_absolute()) spec.mjcf_path = mjcf.string();
  if (!std::filesystem::exists(spec.mjcf_path)) {
    r.fail("mjcf", "no file " + spec.mjcf_path + " (paths are relative to the scene file)");
  }
  read_keys(r, mechanism_keys(), spec);

  const YamlReader bodies = r.child("bodies");
  bodies.expect_map();
  for (const auto& [mesh, body_entry] : bodies.entries()) {
    const std::string body = body_entry.as_text();
    const MeshSpec* found = nullptr;
    std::string names;
    for (const MeshSpec& m : meshes) {
      if (m.name == mesh) found = &m;
      names += (names.empty() ? "" : ", ") + m.name;
    }
    if (!found) {
      bodies.fail(mesh.c_str(), "no mesh named '" + mesh + "' (meshes: " +
                                    (names.empty() ? std::string("none") : names) + ")");
    }
    if (found->motion.kind != PrescribedMotion::Kind::kFixed) {
      bodies.fail(mesh.c_str(), "mesh '" + mesh +
                                    "' has a motion: of its own; remove it, the mechanism moves "
                                    "the mesh");
    }
    spec.bodies.emplace_back(mesh, body);
  }
  if (spec.bodies.empty()) bodies.fail("bind at least one mesh to a body (MESH: BODY)");

  if (r.has("drives")) {
    const YamlReader drives = r.child("drives");
    drives.expect_sequence();
    for (std::size_t k = 0; k < drives.size(); ++k) {
      const YamlReader d = drives.at(k);
      d.allow_only(key_names(drive_keys()));
      JointDriveSpec drive;
      read_keys(d, drive_keys(), drive);
      spec.drives.push_back(drive);
    }
  }
  return spec;
}

}  // namespace clod
