#include "io/scene_builder.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "io/mesh_builder.hpp"
#include "io/particle_csv.hpp"
#include "io/scene_error.hpp"
#include "io/scene_limits.hpp"
#include "particles/box_fill.hpp"
#include "solver/initial_state.hpp"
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

/// Where a scene particle comes from, to name it in messages: particles[source], the
/// index-th particle of that entry (a CSV row carries its id in the file).
struct ParticleOrigin {
  std::uint32_t source = 0;
  std::uint32_t index = 0;
  std::int64_t csv_id = -1;
};

struct CollectedParticles {
  std::vector<ParticleSpec> specs;
  std::vector<ParticleOrigin> origins;
};

CollectedParticles collect_particles(const SceneSpec& scene, const MaterialIndex& index) {
  CollectedParticles collected;
  std::vector<ParticleSpec>& out = collected.specs;
  auto origin = [&](std::size_t source, std::size_t i, std::int64_t csv_id = -1) {
    collected.origins.push_back(
        {static_cast<std::uint32_t>(source), static_cast<std::uint32_t>(i), csv_id});
  };
  for (std::size_t k = 0; k < scene.particles.size(); ++k) {
    const ParticleSourceSpec& src = scene.particles[k];
    switch (src.kind) {
      case ParticleSourceSpec::Kind::kSingle:
        out.push_back({src.position, src.velocity, src.angular_velocity, src.radius,
                       index.find(src.material, src.where + ".material"), src.tag});
        origin(k, 0);
        break;
      case ParticleSourceSpec::Kind::kCsv: {
        const int override_material =
            src.material.empty() ? -1 : index.find(src.material, src.where + ".material");
        std::size_t row_index = 0;
        for (const CsvParticle& row : read_particle_csv_last_time(src.csv_path)) {
          const int material = override_material >= 0
                                   ? override_material
                                   : index.find(row.material, src.csv_path + ": column 'material'");
          out.push_back({row.position, row.velocity, row.angular_velocity, row.radius, material,
                         src.tag >= 0 ? src.tag : row.tag});
          origin(k, row_index++, row.id);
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
        request.stop_at_first_failure = true;  // one that fails is an error: do not try the rest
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
          origin(k, p);
        }
        break;
      }
    }
  }
  return collected;
}

/// "particles[1]", "particles[2] (particle 17 of its box)",
/// "particles[0] (bed.csv, data row 14, id 5120)".
std::string describe_origin(const SceneSpec& scene, const ParticleOrigin& o) {
  const ParticleSourceSpec& src = scene.particles[o.source];
  const std::string entry = "particles[" + std::to_string(o.source) + "]";
  switch (src.kind) {
    case ParticleSourceSpec::Kind::kSingle:
      return entry;
    case ParticleSourceSpec::Kind::kCsv:
      return entry + " (" + std::filesystem::path(src.csv_path).filename().string() +
             ", data row " + std::to_string(o.index + 1) + ", id " + std::to_string(o.csv_id) + ")";
    case ParticleSourceSpec::Kind::kBox:
      return entry + " (particle " + std::to_string(o.index) + " of its box)";
  }
  return entry;
}

/// "walls[0] (box, the face x = min)" for plane w of the scene's walls.
std::string describe_plane(const SceneSpec& scene, std::size_t plane) {
  std::size_t first = 0;
  for (std::size_t k = 0; k < scene.walls.size(); ++k) {
    const std::size_t planes = scene.walls[k].type == WallSpec::Type::kBox ? 6 : 1;
    if (plane < first + planes) {
      const std::string entry = "walls[" + std::to_string(k) + "]";
      if (planes == 1) return entry;
      const std::size_t face = plane - first;
      return entry + ", the box's face " + std::string(1, "xyz"[face / 2]) +
             (face % 2 == 0 ? " = min" : " = max");
    }
    first += planes;
  }
  return "wall plane " + std::to_string(plane);
}

/// Refuses a starting state with deep overlaps, particles behind walls or inside tools, or
/// coincident particles (see solver/initial_state.hpp), naming the worst ones and the fix.
void check_initial_state(const SceneSpec& scene, const Simulation& sim,
                         const std::vector<ParticleOrigin>& origins,
                         const std::vector<bool>& closed) {
  const double limit = scene.simulation.initial_overlap;
  const InitialStateReport report = inspect_initial_state(
      sim.particles(), sim.domain(), sim.walls(), sim.meshes(), sim.materials(), limit, closed);
  if (report.ok()) return;
  const bool relaxed = scene.simulation.relax_overlaps.has_value();
  if (relaxed && report.only_overlaps()) return;
  const Particles& p = sim.particles();
  // Slots are still the order of the scene's particles (no rebuild yet); ids equal slots.
  auto name = [&](std::size_t slot) {
    return "particle " + std::to_string(p.id[slot]) + " = " +
           (slot < origins.size() ? describe_origin(scene, origins[slot]) : std::string("?"));
  };
  auto at = [&](std::size_t slot) {
    const Vec3& x = p.position[slot];
    return "(" + fixed(x.x) + ", " + fixed(x.y) + ", " + fixed(x.z) + ")";
  };
  std::string list;
  for (const InitialFinding& f : report.findings) {
    list += "\n  - ";
    switch (f.kind) {
      case InitialFinding::Kind::kCoincident:
        list += name(f.particle) + " and " + name(f.other) + " are at the same point " +
                at(f.particle) + ": remove the duplicate";
        break;
      case InitialFinding::Kind::kBehindWall:
        list += name(f.particle) + " at " + at(f.particle) + " lies outside " +
                describe_plane(scene, f.other) + ", its centre " + fixed(f.overlap) +
                " m behind the plane: move it to the particles' side or move the wall";
        break;
      case InitialFinding::Kind::kInsideMesh:
        list += name(f.particle) + " at " + at(f.particle) + " lies inside the solid mesh '" +
                sim.meshes()[f.other].name + "': move the tool (translate) or the particle";
        break;
      case InitialFinding::Kind::kPair:
        list += name(f.particle) + " and " + name(f.other) + " overlap by " + fixed(f.overlap) +
                " m, " + fixed(100.0 * f.fraction) + " % of the smaller radius";
        break;
      case InitialFinding::Kind::kWall:
        list += name(f.particle) + " overlaps " + describe_plane(scene, f.other) + " by " +
                fixed(f.overlap) + " m, " + fixed(100.0 * f.fraction) + " % of its radius";
        break;
      case InitialFinding::Kind::kMesh:
        list += name(f.particle) + " overlaps mesh '" + sim.meshes()[f.other].name + "' by " +
                fixed(f.overlap) + " m, " + fixed(100.0 * f.fraction) + " % of its radius";
        break;
    }
  }
  if (report.count > report.findings.size()) {
    list += "\n  - ... " + std::to_string(report.count - report.findings.size()) + " more";
  }
  std::string fix;
  if (report.overlaps > 0) {
    fix =
        "\nReleased in the first step, an overlap this deep throws the particles apart at high "
        "speed. Move them apart (a particle listed twice? a radius or a position in the wrong "
        "unit?), accept deeper overlaps with simulation.initial_overlap (now " +
        fixed(limit) +
        ", a fraction of the smaller radius), or push them apart slowly first with "
        "simulation.relax_overlaps: {time: 0.01, max_speed: 0.1}";
    if (!report.only_overlaps()) fix += " (which cannot help the particles outside walls or tools)";
    fix += ".";
  }
  throw SceneError(scene.file + ": particles: the starting state is not physical (" +
                   std::to_string(report.count) + " problem" + (report.count == 1 ? "" : "s") +
                   "):" + list + fix);
}

/// Refuses particle counts the machine cannot hold and radii beyond kMaxRadius before anything
/// is allocated; returns the particles the factories will insert (estimated for a mass).
double check_requested_sizes(const SceneSpec& scene, const MaterialIndex& index,
                             const MaterialTable& table, std::size_t planes) {
  auto too_large = [&](const std::string& where, double r) {
    throw SceneError(where + ": a radius of " + fixed(r) +
                     " m is larger than any particle Clod simulates (" + fixed(kMaxRadius) +
                     " m); radii are in metres (a 1.5 mm grain is 1.5e-3)");
  };
  double total = 0.0, largest = 0.0;
  std::string largest_where;
  auto count = [&](double n, const std::string& where) {
    total += n;
    if (n > largest) {
      largest = n;
      largest_where = where;
    }
  };
  for (const ParticleSourceSpec& src : scene.particles) {
    if (src.kind == ParticleSourceSpec::Kind::kSingle) {
      if (src.radius > kMaxRadius) too_large(src.where + ".radius", src.radius);
      count(1.0, src.where);
    } else if (src.kind == ParticleSourceSpec::Kind::kBox) {
      if (src.size.max_radius() > kMaxRadius)
        too_large(src.where + ".radius", src.size.max_radius());
      count(static_cast<double>(src.count), src.where + ".count");
    }
  }
  double factories = 0.0;
  for (const FactorySceneSpec& f : scene.factories) {
    if (f.spec.size.max_radius() > kMaxRadius)
      too_large(f.where + ".radius", f.spec.size.max_radius());
    FactorySpec spec = f.spec;
    spec.density = table.material(index.find(f.material, f.where + ".material")).density;
    const double n = factory_particle_estimate(spec);
    factories += n;
    count(n, f.where + (spec.count > 0 ? ".count" : ".mass"));
  }
  if (largest > 0.0) check_particle_memory(total, planes, largest_where);
  return factories;
}

void check_collected_radii(const SceneSpec& scene, const CollectedParticles& collected) {
  for (std::size_t i = 0; i < collected.specs.size(); ++i) {
    const double r = collected.specs[i].radius;
    if (!(r <= kMaxRadius)) {
      throw SceneError(scene.file + ": " + describe_origin(scene, collected.origins[i]) +
                       ": a radius of " + fixed(r) +
                       " m is larger than any particle Clod simulates (" + fixed(kMaxRadius) +
                       " m); radii are in metres (a 1.5 mm grain is 1.5e-3)");
    }
  }
}

/// Refuses a run of more particle-steps than any machine makes in decades: a mistake.
void check_run_length(const SceneSpec& scene, const BuiltScene& built, double particles) {
  const double steps = built.end_time / built.time_step;
  if (!std::isfinite(steps)) return;  // the step count itself is refused by the run
  const double work = steps * particles;
  if (work > kMaxParticleSteps) {
    throw SceneError(scene.file + ": simulation.end_time: " + fixed(steps) + " steps of " +
                     fixed(built.time_step) + " s for " + fixed(particles) + " particles are " +
                     fixed(work) + " particle-steps, about " + fixed(work / 1e8 / 3.156e7) +
                     " years even at 10^8 particle-steps/s; shorten end_time, check the time "
                     "step (set by the materials' density and shear_modulus with time_step: "
                     "auto), coarsen the particles or lower their count");
  }
}

/// A particle that starts faster than the time step can follow is refused before the run:
/// it would cross more than simulation.max_step_motion of its radius in the first step.
void check_initial_speeds(const SceneSpec& scene, const CollectedParticles& collected,
                          const std::vector<FactorySpec>& factories, double dt) {
  const double limit = scene.simulation.max_step_motion;
  if (!(limit > 0.0)) return;
  auto refuse = [&](const std::string& where, double speed, double r) {
    throw SceneError(where + ": an initial speed of " + fixed(speed) +
                     " m/s moves a particle of radius " + fixed(r) + " m by " +
                     fixed(speed * dt / r) + " of its radius in one time step (" + fixed(dt) +
                     " s); more than simulation.max_step_motion (" + fixed(limit) +
                     ") cannot be resolved: it passes through particles and thin tool walls "
                     "(tunnelling). Lower the speed or the time step");
  };
  for (std::size_t i = 0; i < collected.specs.size(); ++i) {
    const ParticleSpec& p = collected.specs[i];
    const double speed = norm(p.velocity);
    if (speed * dt > limit * p.radius) {
      refuse(scene.file + ": " + describe_origin(scene, collected.origins[i]), speed, p.radius);
    }
  }
  for (std::size_t k = 0; k < factories.size(); ++k) {
    const double speed = norm(factories[k].velocity), r = factories[k].size.min_radius();
    if (speed * dt > limit * r) refuse(scene.factories[k].where + ".velocity", speed, r);
  }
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
  // Counts and sizes against the machine before the box fills and CSV files allocate.
  const double factory_particles = check_requested_sizes(scene, index, table, walls.size());
  const CollectedParticles collected = collect_particles(scene, index);
  const std::vector<ParticleSpec>& particles = collected.specs;
  check_particle_memory(static_cast<double>(particles.size()) + factory_particles, walls.size(),
                        scene.file + ": particles: and factories:");
  check_collected_radii(scene, collected);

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
  check_run_length(scene, built, static_cast<double>(particles.size()) + factory_particles);
  check_initial_speeds(scene, collected, factories, built.time_step);

  SimulationSettings settings;
  settings.time_step = built.time_step;
  settings.gravity = sim.gravity;
  settings.skin = sim.skin;
  settings.sort_every = sim.sort_every;
  settings.max_step_motion = sim.max_step_motion;
  settings.max_energy_gain = sim.max_energy_gain;
  if (sim.relax_overlaps) {
    settings.relax_time = sim.relax_overlaps->time;
    settings.relax_speed = sim.relax_overlaps->max_speed;
  }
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
  std::vector<bool> closed;
  for (MeshBody& m : meshes) {
    closed.push_back(check_closed_and_oriented(m.local).ok);
    built.simulation->add_mesh(std::move(m));
  }
  check_initial_state(scene, *built.simulation, collected.origins, closed);
  return built;
}

}  // namespace clod
