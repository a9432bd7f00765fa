#pragma once
// Particle-triangle contacts with the same contact law as particle-particle (the tool is a body
// with R = infinity, m = infinity, moving with its prescribed velocity).
//
// Candidates: at each neighbour rebuild the triangles of every mesh are binned into a dense grid
// of cells one contact range wide (each triangle in every cell its expanded box touches), and
// each particle keeps the triangles of its own cell that are within its range. The cost grows
// with the triangles near particles, not with the triangles of the mesh.
//
// Contacts, per particle and step: the closest point on each candidate triangle; contacts are
// taken faces first, then edges, then vertices, and an edge or vertex contact is dropped when
// its point coincides with one already taken or lies on the boundary of a triangle already
// taken (shared edge or vertex): a sphere on a tessellated plane feels one force, not one per
// triangle it overlaps.
//
// History: each particle near a mesh has kSlots slots (mesh, normal, contact history). A new
// contact takes the history of the slot of the same mesh whose normal is closest (within 60
// degrees), so a sphere rolling from one triangle to the next keeps its tangential spring.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "contact/contact_history.hpp"
#include "contact/material_table.hpp"
#include "geometry/mesh_body.hpp"
#include "particles/particles.hpp"

namespace clod {

struct MeshContactSlot {
  std::int32_t mesh = -1;  ///< -1 = free
  Vec3 normal;             ///< contact normal (from the tool to the particle) when last seen
  ContactHistory history;
};

/// What the contacts of one particle did this step.
struct MeshContactResult {
  Vec3 force, torque;    ///< on the particle
  double rolling = 0.0;  ///< dry rolling resistance on the particle (N m, ContactOutput::rolling_i)
  int contacts = 0;
};

class MeshContacts {
 public:
  static constexpr int kSlots = 4;

  /// Rebuilds the candidate lists: the triangles within R + skin + `gap` of each particle.
  /// `old_slot[k]` is particle k's slot at the previous build (or a value >= the previous
  /// particle count for new particles), to carry the history. The lists stay complete while a
  /// particle's displacement from where it was at this build (reference_positions()) plus the
  /// largest tool displacement stays within `skin`.
  void build(const Particles& particles, const std::vector<MeshBody>& meshes, double skin,
             double gap, std::span<const std::size_t> old_slot, std::size_t previous_count);
  /// Where the particles were at the last build, and the skin it reached beyond their range.
  const std::vector<Vec3>& reference_positions() const { return reference_position_; }
  double skin() const { return skin_; }
  /// Whether the lists are for exactly `particles` particles (none added or lost since).
  bool covers(std::size_t particles) const { return slot_base_.size() == particles; }
  /// Whether particle i has slots, that is candidate triangles or a contact to carry; evaluate()
  /// of any other particle does nothing.
  bool has_slots(std::size_t i) const { return i < slot_base_.size() && slot_base_[i] >= 0; }

  /// Evaluates the contacts of particle i and adds the reactions to mesh_force/mesh_torque
  /// (indexed by mesh; torques about each mesh's reference point).
  MeshContactResult evaluate(std::size_t i, const Particles& particles,
                             const std::vector<MeshBody>& meshes, const MaterialTable& materials,
                             double gap_bound, double history_dt, Vec3* mesh_force,
                             Vec3* mesh_torque);

  std::size_t active_contacts() const;
  /// Whether triangle `triangle` of mesh `mesh` is among particle i's candidates (for tests).
  bool is_candidate(std::size_t i, std::uint32_t mesh, std::uint32_t triangle) const;
  /// Largest displacement of any mesh vertex since the last build (m).
  double max_mesh_displacement(const std::vector<MeshBody>& meshes) const;

  /// Everything a checkpoint needs to continue exactly (candidates as of the last build).
  struct Saved {
    std::vector<std::uint32_t> offsets, candidate_mesh, candidate_triangle;
    std::vector<std::int32_t> slot_base;
    std::vector<MeshContactSlot> slots;
    std::vector<Vec3> world_at_build;      ///< all meshes' vertices, concatenated
    std::vector<Vec3> reference_position;  ///< the particles' positions at the build
    double skin = 0.0;
  };
  Saved save() const;
  void restore(Saved saved, const std::vector<MeshBody>& meshes);

 private:
  std::vector<std::uint32_t> offsets_{0};  // CSR over particles
  std::vector<std::uint32_t> candidate_mesh_, candidate_triangle_;
  std::vector<std::int32_t> slot_base_;  // per particle: first of its kSlots slots, or -1
  std::vector<MeshContactSlot> slots_;
  std::vector<std::vector<Vec3>> world_at_build_;
  std::vector<Vec3> reference_position_;  // the particles' positions at the last build
  double skin_ = 0.0;                     // the reach beyond R + gap of that build (m)
  // The previous build's arrays, reused by the next one (swapped with the live ones).
  struct Spare {
    std::vector<std::vector<std::uint64_t>> found;  // per block of particles: candidate codes
    std::vector<std::uint32_t> offsets, candidate_mesh, candidate_triangle;
    std::vector<std::int32_t> slot_base;
    std::vector<MeshContactSlot> slots;
  };
  Spare spare_;
  // The triangle grid, kept while no mesh moves (static funnels, bins): a dense grid over the
  // meshes' grown bounding box; items are (mesh << 32 | triangle) codes in CSR form.
  struct TriangleGrid {
    Vec3 origin;
    double size = 1.0;
    std::array<std::int64_t, 3> dims{0, 0, 0};
    std::vector<std::uint32_t> start{0};
    std::vector<std::uint64_t> items;
    /// Index of the cell holding x, or -1 outside the grid.
    std::int64_t cell_of(const Vec3& x) const;
  };
  void build_triangle_grid(const std::vector<MeshBody>& meshes, double cell);
  TriangleGrid grid_;
  double grid_cell_ = 0.0;
  bool grid_valid_ = false;
};

}  // namespace clod
