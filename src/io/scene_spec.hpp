#pragma once
// SceneSpec: a scene file turned into plain, validated structs in SI units. Every default of a
// scene key lives in the struct that owns it (here, or the engine's Interaction, FactorySpec,
// SimulationSettings, ...), with its unit; io/scene_key_tables maps the keys onto the members,
// and a test checks that docs/scene.md gives the same keys and defaults.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "contact/material_table.hpp"
#include "math/vec3.hpp"
#include "motion/prescribed_motion.hpp"
#include "neighbor/domain.hpp"
#include "particles/factory.hpp"
#include "particles/size_distribution.hpp"
#include "solver/simulation_settings.hpp"

namespace clod {

/// Ends a run whose funnel has stopped discharging (cohesive soil arching over its outlet), so
/// that it never runs on silently to end_time: once every factory has finished, the particle
/// mass in the region went down by less than `min_discharge` of itself over `window` while it is
/// more than `residue` of all particle mass (checked every stop check_interval; see
/// analysis/clog_window.hpp).
struct ClogSpec {
  std::string mesh;             ///< region = this mesh's bounding box; empty: box_min..box_max
  Vec3 box_min, box_max;        ///< m, the explicit region
  double window = 0.3;          ///< s
  double residue = 0.02;        ///< fraction of the particle mass that may stay (on the walls)
  double min_discharge = 0.05;  ///< fraction of the region's mass a discharging funnel loses
  std::string where;            ///< "file:line: simulation.stop.clog" for later errors

  bool operator==(const ClogSpec&) const = default;
};

/// Ends a run before end_time once everything has settled: all factories done, t >= after,
/// and the kinetic energy below the threshold (checked every check_interval).
struct StopSpec {
  double kinetic_energy = 0.0;               ///< J, total; 0 = use the per-particle value
  double kinetic_energy_per_particle = 0.0;  ///< J
  double after = 0.0;                        ///< s
  double check_interval = 0.0;               ///< s; 0 = every 1 % of end_time
  std::optional<ClogSpec> clog;              ///< clog detection; empty = none
  /// m/s; > 0: settled also needs the median particle displacement between two checks, over
  /// the time between them, below this speed (a creeping pile has little kinetic energy)
  double creep_speed = 0.0;

  bool operator==(const StopSpec&) const = default;
};

/// Accepts initial overlaps deeper than simulation.initial_overlap and pushes them apart
/// first: until `time` every particle's speed is capped at `max_speed` (its spin at
/// max_speed / radius), so the stored elastic energy leaves slowly instead of in one step.
struct RelaxSpec {
  double time = 0.0;       ///< s
  double max_speed = 0.1;  ///< m/s

  bool operator==(const RelaxSpec&) const = default;
};

/// `simulation:`. What the engine has a setting for takes the engine's default (one source).
struct SimulationSpec {
  std::optional<double> time_step;                   ///< s; empty = auto (rayleigh_fraction x T_R)
  double rayleigh_fraction = 0.2;                    ///< (-) used by auto
  bool allow_large_time_step = false;                ///< accept time_step > 0.4 T_R
  double end_time = 0.0;                             ///< s (a scene must give it)
  Vec3 gravity = SimulationSettings{}.gravity;       ///< m/s^2
  std::uint64_t seed = 1;                            ///< random generators (particle boxes)
  double skin = SimulationSettings{}.skin;           ///< m; 0 = adaptive
  int sort_every = SimulationSettings{}.sort_every;  ///< spatial sort every this many rebuilds
  std::optional<StopSpec> stop;                      ///< settle criterion; empty = run to end_time
  /// Deepest initial overlap accepted, as a fraction of the smaller radius (particle-particle)
  /// or of the particle's radius (wall, mesh). A settled soil bed has up to ~8 %.
  double initial_overlap = 0.2;
  std::optional<RelaxSpec> relax_overlaps;  ///< empty = deeper overlaps are refused
  /// (-) fraction of its radius a particle may move in a step; 0 = off
  double max_step_motion = SimulationSettings{}.max_step_motion;
  /// (-) kinetic energy / energy put in that stops a run; 0 = off. On in scenes, unlike the
  /// engine's setting (0): a scene's particles get no velocity the energy budget cannot see.
  double max_energy_gain = 10.0;

  bool operator==(const SimulationSpec&) const = default;
};

struct InteractionSpec {
  std::string material_a, material_b;
  Interaction values;
  int line = 0;
};

struct WallSpec {
  enum class Type { kPlane, kBox };
  Type type = Type::kPlane;
  Vec3 point, normal;  ///< plane: a point and the normal towards the particles
  Vec3 min, max;       ///< box: particles inside
  std::string material;
  std::string where;  ///< "file:line" for later errors
};

struct ParticleSourceSpec {
  /// A CSV source's tag without `tag:`: each row keeps the file's own.
  static constexpr int kTagFromFile = -1;
  enum class Kind { kSingle, kCsv, kBox };
  Kind kind = Kind::kSingle;
  std::string material;  ///< material name (kSingle, kBox; kCsv: optional override)
  std::string where;     ///< "file:line: particles[k]" for later errors
  // kSingle
  Vec3 position, velocity, angular_velocity;  ///< m, m/s, rad/s
  double radius = 0.0;                        ///< m
  int tag = 0;                                ///< (-) kCsv: kTagFromFile or an override
  // kCsv
  std::string csv_path;  ///< resolved against the scene file's folder
  // kBox
  Vec3 box_min, box_max;
  std::size_t count = 0;
  SizeDistribution size;
  std::optional<std::uint64_t> seed;  ///< empty: derived from simulation.seed
};

/// `motion: {type: rolling, ...}` as a scene gives it; rolling_wheel() makes the motion.
struct RollingWheelSpec {
  Vec3 velocity;                                      ///< m/s of the axle
  Vec3 axle{0, 1, 0};                                 ///< the wheel's axis (any length but zero)
  Vec3 hub;                                           ///< m, a point of the axle at start_time
  double radius = 0.0;                                ///< m, hub to rim
  double slip = 0.0;                                  ///< (-) omega = (1 + slip) |v| / radius
  double start_time = PrescribedMotion{}.start_time;  ///< s
  double stop_time = PrescribedMotion{}.stop_time;    ///< s
};

/// A tool: where its triangles come from, how it is placed, and how it moves.
struct MeshSpec {
  std::string name;
  std::string stl_path;  ///< resolved against the scene folder; empty for a shape
  double scale = 1.0;    ///< STL coordinates x scale = metres
  std::string shape;     ///< plate, box, cylinder, funnel, punch-square, punch-cone, punch-bionic
  std::vector<std::pair<std::string, double>> shape_params;      ///< dimensions in m, counts
  std::vector<std::pair<std::string, std::string>> shape_words;  ///< words (bionic mapping)
  std::string material;
  Vec3 translate;  ///< applied after rotate (m)
  Vec3 rotate_axis{0, 0, 1};
  double rotate_angle = 0.0;  ///< rad, about rotate_about
  Vec3 rotate_about;
  Vec3 reference_point;        ///< torques in forces.csv are about this point (m, at t = 0)
  std::string check = "auto";  ///< closed, surface, none; auto: surface for open shapes
  PrescribedMotion motion;
  std::string where;
};

struct FactorySceneSpec {
  FactorySpec spec;      ///< material index and density filled in by the builder
  std::string material;  ///< material name
  std::string where;     ///< "file:line: factories[k]"
};

/// A slab of the domain whose particles are written more often than the whole state, e.g. the
/// vertical section through a hole for velocity maps: DIR/section.csv, particles.csv's columns.
struct SectionSpec {
  Vec3 min, max;          ///< m
  double interval = 0.0;  ///< s between frames (> 0)

  bool operator==(const SectionSpec&) const = default;
};

struct OutputSpec {
  double interval = 0.0;             ///< s between frames; 0 = only the first and last state
  bool particles_csv = true;         ///< DIR/particles.csv
  bool vtk = false;                  ///< DIR/particles/*.vtu + particles.pvd
  double checkpoint_interval = 0.0;  ///< s between DIR/checkpoint/latest.ckpt; 0 = final only
  bool forces_csv = true;            ///< DIR/forces.csv: wrench on every mesh at every frame
  std::optional<SectionSpec> section;
  double forces_interval = 0.0;  ///< s between forces.csv rows; 0 = at every frame
  double vtk_interval = 0.0;     ///< s between VTK frames; 0 = with every frame of `interval`

  bool operator==(const OutputSpec&) const = default;
};

/// A joint of the mechanism moved at a prescribed rate from start_time on.
struct JointDriveSpec {
  std::string joint;
  double rate = 0.0;        ///< rad/s (hinge) or m/s (slide)
  double start_time = 0.0;  ///< s
};

/// A multibody mechanism (MJCF, simulated by MuJoCo) that moves some of the meshes and feels
/// the particles' wrench on them. Meshes bound to a body have no motion: of their own.
struct MechanismSpec {
  std::string mjcf_path;                                    ///< resolved against the scene folder
  double coupling_interval = 0.0;                           ///< s; 0 = every DEM step
  std::vector<std::pair<std::string, std::string>> bodies;  ///< mesh name -> MJCF body name
  std::vector<JointDriveSpec> drives;
  std::string where;  ///< "file:line: mechanism" for later errors
};

struct SceneSpec {
  std::string file;      ///< path of the scene file
  std::string resolved;  ///< the scene as YAML after --set overrides (copied to DIR/scene.yaml)
  SimulationSpec simulation;
  Domain domain;
  std::vector<Material> materials;
  std::vector<InteractionSpec> interactions;
  std::vector<WallSpec> walls;
  std::vector<ParticleSourceSpec> particles;
  std::vector<FactorySceneSpec> factories;
  std::vector<MeshSpec> meshes;
  OutputSpec output;
  std::optional<MechanismSpec> mechanism;
};

/// Reads and validates a scene. `overrides` are "dotted.path=yaml-value" strings applied first
/// (list entries by index: particles.0.csv=bed.csv). Throws SceneError.
SceneSpec load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

/// The same from YAML text; `file` names it in messages and anchors relative paths.
SceneSpec parse_scene(const std::string& text, const std::string& file,
                      const std::vector<std::string>& overrides = {});

}  // namespace clod
