#pragma once
// What is wrong with a starting state before any step is taken: overlaps too deep to be
// physical, particles behind a wall or inside a solid tool, coincident particles; and the
// elastic energy the overlaps store (the energy check counts it as energy put in).
//
// A deep overlap released in the first step throws the particles apart at a speed that grows
// as (overlap / R)^(5/4) sqrt(E*/rho): two glass beads started 90 % overlapped leave at
// hundreds of m/s. A particle behind a plane is pushed through it from the wrong side. A
// sphere that coincides with another has no contact normal (0/0: NaN at the first step).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "contact/material_table.hpp"
#include "geometry/mesh_body.hpp"
#include "geometry/plane_wall.hpp"
#include "neighbor/domain.hpp"
#include "particles/particles.hpp"

namespace clod {

struct InitialFinding {
  enum class Kind : std::uint8_t {
    kCoincident,  ///< two centres closer than 1e-9 of the smaller radius (no contact normal)
    kBehindWall,  ///< the centre lies behind a plane wall (outside a box)
    kInsideMesh,  ///< the centre lies inside a closed mesh (a solid tool)
    kPair,        ///< particle-particle overlap above the limit
    kWall,        ///< particle-wall overlap above the limit
    kMesh,        ///< particle-mesh overlap above the limit
  };
  Kind kind = Kind::kPair;
  std::size_t particle = 0;  ///< slot
  std::size_t other = 0;     ///< partner slot (kCoincident, kPair), plane (walls) or mesh index
  double overlap = 0.0;      ///< m; kBehindWall: how far the centre is behind the plane
  double fraction = 0.0;     ///< overlap / the smaller radius (pairs) or the particle's radius
};

struct InitialStateReport {
  /// The worst findings, at most kKept: coincident, behind a wall, inside a tool, then the
  /// overlaps, deepest first.
  std::vector<InitialFinding> findings;
  static constexpr std::size_t kKept = 8;
  std::size_t count = 0;        ///< findings in all
  std::size_t overlaps = 0;     ///< of them, overlaps above the limit (kPair, kWall, kMesh)
  double deepest = 0.0;         ///< deepest overlap of any contact, as a fraction (-)
  double elastic_energy = 0.0;  ///< Hertz energy of every overlap, (8/15) E* sqrt(R*) d^(5/2) (J)
  bool ok() const { return count == 0; }
  /// True when every finding is an overlap (what a relaxation can push apart).
  bool only_overlaps() const { return count == overlaps; }
};

/// Inspects the particles against each other, the planes and the meshes (at their present
/// pose). Overlaps deeper than `overlap_limit` x the smaller radius are findings; `closed[m]`
/// says mesh m is a solid, so a centre inside it is a finding too (empty: none is).
InitialStateReport inspect_initial_state(const Particles& particles, const Domain& domain,
                                         const std::vector<PlaneWall>& walls,
                                         const std::vector<MeshBody>& meshes,
                                         const MaterialTable& materials, double overlap_limit,
                                         const std::vector<bool>& closed = {});

/// Elastic energy stored by a Hertz overlap d of effective radius r_eff (J).
double hertz_energy(double e_star, double r_eff, double overlap);

}  // namespace clod
