#pragma once
// VTK XML files for ParaView: particles as an UnstructuredGrid of vertices (.vtu, raw appended
// binary) and a .pvd collection that indexes the frames by time.
#include <string>
#include <vector>

#include "particles/particles.hpp"

namespace clod {

/// The bytes of one .vtu frame (point data: id, radius, material, tag, velocity,
/// angular_velocity, force).
std::string particles_vtu(const Particles& particles);

struct PvdEntry {
  double time = 0.0;
  std::string file;  ///< relative to the .pvd
};
std::string pvd_collection(const std::vector<PvdEntry>& entries);

}  // namespace clod
