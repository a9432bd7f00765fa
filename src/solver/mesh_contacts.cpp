#include "solver/mesh_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "contact/contact_law.hpp"
#include "geometry/closest_point.hpp"

namespace clod {

namespace {

std::uint64_t cell_key(std::int64_t x, std::int64_t y, std::int64_t z) {
  // 21 bits per axis, offset to stay positive: cells of millimetres span kilometres.
  constexpr std::int64_t kOffset = 1 << 20;
  return (static_cast<std::uint64_t>(x + kOffset) << 42) |
         (static_cast<std::uint64_t>(y + kOffset) << 21) | static_cast<std::uint64_t>(z + kOffset);
}

struct Candidate {
  std::uint32_t mesh, triangle;
  ClosestPoint closest;
  double distance;
  int rank;  // 0 face, 1 edge, 2 vertex
};

/// Do triangles s and t of one mesh share the vertices of candidate c's feature?
bool feature_on_triangle(const TriangleMesh& mesh, const Candidate& c, std::uint32_t other) {
  const TriangleIndices& own = mesh.triangles[c.triangle];
  const TriangleIndices& tri = mesh.triangles[other];
  auto has = [&](std::uint32_t v) { return tri[0] == v || tri[1] == v || tri[2] == v; };
  const int k = feature_index(c.closest.feature);
  if (is_vertex(c.closest.feature)) return has(own[static_cast<std::size_t>(k)]);
  return has(own[static_cast<std::size_t>(k)]) && has(own[static_cast<std::size_t>((k + 1) % 3)]);
}

}  // namespace

void MeshContacts::build(const Particles& p, const std::vector<MeshBody>& meshes,
                         double extra_range, std::span<const std::size_t> old_slot,
                         std::size_t previous_count) {
  const std::size_t n = p.size();
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  const double reach = r_max + extra_range;
  const double cell = std::max(2.0 * reach, 1e-9);

  // Bin every triangle into the cells its box, grown by the largest reach, overlaps. The grid
  // is reused while no mesh moves and the particles' reach has not grown.
  bool any_moves = false;
  for (const MeshBody& body : meshes) any_moves = any_moves || body.moves();
  if (any_moves || !grid_valid_ || cell > grid_cell_) {
    grid_.clear();
    grid_cell_ = cell;
    for (std::size_t m = 0; m < meshes.size(); ++m) {
      const MeshBody& body = meshes[m];
      for (std::size_t t = 0; t < body.local.triangles.size(); ++t) {
        const TriangleIndices& tri = body.local.triangles[t];
        Vec3 lo = body.world[tri[0]], hi = lo;
        for (int c = 1; c < 3; ++c) {
          const Vec3& v = body.world[tri[static_cast<std::size_t>(c)]];
          for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], v[a]);
            hi[a] = std::max(hi[a], v[a]);
          }
        }
        const double grow = 0.5 * cell;
        std::int64_t c0[3], c1[3];
        for (int a = 0; a < 3; ++a) {
          c0[a] = static_cast<std::int64_t>(std::floor((lo[a] - grow) / cell));
          c1[a] = static_cast<std::int64_t>(std::floor((hi[a] + grow) / cell));
        }
        for (std::int64_t z = c0[2]; z <= c1[2]; ++z)
          for (std::int64_t y = c0[1]; y <= c1[1]; ++y)
            for (std::int64_t x = c0[0]; x <= c1[0]; ++x)
              grid_[cell_key(x, y, z)].push_back((static_cast<std::uint64_t>(m) << 32) | t);
      }
    }
    grid_valid_ = !any_moves;
  }
  const double grid_cell = grid_cell_;
  const auto& grid = grid_;

  // Each particle's candidates: the triangles of its cell within its own reach.
  std::vector<std::uint32_t> offsets(n + 1, 0), cand_mesh, cand_tri;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = p.position[i];
    const auto it = grid.find(cell_key(static_cast<std::int64_t>(std::floor(x.x / grid_cell)),
                                       static_cast<std::int64_t>(std::floor(x.y / grid_cell)),
                                       static_cast<std::int64_t>(std::floor(x.z / grid_cell))));
    if (it != grid.end()) {
      const double r = p.radius[i] + extra_range;
      for (std::uint64_t code : it->second) {
        const auto m = static_cast<std::uint32_t>(code >> 32);
        const auto t = static_cast<std::uint32_t>(code & 0xffffffffu);
        const MeshBody& body = meshes[m];
        const TriangleIndices& tri = body.local.triangles[t];
        const ClosestPoint cp = closest_point_on_triangle(x, body.world[tri[0]], body.world[tri[1]],
                                                          body.world[tri[2]]);
        if (norm2(x - cp.point) < r * r) {
          cand_mesh.push_back(m);
          cand_tri.push_back(t);
        }
      }
    }
    offsets[i + 1] = static_cast<std::uint32_t>(cand_mesh.size());
  }

  // Slots: particles with candidates get kSlots, carrying what they had at the last build.
  std::vector<std::int32_t> base(n, -1);
  std::vector<MeshContactSlot> slots;
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t old =
        (i < old_slot.size() && old_slot[i] < previous_count && old_slot[i] < slot_base_.size())
            ? slot_base_[old_slot[i]]
            : -1;
    bool live_history = false;
    if (old >= 0) {
      for (int s = 0; s < kSlots; ++s)
        live_history = live_history || slots_[static_cast<std::size_t>(old + s)].mesh >= 0;
    }
    if (offsets[i + 1] == offsets[i] && !live_history) continue;
    base[i] = static_cast<std::int32_t>(slots.size());
    for (int s = 0; s < kSlots; ++s) {
      slots.push_back(old >= 0 ? slots_[static_cast<std::size_t>(old + s)] : MeshContactSlot{});
    }
  }
  offsets_.swap(offsets);
  candidate_mesh_.swap(cand_mesh);
  candidate_triangle_.swap(cand_tri);
  slot_base_.swap(base);
  slots_.swap(slots);
  world_at_build_.clear();
  for (const MeshBody& body : meshes) world_at_build_.push_back(body.world);
}

double MeshContacts::max_mesh_displacement(const std::vector<MeshBody>& meshes) const {
  double worst = 0.0;
  for (std::size_t m = 0; m < meshes.size() && m < world_at_build_.size(); ++m) {
    if (!meshes[m].moves()) continue;
    for (std::size_t v = 0; v < meshes[m].world.size(); ++v) {
      worst = std::max(worst, norm2(meshes[m].world[v] - world_at_build_[m][v]));
    }
  }
  return std::sqrt(worst);
}

MeshContacts::Saved MeshContacts::save() const {
  Saved saved{offsets_, candidate_mesh_, candidate_triangle_, slot_base_, slots_, {}};
  for (const auto& world : world_at_build_) {
    saved.world_at_build.insert(saved.world_at_build.end(), world.begin(), world.end());
  }
  return saved;
}

void MeshContacts::restore(Saved saved, const std::vector<MeshBody>& meshes) {
  offsets_ = std::move(saved.offsets);
  candidate_mesh_ = std::move(saved.candidate_mesh);
  candidate_triangle_ = std::move(saved.candidate_triangle);
  slot_base_ = std::move(saved.slot_base);
  slots_ = std::move(saved.slots);
  world_at_build_.clear();
  std::size_t at = 0;
  for (const MeshBody& body : meshes) {
    const std::size_t n = body.local.vertices.size();
    if (at + n > saved.world_at_build.size()) break;
    world_at_build_.emplace_back(
        saved.world_at_build.begin() + static_cast<std::ptrdiff_t>(at),
        saved.world_at_build.begin() + static_cast<std::ptrdiff_t>(at + n));
    at += n;
  }
}

std::size_t MeshContacts::active_contacts() const {
  std::size_t count = 0;
  for (const MeshContactSlot& s : slots_) count += s.mesh >= 0 ? 1 : 0;
  return count;
}

MeshContactResult MeshContacts::evaluate(std::size_t i, const Particles& p,
                                         const std::vector<MeshBody>& meshes,
                                         const MaterialTable& materials, double gap_bound,
                                         double history_dt, Vec3* mesh_force, Vec3* mesh_torque) {
  MeshContactResult result;
  if (i >= slot_base_.size() || slot_base_[i] < 0) return result;
  MeshContactSlot* slot = &slots_[static_cast<std::size_t>(slot_base_[i])];
  const Vec3 x = p.position[i];
  const double r = p.radius[i];
  const double reach = r + gap_bound;

  // 1. Closest points on the candidate triangles within reach.
  constexpr int kMaxCandidates = 32;
  Candidate found[kMaxCandidates];
  int count = 0;
  for (std::uint32_t k = offsets_[i]; k < offsets_[i + 1]; ++k) {
    const MeshBody& body = meshes[candidate_mesh_[k]];
    const TriangleIndices& tri = body.local.triangles[candidate_triangle_[k]];
    const ClosestPoint cp =
        closest_point_on_triangle(x, body.world[tri[0]], body.world[tri[1]], body.world[tri[2]]);
    const double d2 = norm2(x - cp.point);
    if (d2 >= reach * reach || d2 == 0.0) continue;
    const int rank = cp.feature == TriangleFeature::face ? 0 : (is_edge(cp.feature) ? 1 : 2);
    const Candidate c{candidate_mesh_[k], candidate_triangle_[k], cp, std::sqrt(d2), rank};
    if (count < kMaxCandidates) {
      found[count++] = c;
      continue;
    }
    // More triangles within reach than the buffer holds (a very fine mesh): keep the nearest.
    int farthest = 0;
    for (int f = 1; f < count; ++f) {
      if (found[f].distance > found[farthest].distance) farthest = f;
    }
    if (c.distance < found[farthest].distance) found[farthest] = c;
  }
  // 2. Faces first, then edges, then vertices; nearest first within a rank.
  std::sort(found, found + count, [](const Candidate& a, const Candidate& b) {
    return a.rank != b.rank
               ? a.rank < b.rank
               : (a.distance != b.distance ? a.distance < b.distance : a.triangle < b.triangle);
  });
  Candidate taken[kSlots];
  int accepted = 0;
  for (int c = 0; c < count && accepted < kSlots; ++c) {
    bool duplicate = false;
    for (int a = 0; a < accepted && !duplicate; ++a) {
      if (taken[a].mesh != found[c].mesh) continue;
      duplicate = norm2(taken[a].closest.point - found[c].closest.point) < 1e-18 * r * r ||
                  (found[c].rank > 0 &&
                   feature_on_triangle(meshes[found[c].mesh].local, found[c], taken[a].triangle));
    }
    if (!duplicate) taken[accepted++] = found[c];
  }

  // 3. Match histories by normal, then evaluate each contact with the law.
  MeshContactSlot next[kSlots];
  bool used[kSlots] = {false, false, false, false};
  for (int a = 0; a < accepted; ++a) {
    const Candidate& c = taken[a];
    const MeshBody& body = meshes[c.mesh];
    const Vec3 n = (x - c.closest.point) * (1.0 / c.distance);
    int best = -1;
    double best_dot = 0.5;  // within 60 degrees
    for (int s = 0; s < kSlots; ++s) {
      if (used[s] || slot[s].mesh != static_cast<std::int32_t>(c.mesh)) continue;
      const double alignment = dot(slot[s].normal, n);
      if (alignment > best_dot) {
        best_dot = alignment;
        best = s;
      }
    }
    ContactHistory history = best >= 0 ? slot[best].history : ContactHistory{};
    if (best >= 0) used[best] = true;

    const PairParams& params = materials.pair(p.material[i], body.material);
    ContactInput in;
    in.normal = n;
    in.overlap = r - c.distance;
    in.r_eff = r;
    in.m_eff = p.mass[i];
    in.arm_i = c.distance;
    in.omega_i = p.angular_velocity[i];
    in.omega_j = body.velocity.angular;
    in.v_rel = p.velocity[i] - cross(in.arm_i * in.omega_i, n) - body.velocity.at(c.closest.point);
    in.rolling_inertia = p.inertia[i] + p.mass[i] * r * r;
    const ContactOutput out = evaluate_contact(params, in, history, history_dt);
    next[a] = {out.active ? static_cast<std::int32_t>(c.mesh) : -1, n,
               out.active ? history : ContactHistory{}};
    if (!out.active) continue;
    ++result.contacts;
    result.force += out.force;
    result.torque += out.torque_i;
    // Reaction on the tool: -F at the contact point, minus the rolling couple.
    const Vec3 couple = out.torque_i - cross(c.closest.point - x, out.force);
    mesh_force[c.mesh] -= out.force;
    mesh_torque[c.mesh] += cross(c.closest.point - body.reference_point(), -out.force) - couple;
  }
  for (int s = 0; s < kSlots; ++s) slot[s] = s < accepted ? next[s] : MeshContactSlot{};
  return result;
}

}  // namespace clod
