#include "io/scene_limits.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "io/scene_error.hpp"

namespace clod {

double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

std::string format_bytes(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 6) {
    bytes /= 1000.0;
    ++u;
  }
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g %s", bytes, units[u]);
  return buffer;
}

double factory_particle_estimate(const FactorySpec& spec) {
  if (spec.count > 0 || !(spec.mass > 0.0) || !(spec.density > 0.0)) {
    return static_cast<double>(spec.count);
  }
  std::mt19937_64 rng(12345);
  double volume = 0.0;
  constexpr int kSamples = 256;
  for (int k = 0; k < kSamples; ++k) {
    const double r = spec.size.sample(rng);
    volume += 4.0 / 3.0 * M_PI * r * r * r;
  }
  return std::ceil(spec.mass / (spec.density * volume / kSamples));
}

void check_particle_memory(double particles, std::size_t planes, const std::string& where) {
  char count[32];
  std::snprintf(count, sizeof count, "%.4g", particles);
  const double per_particle = kBytesPerParticle + 64.0 * static_cast<double>(planes);
  const double needed = particles * per_particle;
  const double memory = physical_memory_bytes();
  if (particles > kMaxParticles) {
    throw SceneError(where + ": the scene would have " + count +
                     " particles, more than Clod can index (2^31 - 1), and they would need about " +
                     format_bytes(needed) + " of memory" +
                     (memory > 0.0 ? " (this machine has " + format_bytes(memory) + ")" : "") +
                     "; lower the count");
  }
  if (memory > 0.0 && needed > memory) {
    throw SceneError(where + ": the scene would have " + count + " particles, which need about " +
                     format_bytes(needed) + " of memory (" + format_bytes(per_particle) +
                     " each); this machine has " + format_bytes(memory) + ", enough for about " +
                     std::to_string(static_cast<long long>(memory / per_particle)) +
                     " particles. Lower the count (or the mass of a factory), or run on a "
                     "larger machine");
  }
}

}  // namespace clod
