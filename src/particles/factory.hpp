#pragma once
// Particle factories: insert new particles in a region, at once or at a rate, never overlapping
// what is already there. Plain state plus a seeded generator, so a run (and a restart) inserts
// exactly the same particles.
#include <cstdint>
#include <functional>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "math/vec3.hpp"
#include "particles/particles.hpp"
#include "particles/size_distribution.hpp"

namespace clod {

struct FactorySpec {
  enum class Region {
    kBox,        ///< any point of [min, max]
    kRectangle,  ///< a horizontal rectangle [min.x, max.x] x [min.y, max.y] at height min.z
    kDisc,       ///< a horizontal disc of `disc_radius` around `centre`
  };
  std::string name;
  Region region = Region::kBox;
  Vec3 min, max;             ///< box / rectangle (m)
  Vec3 centre;               ///< disc centre (m)
  double disc_radius = 0.0;  ///< m
  int material = 0;
  double density = 0.0;  ///< kg/m^3 of the material, for mass targets
  int tag = 0;
  SizeDistribution size;
  Vec3 velocity;            ///< initial velocity of inserted particles (m/s)
  std::size_t count = 0;    ///< total particles to insert (0 when `mass` is given)
  double mass = 0.0;        ///< total mass to insert (kg), alternative to count
  double rate = 0.0;        ///< particles/s (count) or kg/s (mass); 0 = everything at once
  double start_time = 0.0;  ///< s
  int attempts_per_particle = 200;
  std::uint64_t seed = 1;
};

/// Is there room for a sphere at x of radius r beyond the particles (walls, meshes)?
using FreeSpace = std::function<bool(const Vec3& x, double r)>;

class ParticleFactory {
 public:
  explicit ParticleFactory(FactorySpec spec);

  /// The particles due by time t (inserted at most once per batch interval). `free_space` rejects
  /// places inside walls or tools; existing particles are avoided through `existing`.
  std::vector<ParticleSpec> due(double t, std::span<const Vec3> existing_centres,
                                std::span<const double> existing_radii,
                                const FreeSpace& free_space);

  bool finished() const;
  const FactorySpec& spec() const { return spec_; }
  std::size_t inserted() const { return inserted_; }
  double inserted_mass() const { return inserted_mass_; }
  /// Consecutive batches in which no particle found room while some were due.
  int stalled_batches() const { return stalled_; }

  /// State for checkpoints: counters and the generator, as text.
  std::string save() const;
  void restore(const std::string& state);

 private:
  double batch_interval() const;
  Vec3 sample_point(double r);
  double particle_mass(double r) const;

  FactorySpec spec_;
  std::mt19937_64 rng_;
  std::size_t inserted_ = 0;
  double inserted_mass_ = 0.0;
  double next_batch_ = 0.0;
  double pending_radius_ = 0.0;  // the radius drawn for the next particle (kept across batches)
  int stalled_ = 0;
};

}  // namespace clod
