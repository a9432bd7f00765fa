#include "io/scene_builder.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "io/mesh_builder.hpp"
#include "io/particle_csv.hpp"
#include "io/scene_error.hpp"
#include "particles/box_fill.hpp"
#include "solver/time_step.hpp"

namespace clod {

namespace {

std::string fixed(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

class MaterialIndex {
 public:
  explicit MaterialIndex(const SceneSpec& scene) : file_(scene.file) {
    for (std::size_t k = 0; k < scene.materials.size(); ++k) {
      index_[scene.materials[k].name] = static_cast<int>(k);
      names_.push_back(scene.materials[k].name);
    }
  }
  int find(const std::string& name, const std::string& where) const {
    const auto it = index_.find(name);
    if (it == index_.end()) {
      std::string known;
      for (const auto& n : names_) known += (known.empty() ? "" : ", ") + n;
      throw SceneError(where + ": unknown material '" + name + "'; materials defined: " + known);
    }
    return it->second;
  }
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::string file_;
  std::map<std::string, int> index_;
  std::vector<std::string> names_;
};

void add_walls(const SceneSpec& scene, const MaterialIndex& index, std::vector<PlaneWall>& walls,
               std::vector<std::string>& names) {
  for (std::size_t k = 0; k < scene.walls.size(); ++k) {
    const WallSpec& w = scene.walls[k];
    const int material = index.find(w.material, w.where + ".material");
    const int group = static_cast<int>(k);
    if (w.type == WallSpec::Type::kPlane) {
      walls.push_back({w.point, w.normal, material, group, {}});
      names.push_back("wall" + std::to_string(k));
    } else {
      // Six inward-facing planes; particles stay inside the box.
      for (int a = 0; a < 3; ++a) {
        Vec3 n;
        n[a] = 1.0;
        walls.push_back({w.min, n, material, group, {}});
        walls.push_back({w.max, -n, material, group, {}});
      }
      names.push_back("box" + std::to_string(k));
    }
  }
}

std::vector<ParticleSpec> collect_particles(const SceneSpec& scene, const MaterialIndex& index) {
  std::vector<ParticleSpec> out;
  for (std::size_t k = 0; k < scene.particles.size(); ++k) {
    const ParticleSourceSpec& src = scene.particles[k];
    switch (src.kind) {
      case ParticleSourceSpec::Kind::kSingle:
        out.push_back({src.position, src.velocity, src.angular_velocity, src.radius,
                       index.find(src.material, src.where + ".material"), src.tag});
        break;
      case ParticleSourceSpec::Kind::kCsv: {
        const int override_material =
            src.material.empty() ? -1 : index.find(src.material, src.where + ".material");
        for (const CsvParticle& row : read_particle_csv_last_time(src.csv_path)) {
          const int material = override_material >= 0
                                   ? override_material
                                   : index.find(row.material, src.csv_path + ": column 'material'");
          out.push_back({row.position, row.velocity, row.angular_velocity, row.radius, material,
                         src.tag >= 0 ? src.tag : row.tag});
        }
        break;
      }
      case ParticleSourceSpec::Kind::kBox: {
        std::vector<Vec3> centres;
        std::vector<double> radii;
        for (const ParticleSpec& p : out) {
          centres.push_back(p.position);
          radii.push_back(p.radius);
        }
        BoxFillRequest request;
        request.min = src.box_min;
        request.max = src.box_max;
        request.count = src.count;
        request.size = src.size;
        request.seed = src.seed.value_or(scene.simulation.seed * 1000003ULL + k);
        const BoxFillResult fill = fill_box(request, centres, radii);
        if (fill.failed > 0) {
          throw SceneError(
              src.where + ": could place only " + std::to_string(fill.centres.size()) + " of " +
              std::to_string(src.count) +
              " non-overlapping particles in the box; enlarge box.min/max or lower count");
        }
        const int material = index.find(src.material, src.where + ".material");
        for (std::size_t p = 0; p < fill.centres.size(); ++p) {
          out.push_back({fill.centres[p], src.velocity, {}, fill.radii[p], material, src.tag});
        }
        break;
      }
    }
  }
  return out;
}

}  // namespace

BuiltScene build_scene(const SceneSpec& scene) {
  const MaterialIndex index(scene);
  MaterialTable table(scene.materials);
  std::set<std::pair<int, int>> defined;
  for (const InteractionSpec& in : scene.interactions) {
    const std::string where = scene.file + ":" + std::to_string(in.line) + ": interactions";
    const int a = index.find(in.material_a, where);
    const int b = index.find(in.material_b, where);
    if (!defined.insert({std::min(a, b), std::max(a, b)}).second) {
      throw SceneError(where + ": the pair [" + in.material_a + ", " + in.material_b +
                       "] is defined twice; keep one entry");
    }
    table.set_interaction(a, b, in.values);
  }

  BuiltScene built;
  built.material_names = index.names();
  std::vector<PlaneWall> walls;
  add_walls(scene, index, walls, built.wall_names);
  const std::vector<ParticleSpec> particles = collect_particles(scene, index);

  // Every pair of materials that can meet needs interaction parameters.
  std::set<int> particle_materials, wall_materials;
  for (const ParticleSpec& p : particles) particle_materials.insert(p.material);
  std::vector<MeshBody> meshes;
  for (const MeshSpec& m : scene.meshes) {
    MeshBody body;
    body.name = m.name;
    body.local = build_mesh(m);
    body.material = index.find(m.material, m.where + ".material");
    body.motion = m.motion;
    body.reference_point_local = m.reference_point;
    wall_materials.insert(body.material);
    built.mesh_names.push_back(m.name);
    meshes.push_back(std::move(body));
  }
  std::vector<FactorySpec> factories;
  for (const FactorySceneSpec& f : scene.factories) {
    FactorySpec spec = f.spec;
    if (scene.domain.bounded) {
      const bool disc = spec.region == FactorySpec::Region::kDisc;
      const Vec3 lo = disc ? spec.centre - Vec3{spec.disc_radius, spec.disc_radius, 0} : spec.min;
      const Vec3 hi = disc ? spec.centre + Vec3{spec.disc_radius, spec.disc_radius, 0} : spec.max;
      if (scene.domain.outside(lo) || scene.domain.outside(hi)) {
        throw SceneError(f.where +
                         ".region: the region reaches outside domain.min/max; move it or "
                         "enlarge the domain");
      }
    }
    spec.material = index.find(f.material, f.where + ".material");
    spec.density = table.material(spec.material).density;
    particle_materials.insert(spec.material);
    factories.push_back(spec);
  }
  for (const PlaneWall& w : walls) wall_materials.insert(w.material);
  auto require = [&](int a, int b) {
    if (table.has_interaction(a, b)) return;
    const std::string& na = built.material_names[static_cast<std::size_t>(a)];
    const std::string& nb = built.material_names[static_cast<std::size_t>(b)];
    throw SceneError(scene.file + ": interactions: no entry for the material pair [" + na + ", " +
                     nb + "]; add - {materials: [" + na + ", " + nb +
                     "], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.0, "
                     "surface_energy: 0.0}");
  };
  for (int a : particle_materials) {
    for (int b : particle_materials) require(a, b);
    for (int b : wall_materials) require(a, b);
  }

  // Time step against the Rayleigh time of the smallest particle of each material.
  built.rayleigh_time = INFINITY;
  for (const ParticleSpec& p : particles) {
    const Material& m = table.material(p.material);
    built.rayleigh_time = std::min(built.rayleigh_time,
                                   rayleigh_time(p.radius, m.density, m.shear_modulus, m.poisson));
  }
  for (const FactorySpec& f : factories) {
    const Material& m = table.material(f.material);
    built.rayleigh_time =
        std::min(built.rayleigh_time,
                 rayleigh_time(f.size.min_radius(), m.density, m.shear_modulus, m.poisson));
  }
  const SimulationSpec& sim = scene.simulation;
  if (sim.time_step) {
    built.time_step = *sim.time_step;
    const double fraction = built.time_step / built.rayleigh_time;
    if (fraction > kMaxRayleighFraction && !sim.allow_large_time_step) {
      throw SceneError(scene.file + ": simulation.time_step: " + fixed(built.time_step) + " s is " +
                       fixed(100.0 * fraction) + " % of the Rayleigh time " +
                       fixed(built.rayleigh_time) + " s, above the stable limit of " +
                       fixed(100.0 * kMaxRayleighFraction) +
                       " %; use time_step: auto, a value below " +
                       fixed(kMaxRayleighFraction * built.rayleigh_time) +
                       " s, or set allow_large_time_step: true if you know better");
    }
  } else {
    if (!std::isfinite(built.rayleigh_time)) {
      throw SceneError(scene.file +
                       ": simulation.time_step: auto needs particles to estimate the "
                       "Rayleigh time; give a time_step in seconds");
    }
    if (sim.rayleigh_fraction > kMaxRayleighFraction && !sim.allow_large_time_step) {
      throw SceneError(scene.file + ": simulation.rayleigh_fraction: above " +
                       fixed(kMaxRayleighFraction) +
                       "; lower it or set allow_large_time_step: true");
    }
    built.time_step = sim.rayleigh_fraction * built.rayleigh_time;
  }
  built.end_time = sim.end_time;

  SimulationSettings settings;
  settings.time_step = built.time_step;
  settings.gravity = sim.gravity;
  settings.skin = sim.skin;
  settings.sort_every = sim.sort_every;
  built.simulation =
      std::make_unique<Simulation>(std::move(table), scene.domain, std::move(walls), settings);
  for (const ParticleSpec& p : particles) {
    if (scene.domain.outside(p.position)) {
      throw SceneError(scene.file + ": particles: a particle at (" + fixed(p.position.x) + ", " +
                       fixed(p.position.y) + ", " + fixed(p.position.z) +
                       ") lies outside domain.min/max; move it or enlarge the domain");
    }
    built.simulation->add_particle(p);
  }
  for (const FactorySpec& f : factories) built.simulation->add_factory(f);
  for (MeshBody& m : meshes) built.simulation->add_mesh(std::move(m));
  return built;
}

}  // namespace clod
