#include "solver/mesh_contacts.hpp"

#include <algorithm>
#include <cmath>

#include "contact/contact_law.hpp"
#include "geometry/closest_point.hpp"

namespace clod {

namespace {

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

/// Whether x is farther than `reach` from the plane of triangle t of `body`, and so from the
/// triangle: most candidates of a particle by a funnel's wall are rejected on this alone, before
/// the closest point is sought (docs/performance.md, "Triangles rejected by their plane"). The
/// margin, far above the rounding of the plane distance, keeps every triangle that the closest
/// point would accept.
bool beyond_plane(const MeshBody& body, std::uint32_t t, const Vec3& x, double reach) {
  const Vec3& corner = body.world[body.local.triangles[t][0]];
  return std::fabs(dot(body.world_normal[t], x - corner)) > reach * (1.0 + 1e-9);
}

}  // namespace

std::int64_t MeshContacts::TriangleGrid::cell_of(const Vec3& x) const {
  std::int64_t index = 0;
  for (int a = 2; a >= 0; --a) {
    const double f = (x[a] - origin[a]) / size;
    if (!(f >= 0.0) || f >= static_cast<double>(dims[static_cast<std::size_t>(a)])) return -1;
    index = index * dims[static_cast<std::size_t>(a)] + static_cast<std::int64_t>(f);
  }
  return index;
}

void MeshContacts::build_triangle_grid(const std::vector<MeshBody>& meshes, double cell) {
  TriangleGrid& g = grid_;
  grid_cell_ = cell;
  // Each triangle's box grown by half a cell; the grid spans the union of those boxes.
  struct Box {
    Vec3 lo, hi;
  };
  std::vector<Box> boxes;
  std::vector<std::uint64_t> codes;
  Vec3 lo{INFINITY, INFINITY, INFINITY}, hi = -lo;
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const MeshBody& body = meshes[m];
    for (std::size_t t = 0; t < body.local.triangles.size(); ++t) {
      const TriangleIndices& tri = body.local.triangles[t];
      Box box{body.world[tri[0]], body.world[tri[0]]};
      for (int c = 1; c < 3; ++c) {
        const Vec3& v = body.world[tri[static_cast<std::size_t>(c)]];
        for (int a = 0; a < 3; ++a) {
          box.lo[a] = std::min(box.lo[a], v[a]);
          box.hi[a] = std::max(box.hi[a], v[a]);
        }
      }
      for (int a = 0; a < 3; ++a) {
        box.lo[a] -= 0.5 * cell;
        box.hi[a] += 0.5 * cell;
        lo[a] = std::min(lo[a], box.lo[a]);
        hi[a] = std::max(hi[a], box.hi[a]);
      }
      boxes.push_back(box);
      codes.push_back((static_cast<std::uint64_t>(m) << 32) | t);
    }
  }
  g.start.assign(1, 0);
  g.items.clear();
  g.dims = {0, 0, 0};
  if (boxes.empty()) return;
  // Cells no smaller than `cell` (half a cell still covers the largest reach); grown when a
  // large, finely meshed scene would need more than 2^22 of them.
  double size = cell;
  for (;;) {
    double total = 1.0;
    for (int a = 0; a < 3; ++a) total *= std::floor((hi[a] - lo[a]) / size) + 1.0;
    if (total <= 4194304.0) break;
    size *= std::cbrt(total / 4194304.0) * 1.01;
  }
  g.size = size;
  g.origin = lo;
  for (int a = 0; a < 3; ++a) {
    g.dims[static_cast<std::size_t>(a)] = static_cast<std::int64_t>((hi[a] - lo[a]) / size) + 1;
  }
  const auto span_of = [&](const Box& box, int a, std::int64_t& c0, std::int64_t& c1) {
    const std::int64_t top = g.dims[static_cast<std::size_t>(a)] - 1;
    c0 = std::clamp(static_cast<std::int64_t>((box.lo[a] - lo[a]) / size), std::int64_t{0}, top);
    c1 = std::clamp(static_cast<std::int64_t>((box.hi[a] - lo[a]) / size), std::int64_t{0}, top);
  };
  const std::size_t cells = static_cast<std::size_t>(g.dims[0] * g.dims[1] * g.dims[2]);
  std::vector<std::uint32_t> count(cells + 1, 0);
  // A slanted triangle's box covers many cells that the triangle itself is far from: the box of
  // one side of a funnel spans the cone's whole interior. A particle of cell C looks for the
  // triangles within cell/2 of it, and is within size * sqrt(3)/2 of C's centre, so a triangle
  // farther than the sum from the centre can be nobody's candidate there. Keeping it out of C
  // changes no candidate list (those are tested against each particle's own reach), only the
  // work of finding them. The margin covers the rounding of the distance.
  const double keep = (0.5 * cell + 0.5 * std::sqrt(3.0) * size) * (1.0 + 1e-9) + 1e-12;
  const auto near_cell = [&](std::size_t k, std::int64_t x, std::int64_t y, std::int64_t z) {
    const Vec3 centre{lo[0] + (static_cast<double>(x) + 0.5) * size,
                      lo[1] + (static_cast<double>(y) + 0.5) * size,
                      lo[2] + (static_cast<double>(z) + 0.5) * size};
    const MeshBody& body = meshes[codes[k] >> 32];
    const TriangleIndices& tri = body.local.triangles[codes[k] & 0xffffffffu];
    const ClosestPoint cp = closest_point_on_triangle(centre, body.world[tri[0]],
                                                      body.world[tri[1]], body.world[tri[2]]);
    return norm2(centre - cp.point) <= keep * keep;
  };
  // Which cells each triangle keeps, found once (the second pass would test them again).
  std::vector<std::uint32_t> kept_cells;
  std::vector<std::size_t> kept_start(boxes.size() + 1, 0);
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    std::int64_t c0[3], c1[3];
    for (int a = 0; a < 3; ++a) span_of(boxes[k], a, c0[a], c1[a]);
    for (std::int64_t z = c0[2]; z <= c1[2]; ++z)
      for (std::int64_t y = c0[1]; y <= c1[1]; ++y)
        for (std::int64_t x = c0[0]; x <= c1[0]; ++x) {
          if (!near_cell(k, x, y, z)) continue;
          const auto c = static_cast<std::size_t>((z * g.dims[1] + y) * g.dims[0] + x);
          kept_cells.push_back(static_cast<std::uint32_t>(c));
          ++count[c + 1];
        }
    kept_start[k + 1] = kept_cells.size();
  }
  for (std::size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
  g.start = count;
  g.items.resize(count[cells]);
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    for (std::size_t q = kept_start[k]; q < kept_start[k + 1]; ++q) {
      g.items[count[kept_cells[q]]++] = codes[k];
    }
  }
}

void MeshContacts::build(const Particles& p, const std::vector<MeshBody>& meshes, double skin,
                         double gap, std::span<const std::size_t> old_slot,
                         std::size_t previous_count) {
  const std::size_t n = p.size();
  const double extra_range = skin + gap;
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  const double reach = r_max + extra_range;
  const double cell = std::max(2.0 * reach, 1e-9);

  // Bin every triangle into the cells its box, grown by half a cell (at least the largest
  // reach), overlaps: a dense grid over the meshes' grown bounding box, in CSR form, so that a
  // lookup is one index computation (a hash map's chains were half the cost of a funnel's
  // rebuild). The grid is reused while no mesh moves and the particles' reach has not grown.
  bool any_moves = false;
  for (const MeshBody& body : meshes) any_moves = any_moves || body.moves();
  if (any_moves || !grid_valid_ || cell > grid_cell_) {
    // A static grid is built a quarter coarser than needed, so that an adaptive skin growing
    // by a little does not rebuild it at every list build.
    build_triangle_grid(meshes, any_moves ? cell : 1.25 * cell);
    grid_valid_ = !any_moves;
  }
  const TriangleGrid& grid = grid_;

  // Each particle's candidates: the triangles of its cell within its own reach. Blocks of
  // particles search in parallel into their own buffers, joined in block order.
  constexpr std::size_t kBlock = 2048;
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  // The new arrays are built in the spares of the last build (capacity kept: fresh buffers of
  // this size cost their page faults at every rebuild) and swapped in at the end.
  std::vector<std::vector<std::uint64_t>>& found = spare_.found;
  found.resize(blocks);
  std::vector<std::uint32_t>& offsets = spare_.offsets;
  std::vector<std::uint32_t>& cand_mesh = spare_.candidate_mesh;
  std::vector<std::uint32_t>& cand_tri = spare_.candidate_triangle;
  offsets.assign(n + 1, 0);
  cand_mesh.clear();
  cand_tri.clear();
#pragma omp parallel for schedule(dynamic, 1) if (n > 2 * kBlock)
  for (std::size_t b = 0; b < blocks; ++b) {
    std::vector<std::uint64_t>& out = found[b];
    out.clear();
    const std::size_t end = std::min(n, (b + 1) * kBlock);
    for (std::size_t i = b * kBlock; i < end; ++i) {
      const Vec3& x = p.position[i];
      const std::size_t before = out.size();
      const std::int64_t c = grid.cell_of(x);
      if (c >= 0) {
        const double r = p.radius[i] + extra_range;
        for (std::uint32_t k = grid.start[static_cast<std::size_t>(c)];
             k < grid.start[static_cast<std::size_t>(c) + 1]; ++k) {
          const std::uint64_t code = grid.items[k];
          const auto m = static_cast<std::uint32_t>(code >> 32);
          const auto t = static_cast<std::uint32_t>(code & 0xffffffffu);
          const MeshBody& body = meshes[m];
          const TriangleIndices& tri = body.local.triangles[t];
          if (beyond_plane(body, t, x, r)) continue;
          const ClosestPoint cp = closest_point_on_triangle(x, body.world[tri[0]],
                                                            body.world[tri[1]], body.world[tri[2]]);
          if (norm2(x - cp.point) < r * r) out.push_back(code);
        }
      }
      offsets[i + 1] = static_cast<std::uint32_t>(out.size() - before);
    }
  }
  for (std::size_t i = 0; i < n; ++i) offsets[i + 1] += offsets[i];
  cand_mesh.reserve(offsets[n]);
  cand_tri.reserve(offsets[n]);
  for (const std::vector<std::uint64_t>& block : found) {
    for (std::uint64_t code : block) {
      cand_mesh.push_back(static_cast<std::uint32_t>(code >> 32));
      cand_tri.push_back(static_cast<std::uint32_t>(code & 0xffffffffu));
    }
  }

  // Slots: particles with candidates get kSlots, carrying what they had at the last build.
  std::vector<std::int32_t>& base = spare_.slot_base;
  std::vector<MeshContactSlot>& slots = spare_.slots;
  base.assign(n, -1);
  slots.clear();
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
  world_at_build_.resize(meshes.size());
  for (std::size_t m = 0; m < meshes.size(); ++m) world_at_build_[m] = meshes[m].world;
  reference_position_ = p.position;
  skin_ = skin;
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
  Saved saved{
      offsets_, candidate_mesh_, candidate_triangle_, slot_base_, slots_, {}, reference_position_,
      skin_};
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
  reference_position_ = std::move(saved.reference_position);
  skin_ = saved.skin;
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

bool MeshContacts::is_candidate(std::size_t i, std::uint32_t mesh, std::uint32_t triangle) const {
  if (i + 1 >= offsets_.size()) return false;
  for (std::uint32_t k = offsets_[i]; k < offsets_[i + 1]; ++k) {
    if (candidate_mesh_[k] == mesh && candidate_triangle_[k] == triangle) return true;
  }
  return false;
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
  // One buffer per thread, kept between calls: a local array was zeroed at every call (its
  // Vec3s initialise themselves), 1.8 kB for every particle with candidate triangles.
  static thread_local Candidate found[kMaxCandidates];
  int count = 0;
  for (std::uint32_t k = offsets_[i]; k < offsets_[i + 1]; ++k) {
    const MeshBody& body = meshes[candidate_mesh_[k]];
    const TriangleIndices& tri = body.local.triangles[candidate_triangle_[k]];
    // Seven in ten candidates of a particle by a funnel's wall lie on the wall's other facets,
    // away from their planes.
    if (beyond_plane(body, candidate_triangle_[k], x, reach)) continue;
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
    result.rolling += out.rolling_i;
    // Reaction on the tool: -F at the contact point, minus the rolling couple (the dry rolling
    // resistance taken against the particle's spin at this moment).
    const Vec3 couple = out.torque_i - out.rolling_i * normalized_or_zero(in.omega_i) -
                        cross(c.closest.point - x, out.force);
    mesh_force[c.mesh] -= out.force;
    mesh_torque[c.mesh] += cross(c.closest.point - body.reference_point(), -out.force) - couple;
  }
  for (int s = 0; s < kSlots; ++s) slot[s] = s < accepted ? next[s] : MeshContactSlot{};
  return result;
}

}  // namespace clod
