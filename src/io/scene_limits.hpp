#pragma once
// Sizes a scene asks for, checked against the machine before anything is allocated: a count of
// 10^9 particles is refused in a millisecond with the memory it would need, instead of hanging
// in the box fill or failing later with std::bad_alloc.
#include <cstddef>
#include <string>

#include "io/scene_spec.hpp"

namespace clod {

/// Memory a run needs per particle (bytes), beside 64 bytes per wall plane (the contact history
/// of each particle with each plane). Measured: 2.7 kB in a loose box fill, 3.4 kB in a settled
/// bed (particle store, neighbour list with its contact history, per-pair forces, the cell
/// grid, the checkpoint copy); a longer adaptive skin lists more pairs, hence the margin.
inline constexpr double kBytesPerParticle = 4096.0;
/// Particle indices are 32-bit in the neighbour search.
inline constexpr double kMaxParticles = 2147483647.0;
/// A run of more particle-steps than this (about 30 years at 10^8 particle-steps/s, far above
/// what one machine does) is refused as a mistake.
inline constexpr double kMaxParticleSteps = 1e17;
/// The largest particle radius (m). Clod's contact law and calibrated parameters are for
/// grains of micrometres to decimetres; a larger radius is almost always a unit mistake.
inline constexpr double kMaxRadius = 10.0;

/// Physical memory of this machine (bytes), from sysconf; 0 if unknown.
double physical_memory_bytes();

/// "1.5 GB", "23.4 GB", "4.1 TB".
std::string format_bytes(double bytes);

/// Particles a factory inserts in all: its count, or its mass over the mean particle mass
/// (estimated from the size distribution with a fixed seed).
double factory_particle_estimate(const FactorySpec& spec);

/// Throws SceneError when `particles` particles (and `planes` wall planes) would need more
/// memory than the machine has, or more than kMaxParticles. `where` ("file:line: key") names
/// where the count comes from.
void check_particle_memory(double particles, std::size_t planes, const std::string& where);

}  // namespace clod
