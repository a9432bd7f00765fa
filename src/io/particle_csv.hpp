#pragma once
// particles.csv: one row per particle per output time,
//   time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,radius,material,tag
// (SI units; f = contact force on the particle; material by name). Numbers are written in the
// shortest form that reads back to the same double, so a saved bed reloads exactly.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "math/vec3.hpp"
#include "particles/particles.hpp"

namespace clod {

inline constexpr const char* kParticleCsvHeader =
    "time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,radius,material,tag";

struct CsvParticle {
  double time = 0.0;
  std::int64_t id = 0;
  Vec3 position, velocity, angular_velocity, force;
  double radius = 0.0;
  std::string material;
  int tag = 0;
};

/// Rows of the last time in the file. Throws SceneError naming file, line and column.
std::vector<CsvParticle> read_particle_csv_last_time(const std::string& path);

/// The same from a stream; `path` names it in messages.
std::vector<CsvParticle> parse_particle_csv_last_time(std::istream& in, const std::string& path);

/// Appends one frame of rows (no header).
/// Appends one frame; with `box_min`/`box_max` only the particles whose centre lies inside.
void write_particle_csv_frame(std::ostream& out, double time, const Particles& particles,
                              const std::vector<std::string>& material_names,
                              const Vec3* box_min = nullptr, const Vec3* box_max = nullptr);

}  // namespace clod
