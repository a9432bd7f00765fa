#pragma once
// VTK XML files for ParaView: particles as an UnstructuredGrid of vertices (.vtu, raw appended
// binary) and a .pvd collection that indexes the frames by time.
#include <string>
#include <vector>

#include "geometry/mesh_body.hpp"
#include "particles/particles.hpp"

namespace clod {

/// The bytes of one .vtu frame (point data: id, radius, material, tag, velocity,
/// angular_velocity, force).
std::string particles_vtu(const Particles& particles);

/// The bytes of one .vtp frame holding every mesh at its present pose (cell data: mesh index).
std::string meshes_vtp(const std::vector<MeshBody>& meshes);

struct PvdEntry {
  double time = 0.0;
  std::string file;  ///< relative to the .pvd
  int part = 0;      ///< 0 particles, 1 meshes
};
std::string pvd_collection(const std::vector<PvdEntry>& entries);

}  // namespace clod
