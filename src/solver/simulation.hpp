#pragma once
// Simulation: the particles, what they touch, and the step that advances them.
//   step: kick + drift -> (rebuild once two particles may have used up their shares of the
//         skin) -> pair forces -> reduce
//   pair forces: one row of the half list per task, results stored per pair
//   reduce: per particle, in a fixed order, pairs then walls, then the closing half kick
// Three parallel loops per step: few barriers, so a busy machine slows the run gracefully.
// Every phase is timed into `timers`.
#include <cstdint>
#include <utility>
#include <vector>

#include "contact/contact_history.hpp"
#include "contact/material_table.hpp"
#include "geometry/mesh_body.hpp"
#include "geometry/plane_wall.hpp"
#include "neighbor/domain.hpp"
#include "neighbor/neighbor_list.hpp"
#include "particles/factory.hpp"
#include "particles/particles.hpp"
#include "solver/mesh_contacts.hpp"
#include "solver/pair_batch.hpp"
#include "solver/pair_shares.hpp"
#include "solver/phase_timers.hpp"
#include "solver/simulation_settings.hpp"
#include "solver/thread_split.hpp"

namespace clod {

/// Everything that evolves during a run, for checkpoints: restoring it continues the run
/// exactly as if it had not stopped.
struct SimulationState {
  double time = 0.0;
  std::int64_t step = 0;
  double skin = 0.0;
  std::size_t lost = 0;
  Particles particles;
  std::vector<Vec3> reference_position;
  std::vector<double> listed_radius;  ///< per particle: its radius plus its share of the skin
  std::size_t listed_count = 0;
  std::vector<ContactHistory> wall_history;
  NeighborList::Saved neighbors;
  std::vector<std::string> factories;  ///< ParticleFactory::save() of each factory
  MeshContacts::Saved mesh_contacts;
};

/// The same state, read in place for writing a checkpoint: the particles and the neighbour list
/// are the live ones, not copies (which would double a large run's memory at every checkpoint).
/// The members have SimulationState's names, so that one writer serves both.
struct SimulationStateView {
  double time = 0.0;
  std::int64_t step = 0;
  double skin = 0.0;
  std::size_t lost = 0;
  const Particles& particles;
  const std::vector<Vec3>& reference_position;
  const std::vector<double>& listed_radius;
  std::size_t listed_count = 0;
  const std::vector<ContactHistory>& wall_history;
  NeighborList::SavedView neighbors;
  std::vector<std::string> factories;
  MeshContacts::Saved mesh_contacts;
};

/// Force and torque on a tool, the torque about its reference point.
struct Wrench {
  Vec3 force, torque;
};

class Simulation {
 public:
  Simulation(MaterialTable materials, Domain domain, std::vector<PlaneWall> walls,
             SimulationSettings settings);

  /// Adds a particle; it joins the contact search at the next rebuild (at once before start).
  std::size_t add_particle(const ParticleSpec& spec);
  /// Adds a factory; it inserts its particles at the start of the steps when they are due.
  void add_factory(const FactorySpec& spec) { factories_.emplace_back(spec); }
  const std::vector<ParticleFactory>& factories() const { return factories_; }
  /// Adds a tool (before the first step); it is placed where its motion has it at t = 0.
  void add_mesh(MeshBody mesh);
  const std::vector<MeshBody>& meshes() const { return meshes_; }
  /// Hands mesh m a pose and velocity at the present time from a mechanism; from now on it
  /// moves with that twist until the next call (see MeshBody::set_sample).
  void drive_mesh(std::size_t m, const Pose& pose, const BodyVelocity& velocity) {
    meshes_.at(m).set_sample(time_, pose, velocity);
  }
  /// Gives mesh m back the sample a mechanism handed it at `sample_time` (a restart from a
  /// checkpoint) and places it where that sample has it now.
  void restore_mesh_sample(std::size_t m, double sample_time, const Pose& pose,
                           const BodyVelocity& velocity) {
    meshes_.at(m).set_sample(sample_time, pose, velocity);
    meshes_.at(m).place(time_);
  }
  /// Force and torque the particles exert on mesh m this step.
  Wrench mesh_wrench(std::size_t m) const;
  std::size_t active_mesh_contacts() const { return mesh_contacts_.active_contacts(); }
  const MeshContacts& mesh_contacts() const { return mesh_contacts_; }
  /// True when every factory has inserted all its particles.
  bool factories_finished() const;

  /// Builds the neighbour list and the initial forces. Called by the first step if needed.
  void initialize();
  /// Advances one time step.
  void step();

  double time() const { return time_; }
  std::int64_t step_index() const { return step_; }
  const SimulationSettings& settings() const { return settings_; }
  double skin() const { return skin_; }
  /// Bounds of the adaptive skin, as fractions of the smallest particle radius.
  static constexpr double kSkinFloor = 0.2, kSkinCeiling = 1.0;
  const Particles& particles() const { return particles_; }
  Particles& particles() { return particles_; }
  const MaterialTable& materials() const { return materials_; }
  const Domain& domain() const { return domain_; }
  const std::vector<PlaneWall>& walls() const { return walls_; }
  const NeighborList& neighbors() const { return neighbors_; }
  const PhaseTimers& timers() const { return timers_; }
  PhaseTimers& timers() { return timers_; }
  std::size_t lost_particles() const { return lost_; }
  /// Searches of the tools' candidates alone, without the particle list (since this process
  /// started: not in a checkpoint).
  std::size_t tool_rebuilds() const { return tool_rebuilds_; }

  /// The evolving state (after initialize()), and its restoration into a simulation built
  /// from the same scene. Throws InputError if the state does not fit the scene.
  SimulationState save_state() const;
  /// The state in place, valid until the simulation changes (for writing a checkpoint).
  SimulationStateView state_view() const;
  void restore_state(SimulationState state);

  /// Number of particle-particle and particle-wall contacts acting now.
  std::size_t active_pair_contacts() const;
  std::size_t active_wall_contacts() const;
  /// Translational plus rotational kinetic energy (J).
  double kinetic_energy() const;
  /// Total contact force the particles exert on the walls of one scene wall group (N).
  Vec3 wall_group_force(int group) const;

 private:
  /// Rebuilds the particle list. The tools' candidates are searched again too when
  /// `tools_stale` (they may miss a triangle now in range), or when the particles do not keep
  /// their slots and places (a sort, a loss, an insertion, a periodic wrap); otherwise kept.
  void rebuild(bool tools_stale = true);
  /// Searches only the tools' candidate triangles again, from where the particles are now.
  void rebuild_tool_candidates();
  /// The skin for the next list when the scene sets none: long enough for about eight steps
  /// at the fastest particle's speed, within [kSkinFloor, kSkinCeiling] x the smallest radius.
  double adaptive_skin() const;
  /// Each particle's radius plus its own share of the skin, by its speed, for the next list.
  void assign_listed_radii();
  /// Smallest particle radius, present or to come from a factory (m).
  double smallest_radius() const;
  void insert_due_particles();
  bool clear_of_tools(const Vec3& x, double r) const;
  // Run-time checks (simulation_checks.cpp): the cold paths that explain a broken state.
  [[noreturn]] void report_non_finite() const;
  [[noreturn]] void report_fast_particle() const;
  void start_energy_budget();
  void add_tool_work(double dt);
  /// Kinetic energy and gravity's work since the last rebuild (J), in one pass.
  std::pair<double, double> kinetic_and_gravity_work() const;
  void check_energy();
  /// Energy a particle of radius r can gain from forming cohesive contacts (J), an upper bound.
  double cohesion_allowance(double r) const;
  void compute_forces(double history_dt, bool kick);
  /// The pair loop, which also reduces each block of particles whose shares are all filed.
  void compute_pair_forces(double history_dt, bool kick);
  void pair_block(std::size_t block, PairBatch& batch, double history_dt);
  /// The threads' ranges of reduce blocks for this step (split_, block_range_), by the blocks'
  /// weights and the threads' speeds so far.
  void plan_thread_ranges(std::size_t threads);
  /// The blocks the pair loop left, then reduced one by one (reduce_block).
  void reduce_forces(double history_dt, bool kick);
  void reduce_block(std::size_t block, double history_dt, bool kick);
  /// reduce_first_row_ from the list (after a rebuild or a restore).
  void find_reduce_dependencies();
  /// The law over one thread's batch of pairs in reach, and their results filed in list order.
  void file_pair_batch(PairBatch& batch, std::size_t block, double history_dt);
  /// Marks, per particle, the walls it can reach before the next rebuild (from the reference
  /// positions), and empties the history of any other: the reduce then reads only those.
  void find_wall_candidates();

  Particles particles_;
  MaterialTable materials_;
  Domain domain_;
  std::vector<PlaneWall> walls_;
  std::vector<ParticleFactory> factories_;
  std::vector<MeshBody> meshes_;
  MeshContacts mesh_contacts_;
  std::vector<Vec3> mesh_block_force_, mesh_block_torque_;  // [block * meshes + mesh]
  SimulationSettings settings_;
  NeighborList neighbors_;
  PhaseTimers timers_;
  // Scratch of rebuild(), kept so that a rebuild allocates nothing (fresh buffers of this size
  // come from the kernel, and their first-touch page faults were a sizeable part of a rebuild).
  CellGrid sort_grid_;
  std::vector<std::size_t> rebuild_order_, rebuild_old_slot_;

  double skin_ = 0.0;
  double r_min_ = 5e-4;  // smallest particle radius, present or to come (m)
  double time_ = 0.0;
  std::int64_t step_ = 0;
  bool initialized_ = false;
  bool pending_insertions_ = false;
  std::size_t lost_ = 0;
  std::size_t tool_rebuilds_ = 0;
  std::vector<Vec3> reference_position_;      // positions at the last rebuild
  std::vector<double> listed_radius_;         // radius + share of the skin, at the last rebuild
  std::size_t listed_count_ = 0;              // particles in the store at the last rebuild
  std::vector<ContactHistory> wall_history_;  // [particle * walls + wall]
  // Scratch of rebuild(): the non-empty wall histories, [new slot * walls + wall] and the history.
  std::vector<std::pair<std::size_t, ContactHistory>> wall_history_kept_;
  std::vector<Vec3> wall_block_force_;  // [block * walls + wall], fixed-size particle blocks
  std::vector<std::uint64_t> wall_candidates_;  // per particle: bit w if wall w is within reach
  PairShares pair_shares_;                      // the j side's share of each acting pair
  std::vector<PairBatch> pair_batches_;         // per thread: the pair loop's batch
  // Per reduce block (kWallBlock particles): the first row with a partner in it, and whether the
  // pair loop reduced it this step; the blocks it did not, for reduce_forces().
  std::vector<std::size_t> reduce_first_row_;
  std::vector<std::uint8_t> reduce_done_;
  // Whether the pair loop reduces a reduce block on the way (this step's runs); per pair block,
  // the last reduce block its shares go to (from the list), and whether they take a pooled
  // buffer this step; per thread, its pair blocks holding a pooled buffer.
  std::vector<std::uint8_t> reduce_on_the_way_;
  std::vector<std::size_t> pair_last_reduce_;
  std::vector<std::uint8_t> pair_pooled_;
  std::vector<std::vector<std::size_t>> pooled_live_;
  std::vector<std::size_t> reduce_waiting_;
  // Each thread's range of reduce blocks, for the pair loop, the reduce and the integrate pass
  // (ThreadSplit); per reduce block, its weight for the split and the range it is in; per range,
  // its pair loop's seconds this step.
  ThreadSplit split_;
  std::vector<double> block_weight_;
  std::vector<std::size_t> block_range_;
  std::vector<double> range_busy_;
  std::vector<std::size_t> thread_rows_;  // rebuild(): the first row of each range, then n
  // step(): each range's part of the integrate pass's reductions, kept from step to step.
  struct DriftPartial {
    double moved_first = 0.0, moved_second = 0.0;  // its two largest excesses over the shares
    double tool_moved2 = 0.0;                      // its largest squared move from the tools'
    int too_fast = 0;
  };
  std::vector<DriftPartial> drift_partial_;
  double cohesive_gap_bound_ = 0.0;  // largest JKR range of any pair (m)
  // The energy check: all the energy that entered since the start (J), the tools' and walls'
  // work since the last check (J, counted as |power| dt), and gravity's work since the last
  // rebuild already counted (J).
  bool energy_tracking_ = false;
  double energy_budget_ = 0.0;
  double energy_input_ = 0.0;
  double gravity_work_counted_ = 0.0;
};

}  // namespace clod
