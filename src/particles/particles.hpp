#pragma once
// Particle store: structure of arrays, one vector per property, index = local slot.
// Slots are reordered (spatial sorting) and compacted (lost particles) only at neighbour-list
// rebuilds; `id` is the permanent identity that survives both.
#include <cstdint>
#include <span>
#include <vector>

#include "math/vec3.hpp"

namespace clod {

/// One particle as the scene or a factory describes it, before it joins the store.
struct ParticleSpec {
  Vec3 position;          ///< m
  Vec3 velocity;          ///< m/s
  Vec3 angular_velocity;  ///< rad/s
  double radius = 0.0;    ///< m
  int material = 0;       ///< index into the material table
  int tag = 0;            ///< user label (e.g. soil layer)
};

class Particles {
 public:
  std::vector<Vec3> position, velocity, angular_velocity, force, torque;
  std::vector<double> radius, mass, inertia;  // kg, kg m^2 (solid sphere: 2/5 m R^2)
  std::vector<double> inv_mass, inv_inertia;
  /// N m: the dry rolling resistance of the last force evaluation (the sum over the particle's
  /// contacts of the `edem` rolling torques with rolling_stick), applied with `torque` at each
  /// half kick of the spin.
  std::vector<double> rolling_resistance;
  std::vector<int> material, tag;
  std::vector<std::int64_t> id;

  std::size_t size() const { return position.size(); }
  bool empty() const { return position.empty(); }

  /// Appends a solid sphere of the given density (kg/m^3); returns its slot.
  std::size_t add(const ParticleSpec& spec, double density, std::int64_t particle_id);

  /// Reorders all arrays so that new slot k holds old slot order[k]; `order` may be shorter than
  /// size() (the slots it leaves out are dropped).
  void reorder(std::span<const std::size_t> order);

  /// The next unused particle id.
  std::int64_t next_id() const { return next_id_; }
  void set_next_id(std::int64_t next) { next_id_ = next; }

 private:
  std::int64_t next_id_ = 0;
};

}  // namespace clod
