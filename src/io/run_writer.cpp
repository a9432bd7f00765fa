#include "io/run_writer.hpp"

#include <cstdio>
#include <stdexcept>

#include "core/error.hpp"
#include "geometry/plane_cut.hpp"

#include "io/atomic_file.hpp"
#include "io/json_text.hpp"
#include "io/particle_csv.hpp"

namespace clod {

RunWriter::RunWriter(std::filesystem::path dir, const std::string& resolved_scene,
                     RunWriterOptions options, std::vector<std::string> material_names,
                     bool overwrite)
    : folder_(std::move(dir), overwrite),
      dir_(folder_.dir()),
      options_(options),
      material_names_(std::move(material_names)) {
  write_file_atomically(dir_ / "scene.yaml", resolved_scene + "\n");
  if (options_.particles_csv) {
    csv_.open(dir_ / "particles.csv", std::ios::binary | std::ios::trunc);
    if (!csv_)
      throw InputError((dir_ / "particles.csv").string() +
                       ": cannot create; choose a writable --out");
    csv_ << kParticleCsvHeader << '\n';
  }
  if (options_.vtk) create_folder(dir_ / "particles", "--out");
}

void RunWriter::commit() {
  folder_.commit();
  dir_ = folder_.dir();
}

void RunWriter::write_frame(const Simulation& simulation) {
  if (options_.forces_with_frames) write_forces(simulation);
  if (options_.particles_csv) {
    write_particle_csv_frame(csv_, simulation.time(), simulation.particles(), material_names_);
    csv_.flush();
    if (!csv_)
      throw InternalError((dir_ / "particles.csv").string() + ": write failed (disk full?)");
  }
  if (options_.vtk_with_frames) write_vtk_frame(simulation);
  ++frames_;
}

void RunWriter::write_vtk_frame(const Simulation& simulation) {
  if (!options_.vtk) return;
  const auto& meshes = simulation.meshes();
  char name[64];
  std::snprintf(name, sizeof name, "particles/particles_%06zu.vtu", vtk_frames_);
  write_file_atomically(dir_ / name, particles_vtu(simulation.particles()));
  pvd_.push_back({simulation.time(), name, 0});
  if (!meshes.empty()) {
    std::snprintf(name, sizeof name, "particles/meshes_%06zu.vtp", vtk_frames_);
    write_file_atomically(dir_ / name, meshes_vtp(meshes));
    pvd_.push_back({simulation.time(), name, 1});
  }
  write_file_atomically(dir_ / "particles.pvd", pvd_collection(pvd_));
  ++vtk_frames_;
}

void RunWriter::write_forces(const Simulation& simulation) {
  const auto& meshes = simulation.meshes();
  if (options_.forces_csv && !meshes.empty()) {
    if (!forces_.is_open()) {
      forces_.open(dir_ / "forces.csv", std::ios::binary | std::ios::trunc);
      if (!forces_)
        throw InputError((dir_ / "forces.csv").string() +
                         ": cannot create; choose a writable --out");
      forces_ << "time,mesh,fx,fy,fz,tx,ty,tz\n";
      forces_.precision(10);
    }
    for (std::size_t m = 0; m < meshes.size(); ++m) {
      const Wrench w = simulation.mesh_wrench(m);
      forces_ << simulation.time() << ',' << meshes[m].name << ',' << w.force.x << ',' << w.force.y
              << ',' << w.force.z << ',' << w.torque.x << ',' << w.torque.y << ',' << w.torque.z
              << '\n';
    }
    forces_.flush();
  }
}

void RunWriter::write_section(const Simulation& simulation) {
  if (!options_.section) return;
  if (!section_.is_open()) {
    section_.open(dir_ / "section.csv", std::ios::binary | std::ios::trunc);
    if (!section_)
      throw InputError((dir_ / "section.csv").string() +
                       ": cannot create; choose a writable --out");
    section_ << kParticleCsvHeader << '\n';
  }
  write_particle_csv_frame(section_, simulation.time(), simulation.particles(), material_names_,
                           &options_.section_min, &options_.section_max);
  section_.flush();
  if (!section_)
    throw InternalError((dir_ / "section.csv").string() + ": write failed (disk full?)");
  write_section_meshes(simulation);
}

void RunWriter::write_section_meshes(const Simulation& simulation) {
  // The tools' outline in the section: where the mid-plane of the section box across its
  // thinnest side cuts each mesh (a slab |y - y0| < h has the plane y = y0).
  if (simulation.meshes().empty()) return;
  const std::filesystem::path path = dir_ / "section_meshes.csv";
  if (!section_meshes_.is_open()) {
    section_meshes_.open(path, std::ios::binary | std::ios::trunc);
    if (!section_meshes_)
      throw InputError(path.string() + ": cannot create; choose a writable --out");
    section_meshes_ << "time,mesh,ax,ay,az,bx,by,bz\n";
    section_meshes_.precision(9);
  }
  const Vec3 size = options_.section_max - options_.section_min;
  const int axis = size.x <= size.y && size.x <= size.z ? 0 : (size.y <= size.z ? 1 : 2);
  const Vec3 normal{axis == 0 ? 1.0 : 0.0, axis == 1 ? 1.0 : 0.0, axis == 2 ? 1.0 : 0.0};
  const Vec3 point = 0.5 * (options_.section_min + options_.section_max);
  for (const MeshBody& mesh : simulation.meshes()) {
    for (const Segment& s : cut_by_plane(mesh.world, mesh.local.triangles, point, normal)) {
      section_meshes_ << simulation.time() << ',' << mesh.name << ',' << s.a.x << ',' << s.a.y
                      << ',' << s.a.z << ',' << s.b.x << ',' << s.b.y << ',' << s.b.z << '\n';
    }
  }
  section_meshes_.flush();
  if (!section_meshes_) throw InternalError(path.string() + ": write failed (disk full?)");
}

void RunWriter::write_run_json(const nlohmann::json& record) const {
  write_file_atomically(dir_ / "run.json", json_text(record, 2) + "\n");
}

}  // namespace clod
