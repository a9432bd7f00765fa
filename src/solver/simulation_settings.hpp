#pragma once
// The settings a Simulation runs with. Their own header, so that the scene's SimulationSpec
// takes its defaults from here (one source) without including the whole solver.
#include "math/vec3.hpp"

namespace clod {

struct SimulationSettings {
  double time_step = 1e-6;    ///< s
  Vec3 gravity{0, 0, -9.81};  ///< m/s^2
  double skin = 0.0;          ///< neighbour skin (m); 0 = adaptive, 20-100 % of the smallest radius
  int sort_every = 20;        ///< spatially sort particles every this many rebuilds
  /// A particle that moves more than this fraction of its radius in one step stops the run: its
  /// contacts cannot be resolved and it can pass through particles and thin tool walls. 0 = off.
  double max_step_motion = 0.5;
  /// The run stops once the kinetic energy exceeds this many times all the energy that entered
  /// (initial kinetic and elastic energy, an allowance for cohesion, gravity's and the tools'
  /// work, inserted particles): only an unstable integration gets there. 0 = off, the default
  /// here because code that writes velocities through particles() puts in energy the budget
  /// cannot see; scenes turn it on (simulation.max_energy_gain, SimulationSpec).
  double max_energy_gain = 0.0;
  /// Until relax_time (s) every particle's speed is capped at relax_speed (m/s) and its spin at
  /// relax_speed / radius, so that deep initial overlaps come apart slowly. 0 = no relaxation.
  double relax_time = 0.0;
  double relax_speed = 0.0;
  /// The pair loop runs the contact law over batches of pairs, in vector registers where it
  /// covers their models (src/contact/contact_batch.hpp). false: the scalar law, one pair at a
  /// time, which gives the same doubles (tests/solver/pair_batch_test.cpp); kept as the reference.
  bool batched_pair_law = true;
};

}  // namespace clod
