#include "solver/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "contact/contact_batch.hpp"
#include "contact/contact_law.hpp"
#include "core/error.hpp"
#include "geometry/closest_point.hpp"

namespace clod {

namespace {
// The reduce works in blocks of this many particles (compute_pair_forces), and wall and tool
// forces are summed per block, then over blocks in order: the sum is the same whatever the
// thread count.
constexpr std::size_t kWallBlock = 1024;
/// The reduce's blocks for n particles (the last may be partial).
constexpr std::size_t reduce_blocks(std::size_t n) {
  return (n + kWallBlock - 1) / kWallBlock;
}
// The pair loop prefetches the partner of the pair this many ahead in the list.
constexpr std::size_t kPrefetchPairs = 16;
// Below this many particles a parallel region costs more than it saves.
constexpr std::size_t kParallelMinimum = 2048;
// Each particle marks the walls within its reach in one 64-bit word.
constexpr std::size_t kMaxWallPlanes = 64;

/// The relaxation's cap: speed at most `speed`, spin at most speed / r.
inline void cap_speed(Vec3& v, Vec3& w, double speed, double r) {
  const double v2 = norm2(v), w2 = norm2(w), spin = speed / r;
  if (v2 > speed * speed) v *= speed / std::sqrt(v2);
  if (w2 > spin * spin) w *= spin / std::sqrt(w2);
}

/// A list should last about this many steps at the speed of each particle (adaptive_skin,
/// assign_listed_radii).
constexpr double kListSteps = 8.0;

/// The two largest of a set of values, merged from the threads' parts: the result does not
/// depend on the order, so neither on the thread count.
struct TopTwo {
  double first = -INFINITY, second = -INFINITY;
  void add(double v) {
    if (v > first) {
      second = first;
      first = v;
    } else if (v > second) {
      second = v;
    }
  }
  void merge(const TopTwo& o) {
    add(o.first);
    add(o.second);
  }
};
}  // namespace

Simulation::Simulation(MaterialTable materials, Domain domain, std::vector<PlaneWall> walls,
                       SimulationSettings settings)
    : materials_(std::move(materials)),
      domain_(domain),
      walls_(std::move(walls)),
      settings_(settings) {
  if (walls_.size() > kMaxWallPlanes) {
    throw InputError("walls: the scene has " + std::to_string(walls_.size()) +
                     " wall planes, Clod handles at most " + std::to_string(kMaxWallPlanes) +
                     "; describe the others as a mesh (a box is one mesh of 12 triangles)");
  }
  // The pair loop may store EPSD rolling springs from several threads: their storage must
  // exist before (PairHistory::set allocates it otherwise).
  for (int a = 0; a < materials_.size(); ++a) {
    for (int b = 0; b < materials_.size(); ++b) {
      if (materials_.pair(a, b).rolling == RollingModel::kEpsd) {
        neighbors_.history().keep_rolling_springs();
      }
    }
  }
}

std::size_t Simulation::add_particle(const ParticleSpec& spec) {
  const std::size_t slot =
      particles_.add(spec, materials_.material(spec.material).density, particles_.next_id());
  wall_history_.resize(particles_.size() * walls_.size());
  // Every wall until the next rebuild marks the ones within reach.
  wall_candidates_.push_back(walls_.size() == kMaxWallPlanes
                                 ? ~std::uint64_t{0}
                                 : (std::uint64_t{1} << walls_.size()) - 1);
  if (initialized_) {  // joins at the next rebuild
    reference_position_.push_back(spec.position);
    listed_radius_.push_back(spec.radius);
  }
  pending_insertions_ = true;
  if (energy_tracking_) {
    // An inserted particle brings its kinetic energy, and may bind to others.
    const Particles& p = particles_;
    energy_budget_ += 0.5 * p.mass[slot] * norm2(p.velocity[slot]) +
                      0.5 * p.inertia[slot] * norm2(p.angular_velocity[slot]) +
                      cohesion_allowance(p.radius[slot]);
  }
  return slot;
}

void Simulation::initialize() {
  if (initialized_) return;
  r_min_ = smallest_radius();
  skin_ = settings_.skin > 0.0 ? settings_.skin : kSkinFloor * r_min_;
  initialized_ = true;
  if (!factories_.empty()) insert_due_particles();
  rebuild();
  compute_forces(0.0, false);  // initial forces; contact history is not advanced
  start_energy_budget();
}

double Simulation::smallest_radius() const {
  double r_min = INFINITY;
  for (double r : particles_.radius) r_min = std::min(r_min, r);
  for (const ParticleFactory& f : factories_) r_min = std::min(r_min, f.spec().size.min_radius());
  return std::isfinite(r_min) ? r_min : 5e-4;  // no particle yet nor to come: any small value
}

double Simulation::adaptive_skin() const {
  // A list should last about kListSteps steps at the fastest particle's speed: under the
  // two-largest-displacements criterion two particles closing at v_max use the skin up in
  // skin / (2 v_max dt) steps. Between the floor (a resting bed keeps a short list) and the
  // ceiling (a list much longer than the contacts costs more in the pair loop than it saves),
  // both fractions of the smallest radius. Measured on the funnel (docs/performance.md): a
  // fixed 0.16 mm skin rebuilt every 2.3 steps; 0.7-1.5 mm gave the shortest wall time.
  const Particles& p = particles_;
  const std::size_t n = p.size();
  double v2 = 0.0;
#pragma omp parallel for reduction(max : v2) schedule(static) if (n > kParallelMinimum)
  for (std::size_t i = 0; i < n; ++i) v2 = std::max(v2, norm2(p.velocity[i]));
  const double floor = kSkinFloor * r_min_, ceiling = kSkinCeiling * r_min_;
  const double wanted = 2.0 * std::sqrt(v2) * settings_.time_step * kListSteps;
  return std::clamp(std::isfinite(wanted) ? wanted : ceiling, floor, ceiling);
}

void Simulation::rebuild(bool tools_stale) {
  ScopedPhase phase(timers_.neighbor);
  // Before the positions wrap: the displacements since the last rebuild are gravity's work.
  if (energy_tracking_) check_energy();
  const std::size_t n = particles_.size();
  const std::size_t walls = walls_.size();
  bool wrapped = false;
  for (Vec3& x : particles_.position) {
    const Vec3 before = x;
    domain_.wrap(x);
    wrapped = wrapped || !(x == before);
  }

  // New slot k holds old slot order[k]: lost particles dropped, periodically sorted by cell.
  // The buffers are members so that a rebuild allocates nothing in the usual case.
  std::vector<std::size_t>& order = rebuild_order_;
  order.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (!domain_.outside(particles_.position[i])) order.push_back(i);
  }
  lost_ += n - order.size();
  double r_max = 0.0;
  for (double r : particles_.radius) r_max = std::max(r_max, r);
  cohesive_gap_bound_ = materials_.max_cohesive_gap(r_max);
  if (settings_.skin <= 0.0) skin_ = adaptive_skin();
  const double extra = skin_ + cohesive_gap_bound_;
  const double cell_size = 2.0 * r_max + extra;
  const bool sort =
      neighbors_.builds() % static_cast<std::size_t>(std::max(1, settings_.sort_every)) == 0;
  if (sort && !order.empty()) {
    sort_grid_.build(particles_.position, domain_, cell_size, CellGrid::Order::kLongAxisSlowest);
    order.clear();
    for (std::uint32_t i : sort_grid_.sorted()) {
      if (!domain_.outside(particles_.position[i])) order.push_back(i);
    }
  }
  const bool identity = order.size() == n && std::is_sorted(order.begin(), order.end());
  if (!identity) {
    particles_.reorder(order);
    // The walls' history moves with its particles. Only contacts that touch carry any, so those
    // are set aside and the array is refilled in place: a second dense array would be 64 B per
    // particle and wall on top of the whole run (12 MiB for a floor under 200,000 particles),
    // and so the run's peak memory.
    std::vector<std::pair<std::size_t, ContactHistory>>& kept = wall_history_kept_;
    kept.clear();
    for (std::size_t k = 0; k < order.size(); ++k) {
      for (std::size_t w = 0; w < walls; ++w) {
        const ContactHistory& h = wall_history_[order[k] * walls + w];
        if (!is_empty(h)) kept.emplace_back(k * walls + w, h);
      }
    }
    wall_history_.assign(order.size() * walls, ContactHistory{});
    for (const auto& [slot, h] : kept) wall_history_[slot] = h;
  }
  // Particles inserted since the last build have no history in the old list.
  std::vector<std::size_t>& old_slot = rebuild_old_slot_;
  old_slot.assign(order.begin(), order.end());
  for (std::size_t& s : old_slot) {
    if (s >= listed_count_) s = NeighborList::kNewSlot;
  }
  for (int a = 0; a < 3; ++a) {
    if (domain_.periodic[a] && domain_.length(a) < 2.0 * cell_size) {
      throw InputError("domain: periodic length along " + std::string(1, "xyz"[a]) +
                       " is shorter than twice the contact range (" +
                       std::to_string(2.0 * cell_size) + " m); enlarge domain.min/max");
    }
  }
  assign_listed_radii();
  // Each thread searches the rows of its range in the pair loop (the last plan's; the last range
  // takes the particles inserted since, and a range beyond a loss is cut short).
  const std::size_t n_now = particles_.size();
  thread_rows_.clear();
  if (split_.threads() > 1) {
    for (std::size_t t = 0; t < split_.threads(); ++t) {
      thread_rows_.push_back(std::min(n_now, split_.first(t) * kWallBlock));
    }
    thread_rows_.push_back(n_now);
  }
  neighbors_.build(particles_.position, listed_radius_, domain_, cohesive_gap_bound_, cell_size,
                   old_slot, thread_rows_);
  gravity_work_counted_ = 0.0;  // displacements count from the new reference positions
  // The tools' candidates are kept while they are complete (their own criterion, in step())
  // and every particle keeps its slot and its place: only a sort, a loss, an insertion or a
  // periodic wrap makes them search again here.
  const bool keep_tool_candidates =
      !tools_stale && identity && !wrapped && mesh_contacts_.covers(n);
  if (!meshes_.empty() && !keep_tool_candidates) {
    mesh_contacts_.build(particles_, meshes_, skin_, cohesive_gap_bound_, old_slot, listed_count_);
  }
  reference_position_ = particles_.position;
  listed_count_ = particles_.size();
  pending_insertions_ = false;
  pair_shares_.reset(particles_.size(), neighbors_.pair_count());
  find_reduce_dependencies();
  find_wall_candidates();
}

void Simulation::assign_listed_radii() {
  // Each particle's share of the skin, h_i: a pair is listed within (R_i + h_i) + (R_j + h_j) +
  // the cohesive gap. The share lasts about kListSteps steps at the particle's own speed, from
  // half the floor up to half the skin (the fastest particle's share); a fixed skin gives every
  // particle half of it, as a single skin did. Shares by speed keep a resting pile's list short
  // while a few grains fall onto it: with one skin for all, those grains made every particle's
  // list as long as theirs (docs/performance.md, "A share of the skin per particle").
  const Particles& p = particles_;
  const std::size_t n = p.size();
  listed_radius_.resize(n);
  const double highest = 0.5 * skin_;
  const double lowest =
      settings_.skin > 0.0 ? highest : std::min(highest, 0.5 * kSkinFloor * r_min_);
  const double reach_per_speed = kListSteps * settings_.time_step;
#pragma omp parallel for schedule(static) if (n > kParallelMinimum)
  for (std::size_t i = 0; i < n; ++i) {
    const double wanted = norm(p.velocity[i]) * reach_per_speed;
    listed_radius_[i] =
        p.radius[i] + std::clamp(std::isfinite(wanted) ? wanted : highest, lowest, highest);
  }
}

void Simulation::find_wall_candidates() {
  // Until the next rebuild no particle moves more than the skin from its reference position
  // (the rebuild criterion keeps the largest excess d_i - h_i within the largest share, skin/2,
  // and h_i is at most skin/2; see step()), so a wall farther than r + skin + the largest cohesive
  // gap cannot come into range; its history is empty by then (the law empties it on leaving range)
  // and is emptied here to make sure. Culling changes nothing in the result: a wall out of range
  // adds nothing to any sum.
  const std::size_t n = particles_.size();
  const std::size_t walls = walls_.size();
  wall_candidates_.assign(n, 0);
  const double extra = skin_ + cohesive_gap_bound_;
#pragma omp parallel for schedule(static) if (n > kParallelMinimum)
  for (std::size_t i = 0; i < n; ++i) {
    const double reach = particles_.radius[i] + extra;
    std::uint64_t candidates = 0;
    for (std::size_t w = 0; w < walls; ++w) {
      if (walls_[w].distance(reference_position_[i]) <= reach) {
        candidates |= std::uint64_t{1} << w;
      } else if (wall_history_[i * walls + w].bonded != 0.0) {
        wall_history_[i * walls + w] = ContactHistory{};
      }
    }
    wall_candidates_[i] = candidates;
  }
}

void Simulation::rebuild_tool_candidates() {
  ScopedPhase phase(timers_.neighbor);
  // The particle list stands; only the particles' candidate triangles are searched again, from
  // where the particles are now, which becomes the candidates' own reference (see step()).
  const std::size_t n = particles_.size();
  std::vector<std::size_t>& same_slot = rebuild_old_slot_;
  same_slot.resize(n);
  for (std::size_t i = 0; i < n; ++i) same_slot[i] = i;
  mesh_contacts_.build(particles_, meshes_, skin_, cohesive_gap_bound_, same_slot, listed_count_);
  ++tool_rebuilds_;
}

void Simulation::compute_forces(double history_dt, bool kick) {
  const std::size_t blocks = reduce_blocks(particles_.size());
  wall_block_force_.assign(blocks * walls_.size(), Vec3{});
  mesh_block_force_.assign(blocks * meshes_.size(), Vec3{});
  mesh_block_torque_.assign(blocks * meshes_.size(), Vec3{});
  compute_pair_forces(history_dt, kick);
  reduce_forces(history_dt, kick);
}

void Simulation::find_reduce_dependencies() {
  // Pair (i, j) is in row i < j, so the shares of a block's particles come from rows at or
  // before the block: the first such row is all the pair loop needs to know (see there).
  const std::size_t n = particles_.size();
  const std::size_t blocks = reduce_blocks(n);
  reduce_first_row_.resize(blocks);
  for (std::size_t b = 0; b < blocks; ++b) reduce_first_row_[b] = b * kWallBlock;
  // Per pair block, the last reduce block its shares go to: its own at least.
  const std::size_t pair_blocks = pair_shares_.blocks();
  pair_last_reduce_.resize(pair_blocks);
  const std::uint32_t* partner = neighbors_.partners();
  for (std::size_t b = 0; b < pair_blocks; ++b) {
    std::size_t last = b * PairShares::kRows / kWallBlock;
    const std::size_t row_end = std::min(n, (b + 1) * PairShares::kRows);
    for (std::size_t i = b * PairShares::kRows; i < row_end; ++i) {
      for (std::size_t k = neighbors_.row_begin(i); k < neighbors_.row_end(i); ++k) {
        const std::size_t w = partner[k] / kWallBlock;
        std::size_t& first = reduce_first_row_[w];
        first = std::min(first, i);
        last = std::max(last, w);
      }
    }
    pair_last_reduce_[b] = last;
  }
}

void Simulation::compute_pair_forces(double history_dt, bool kick) {
  ScopedPhase phase(timers_.pair_forces);
  static_assert(kWallBlock % PairShares::kRows == 0, "a reduce block is whole pair blocks");
  constexpr std::size_t kPairBlocksPerReduce = kWallBlock / PairShares::kRows;
  const std::size_t n = particles_.size();
  const std::size_t pair_blocks = pair_shares_.blocks();
  const std::size_t blocks = reduce_blocks(n);
  // Each thread takes one run of consecutive blocks, its range (ThreadSplit), the same from
  // step to step unless the speeds move it: its particles stay in its core's cache from the pair
  // loop to the reduce and the integrate pass, and a pair writes its share's handle under its
  // partner's slot, mostly in the same or the neighbouring block, so that only the pairs across
  // a range's first block write lines of the other thread's (false sharing). Handed out as
  // threads came free, eight runs each, the blocks went from core to core at every step: 18 %
  // of a resting funnel's step on 2 threads. A range's first block waits for reduce_forces()
  // (its partners' shares come from the range before), the others are reduced on the way.
  // Blocks are the unit of the results, so they depend neither on the thread count nor on the
  // ranges.
  const auto threads = static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
  reduce_done_.assign(blocks, 0);
  if (pair_batches_.size() < threads) pair_batches_.resize(threads);
  const bool single = threads == 1 || n <= kParallelMinimum;
  plan_thread_ranges(single ? 1 : threads);
  const std::size_t ranges = split_.threads();
  // Which reduce blocks the pair loop reduces on the way (see below), and which pair blocks'
  // shares are all read there, by the thread that filed them: those take a buffer of that
  // thread's pool and give it back after the reduce of the last particle they go to
  // (PairShares). The others keep a buffer of their own until reduce_forces().
  reduce_on_the_way_.resize(blocks);
  for (std::size_t w = 0; w < blocks; ++w) {
    reduce_on_the_way_[w] =
        single || reduce_first_row_[w] >= split_.first(block_range_[w]) * kWallBlock;
  }
  pair_pooled_.resize(pair_blocks);
  for (std::size_t b = 0; b < pair_blocks; ++b) {
    // Alone, a thread reduces every block on the way, in order: every block is pooled.
    const std::size_t own = b / kPairBlocksPerReduce;
    bool pooled = true;
    for (std::size_t w = own; !single && w <= pair_last_reduce_[b] && pooled; ++w) {
      pooled = reduce_on_the_way_[w] != 0 && block_range_[w] == block_range_[own];
    }
    pair_pooled_[b] = pooled;
  }
  pair_shares_.reclaim(threads);
  if (pooled_live_.size() < threads) pooled_live_.resize(threads);
  for (std::vector<std::size_t>& live : pooled_live_) live.clear();
  // Each reduce block is reduced (reduce_block) as soon as the last share of its particles is
  // filed, while those shares are still in the core's cache: read back after the whole pair
  // loop they came from memory, and waiting for them was most of the reduce. Its shares come
  // from rows reduce_first_row_ and later, up to its own; once those rows are done, nothing
  // else in the pair loop reads its particles (a row reads only later particles), so their
  // velocities may be kicked. A thread knows that of the rows of its own range (done in
  // order), or of all rows before when it runs alone; the other blocks wait for
  // reduce_forces(). Each block's sums are the same either way.
  range_busy_.assign(ranges, 0.0);
  const int team_size = static_cast<int>(ranges);
#pragma omp parallel num_threads(team_size) if (ranges > 1)
  {
    const auto thread = static_cast<std::size_t>(omp_get_thread_num());
    const auto team = static_cast<std::size_t>(omp_get_num_threads());
    PairBatch& batch = pair_batches_[thread];
    std::vector<std::size_t>& live = pooled_live_[thread];
    // A team smaller than asked for takes the ranges in turn; alone, in order.
    const bool alone = team == 1;
    for (std::size_t t = thread; t < ranges; t += team) {
      const double start = omp_get_wtime();
      for (std::size_t w = split_.first(t); w < split_.end(t); ++w) {
        const std::size_t end = std::min(pair_blocks, (w + 1) * kPairBlocksPerReduce);
        for (std::size_t b = w * kPairBlocksPerReduce; b < end; ++b) {
          if (pair_pooled_[b] != 0) {
            pair_shares_.begin_pooled_block(b, thread);
            live.push_back(b);
          } else {
            pair_shares_.begin_block(b);
          }
          pair_block(b, batch, history_dt);
        }
        if (alone || reduce_on_the_way_[w] != 0) {
          reduce_block(w, history_dt, kick);
          reduce_done_[w] = 1;
          // The pooled blocks whose last reader this was give their buffers back.
          std::erase_if(live, [&](std::size_t b) {
            if (pair_last_reduce_[b] > w) return false;
            pair_shares_.release(b, thread);
            return true;
          });
        }
      }
      range_busy_[t] = omp_get_wtime() - start;
    }
  }
  for (std::size_t t = 0; t < ranges; ++t) split_.record(t, range_busy_[t]);
}

void Simulation::plan_thread_ranges(std::size_t threads) {
  // A block's weight: its listed pairs (the pair loop) and its particles (the reduce), a
  // particle counted as a pair. Only the ratios between blocks matter, and the measured speeds
  // make up for what the weights miss.
  const std::size_t n = particles_.size();
  const std::size_t blocks = reduce_blocks(n);
  block_weight_.resize(blocks);
  for (std::size_t w = 0; w < blocks; ++w) {
    const std::size_t first = w * kWallBlock, end = std::min(n, first + kWallBlock);
    block_weight_[w] =
        static_cast<double>(neighbors_.row_begin(end) - neighbors_.row_begin(first) + end - first);
  }
  split_.plan(block_weight_, threads);
  block_range_.resize(blocks);
  for (std::size_t t = 0; t < split_.threads(); ++t) {
    for (std::size_t w = split_.first(t); w < split_.end(t); ++w) block_range_[w] = t;
  }
}

// The pair loop over the rows of block b. Three passes per batch of rows: the pairs in reach are
// gathered into the thread's batch, the law runs over the whole batch (in vector registers where
// it covers the pairs' models), and the results are filed in list order (file_pair_batch): the
// same sums as one pair at a time.
void Simulation::pair_block(std::size_t b, PairBatch& batch, double history_dt) {
  const std::size_t n = particles_.size();
  const Particles& p = particles_;
  PairHistory& history = neighbors_.history();
  const double gap_bound = cohesive_gap_bound_;
  const std::size_t pair_count = neighbors_.pair_count();
  // Plain pointers, taken here: the loop below stores into the batch at every pair, and
  // through members the compiler would have to reload each array's start after each store.
  const Vec3* position = p.position.data();
  const Vec3* velocity = p.velocity.data();
  const Vec3* spin = p.angular_velocity.data();
  const double* radius = p.radius.data();
  const double* mass = p.mass.data();
  const int* material = p.material.data();
  const std::uint32_t* partner = neighbors_.partners();
  const PairHistory::Spring* kept = history.springs();
  const std::size_t block_end = std::min(n, (b + 1) * PairShares::kRows);
  for (std::size_t i = b * PairShares::kRows; i < block_end; ++i) {
    // The row sums go where the reduce finishes the particle's force (particles_.force and
    // .torque, .rolling_resistance): no array of their own (56 B a particle).
    particles_.force[i] = Vec3{};
    particles_.torque[i] = Vec3{};
    particles_.rolling_resistance[i] = 0.0;
    const Vec3 xi = position[i];
    const Vec3 vi = velocity[i];
    const Vec3 wi = spin[i];
    const double ri = radius[i];
    const double mass_i = mass[i];
    const PairParams* params_of = materials_.pair_row(material[i]);
    const std::size_t row_begin = neighbors_.row_begin(i), row_end = neighbors_.row_end(i);
    batch.reserve_more(row_end - row_begin);
    double* lanes = batch.fields();
    const std::size_t stride = batch.capacity();
    for (std::size_t k = row_begin; k < row_end; ++k) {
      // The partners' data is read through an index, which the hardware cannot foresee: ask
      // for a later pair's position and velocities now, so that they have arrived by then.
      if (k + kPrefetchPairs < pair_count) {
        const std::uint32_t ahead = partner[k + kPrefetchPairs];
        __builtin_prefetch(&position[ahead]);
        __builtin_prefetch(&velocity[ahead]);
        __builtin_prefetch(&spin[ahead]);
      }
      const std::uint32_t j = partner[k];
      const PairParams& params = params_of[material[j]];
      const Vec3 d = domain_.minimum_image(xi - position[j]);
      const double dist2 = norm2(d);
      const double rj = radius[j];
      const double touch = ri + rj;
      // Most listed pairs are within the skin but out of range: reject them on squared distance.
      const double reach = params.cohesion == CohesionModel::kNone ? touch : touch + gap_bound;
      if (dist2 >= reach * reach) {
        // Only a pair that acted at its last evaluation (or came into the list with a contact)
        // has a history or a share to clear: the others are rejected on the flag's byte alone.
        if (history.bonded(k)) {
          history.clear(k);
          pair_shares_.clear(neighbors_.incoming_slot(k));
        }
        continue;
      }
      if (batch.size() > 0 && batch.params() != &params) file_pair_batch(batch, b, history_dt);
      const std::size_t l = batch.add(params, k, static_cast<std::uint32_t>(i), j);
      double* lane = lanes + l;
      lane[kBatchDx * stride] = d.x;
      lane[kBatchDy * stride] = d.y;
      lane[kBatchDz * stride] = d.z;
      lane[kBatchDist2 * stride] = dist2;
      // The scalar law, for the models the batch does not cover, needs only the separation.
      if (!batch_law_covers(params)) continue;
      const Vec3 dv = vi - velocity[j];
      const Vec3 wj = spin[j];
      const PairHistory::Spring& h = kept[k];
      lane[kBatchRi * stride] = ri;
      lane[kBatchRj * stride] = rj;
      lane[kBatchMi * stride] = mass_i;
      lane[kBatchMj * stride] = mass[j];
      lane[kBatchDvx * stride] = dv.x;
      lane[kBatchDvy * stride] = dv.y;
      lane[kBatchDvz * stride] = dv.z;
      lane[kBatchWix * stride] = wi.x;
      lane[kBatchWiy * stride] = wi.y;
      lane[kBatchWiz * stride] = wi.z;
      lane[kBatchWjx * stride] = wj.x;
      lane[kBatchWjy * stride] = wj.y;
      lane[kBatchWjz * stride] = wj.z;
      lane[kBatchXix * stride] = h.tangential.x;
      lane[kBatchXiy * stride] = h.tangential.y;
      lane[kBatchXiz * stride] = h.tangential.z;
      lane[kBatchRoot * stride] = h.jkr_root;
    }
    if (batch.size() >= PairBatch::kFlushLanes) file_pair_batch(batch, b, history_dt);
  }
  if (batch.size() > 0) file_pair_batch(batch, b, history_dt);
}

// Runs the law over a batch and files each lane's result in the batch's (list) order: the pair's
// history (with its flag), the partner's share, and the row sums, which therefore add the same
// terms in the same order as one pair at a time. Lanes the batched law leaves (kBatchScalar) get
// the scalar law here, from the same inputs.
void Simulation::file_pair_batch(PairBatch& batch, std::size_t block, double history_dt) {
  batch.evaluate(history_dt, settings_.batched_pair_law);
  const Particles& p = particles_;
  const PairParams& params = *batch.params();
  PairHistory& history = neighbors_.history();
  for (std::size_t l = 0; l < batch.size(); ++l) {
    const std::size_t k = batch.pair(l);
    const std::uint32_t i = batch.row(l), j = batch.partner(l);
    const std::size_t slot = neighbors_.incoming_slot(k);
    const BatchLaneState state = batch.state(l);
    if (state == kBatchIdle) {
      history.clear(k);
      pair_shares_.clear(slot);
      continue;
    }
    Vec3 force, torque_i, torque_j;
    double rolling_i = 0.0, rolling_j = 0.0;
    if (state == kBatchActs) {
      history.set_acting(
          k, {batch.get(kBatchNewXix, l), batch.get(kBatchNewXiy, l), batch.get(kBatchNewXiz, l)},
          batch.get(kBatchNewRoot, l));
      // The scalar law also empties the rolling spring in the gap without gap friction; the
      // models the batch covers never fill it, so it is empty already.
      force = {batch.get(kBatchFx, l), batch.get(kBatchFy, l), batch.get(kBatchFz, l)};
      torque_i = {batch.get(kBatchTix, l), batch.get(kBatchTiy, l), batch.get(kBatchTiz, l)};
      torque_j = {batch.get(kBatchTjx, l), batch.get(kBatchTjy, l), batch.get(kBatchTjz, l)};
      rolling_i = batch.get(kBatchRollingI, l);
      rolling_j = batch.get(kBatchRollingJ, l);
    } else {
      const double ri = p.radius[i], rj = p.radius[j];
      const double touch = ri + rj;
      const double dist = std::sqrt(batch.get(kBatchDist2, l));
      const Vec3 d{batch.get(kBatchDx, l), batch.get(kBatchDy, l), batch.get(kBatchDz, l)};
      ContactInput c;
      c.overlap = touch - dist;
      c.normal = d * (1.0 / dist);
      c.r_eff = ri * rj / touch;
      c.m_eff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
      c.arm_i = ri - 0.5 * c.overlap;
      c.arm_j = rj - 0.5 * c.overlap;
      c.omega_i = p.angular_velocity[i];
      c.omega_j = p.angular_velocity[j];
      c.v_rel = p.velocity[i] - p.velocity[j] -
                cross(c.arm_i * c.omega_i + c.arm_j * c.omega_j, c.normal);
      if (params.rolling == RollingModel::kEpsd) {
        const double ii = p.inertia[i] + p.mass[i] * ri * ri;
        const double ij = p.inertia[j] + p.mass[j] * rj * rj;
        c.rolling_inertia = ii * ij / (ii + ij);
      }
      ContactHistory h = history.get(k);
      const ContactOutput out = evaluate_contact(params, c, h, history_dt);
      history.set(k, h);
      if (!out.active) {
        pair_shares_.clear(slot);
        continue;
      }
      force = out.force;
      torque_i = out.torque_i;
      torque_j = out.torque_j;
      rolling_i = out.rolling_i;
      rolling_j = out.rolling_j;
    }
    pair_shares_.set(slot, block, {force, torque_j, rolling_j});
    particles_.force[i] += force;
    particles_.torque[i] += torque_i;
    particles_.rolling_resistance[i] += rolling_i;
  }
  batch.clear();
}

// The reduce blocks the pair loop could not reduce on the way (compute_pair_forces).
void Simulation::reduce_forces(double history_dt, bool kick) {
  ScopedPhase phase(timers_.reduce);
  std::vector<std::size_t>& waiting = reduce_waiting_;
  waiting.clear();
  for (std::size_t b = 0; b < reduce_done_.size(); ++b) {
    if (reduce_done_[b] == 0) waiting.push_back(b);
  }
  // Each block by the thread whose range it is in, where its particles are in the cache.
  const std::size_t ranges = split_.threads();
  const int team_size = static_cast<int>(ranges);
#pragma omp parallel num_threads(team_size) if (ranges > 1 && !waiting.empty())
  {
    const auto thread = static_cast<std::size_t>(omp_get_thread_num());
    const auto team = static_cast<std::size_t>(omp_get_num_threads());
    for (std::size_t w : waiting) {
      if (block_range_[w] % team == thread) reduce_block(w, history_dt, kick);
    }
  }
}

// Per particle of reduce block b, in a fixed order: the pairs it heads, the pairs it is partner
// of, then the walls; then (during a step) the closing half kick. Blocks of particles are fixed,
// so the wall sums are the same whatever the thread count.
void Simulation::reduce_block(std::size_t b, double history_dt, bool kick) {
  const std::size_t n = particles_.size();
  const std::size_t walls = walls_.size();
  const std::size_t meshes_count = meshes_.size();
  Particles& p = particles_;
  const double half_dt = 0.5 * settings_.time_step;
  const Vec3 g = settings_.gravity;
  const std::size_t end = std::min(n, (b + 1) * kWallBlock);
  for (std::size_t i = b * kWallBlock; i < end; ++i) {
    Vec3 f = p.force[i], t = p.torque[i];  // the sums over i's own row (pair loop)
    double rolling = p.rolling_resistance[i];
    for (std::size_t slot = neighbors_.incoming_begin(i); slot < neighbors_.incoming_end(i);
         ++slot) {
      const PairShares::Share* share = pair_shares_.find(slot);
      if (share == nullptr) continue;
      f -= share->force;
      t += share->torque_j;
      rolling += share->rolling_j;
    }
    const double r = p.radius[i];
    // The walls within reach, in increasing order as before culling: the same sums.
    for (std::uint64_t m = wall_candidates_[i]; m != 0; m &= m - 1) {
      const auto w = static_cast<std::size_t>(std::countr_zero(m));
      const PlaneWall& wall = walls_[w];
      ContactHistory& history = wall_history_[i * walls + w];
      const PairParams& params = materials_.pair(p.material[i], wall.material);
      const double gap = wall.distance(p.position[i]);
      ContactInput c;
      c.overlap = r - gap;
      if (!contact_in_range(params, c.overlap, r, history)) {
        if (history.bonded != 0.0) history = ContactHistory{};
        continue;
      }
      c.normal = wall.normal;
      c.r_eff = r;
      c.m_eff = p.mass[i];
      c.arm_i = gap;
      c.omega_i = p.angular_velocity[i];
      c.v_rel = p.velocity[i] - wall.velocity - cross(c.arm_i * c.omega_i, c.normal);
      c.rolling_inertia = p.inertia[i] + p.mass[i] * r * r;
      const ContactOutput out = evaluate_contact(params, c, history, history_dt);
      f += out.force;
      t += out.torque_i;
      rolling += out.rolling_i;
      wall_block_force_[b * walls + w] -= out.force;
    }
    // Asked inline: most particles have no triangle near, and a call that returns an empty
    // result by value for each of them cost a sixth of a funnel's reduce (the caller's loads
    // of the result wait for the callee's stores).
    if (meshes_count > 0 && mesh_contacts_.has_slots(i)) {
      const MeshContactResult mesh = mesh_contacts_.evaluate(
          i, p, meshes_, materials_, cohesive_gap_bound_, history_dt,
          &mesh_block_force_[b * meshes_count], &mesh_block_torque_[b * meshes_count]);
      f += mesh.force;
      t += mesh.torque;
      rolling += mesh.rolling;
    }
    p.force[i] = f;
    p.torque[i] = t;
    p.rolling_resistance[i] = rolling;
    if (kick) {
      p.velocity[i] += half_dt * (f * p.inv_mass[i] + g);
      p.angular_velocity[i] =
          spin_kick_with_dry_rolling(p.angular_velocity[i], t, rolling, half_dt * p.inv_inertia[i]);
    }
  }
}

void Simulation::step() {
  if (!initialized_) initialize();
  if (!factories_.empty()) insert_due_particles();
  const double dt = settings_.time_step;
  const std::size_t n = particles_.size();
  const Vec3 g = settings_.gravity;
  Particles& p = particles_;
  // The two largest excesses d_i - h_i of a particle's displacement since the last rebuild over
  // its share of the skin (assign_listed_radii): a pair left out of the list can come into range
  // only once its two particles' excesses add up to more than zero.
  TopTwo moved;
  int too_fast = 0;
  // The largest squared displacement since the tools' candidates were searched (their own
  // reference positions, which the particle list's rebuilds may keep).
  double tool_moved2 = 0.0;
  {
    ScopedPhase phase(timers_.integrate);
    const Vec3* x0 = reference_position_.data();
    const double* listed_radius = listed_radius_.data();
    const std::vector<Vec3>& tool_reference = mesh_contacts_.reference_positions();
    const Vec3* xm = tool_reference.data();
    const std::size_t tracked = meshes_.empty() ? 0 : std::min(n, tool_reference.size());
    // A step moves a particle more than max_step_motion x its radius r once |v|^2 > fast2 r^2.
    const double fast2 = settings_.max_step_motion > 0.0
                             ? settings_.max_step_motion * settings_.max_step_motion / (dt * dt)
                             : INFINITY;
    const bool relax = time_ < settings_.relax_time;
    const double relax_speed = settings_.relax_speed;
    // By the threads' ranges of the pair loop (ThreadSplit), where the forces were just summed;
    // particles inserted since belong to the last range. The reductions take the largest
    // values, so their result does not depend on the split.
    const std::size_t ranges = std::max<std::size_t>(1, split_.threads());
    drift_partial_.resize(ranges);
    const auto range_of = [&](std::size_t t) {
      const std::size_t first = split_.threads() == 0 ? 0 : split_.first(t) * kWallBlock;
      const std::size_t last = t + 1 == ranges ? n : split_.end(t) * kWallBlock;
      return std::pair{std::min(n, first), std::min(n, last)};
    };
    // One range's kick and drift; its partial results on the thread's stack until the end (the
    // entries of the shared drift_partial_ share cache lines).
    const auto kick_and_drift = [&](std::size_t begin, std::size_t end) {
      TopTwo moved_here;
      int too_fast_here = 0;
      double tool_moved2_here = 0.0;
      for (std::size_t i = begin; i < end; ++i) {
        p.velocity[i] += (0.5 * dt) * (p.force[i] * p.inv_mass[i] + g);
        p.angular_velocity[i] =
            spin_kick_with_dry_rolling(p.angular_velocity[i], p.torque[i], p.rolling_resistance[i],
                                       0.5 * dt * p.inv_inertia[i]);
        const double r = p.radius[i];
        if (relax) cap_speed(p.velocity[i], p.angular_velocity[i], relax_speed, r);
        // The new position by components: as a Vec3 it was kept on the stack, written as three
        // 8-byte stores and read back as one 16-byte load, which cannot be forwarded from them,
        // a stall for every particle (perf annotate).
        Vec3& position = p.position[i];
        const Vec3& v = p.velocity[i];
        const double x = position.x + dt * v.x, y = position.y + dt * v.y,
                     z = position.z + dt * v.z;
        const double d2 = norm2(Vec3{x - x0[i].x, y - x0[i].y, z - x0[i].z});
        const bool fast = norm2(v) > fast2 * r * r;
        // NaN compares false: map it above any real value so a broken state cannot hide. A broken
        // or too fast particle keeps its last position, which the reports inspect and name.
        const bool finite = d2 <= 1e300;
        if (finite && !fast) {
          position.x = x;
          position.y = y;
          position.z = z;
        }
        moved_here.add(finite ? std::sqrt(d2) - (listed_radius[i] - r) : 1e301);
        too_fast_here |= fast ? 1 : 0;
        if (i < tracked) {
          const Vec3 from_tool = {x - xm[i].x, y - xm[i].y, z - xm[i].z};
          tool_moved2_here = std::max(tool_moved2_here, finite ? norm2(from_tool) : 1e301);
        }
      }
      return DriftPartial{moved_here.first, moved_here.second, tool_moved2_here, too_fast_here};
    };
    const int team_size = static_cast<int>(ranges);
#pragma omp parallel num_threads(team_size) if (ranges > 1 && n > kParallelMinimum)
    {
      const auto thread = static_cast<std::size_t>(omp_get_thread_num());
      const auto team = static_cast<std::size_t>(omp_get_num_threads());
      for (std::size_t t = thread; t < ranges; t += team) {
        const auto [begin, end] = range_of(t);
        drift_partial_[t] = kick_and_drift(begin, end);
      }
    }
    for (std::size_t t = 0; t < ranges; ++t) {
      const DriftPartial& part = drift_partial_[t];
      moved.merge(TopTwo{part.moved_first, part.moved_second});
      too_fast |= part.too_fast;
      tool_moved2 = std::max(tool_moved2, part.tool_moved2);
    }
  }
  time_ += dt;
  ++step_;
  if (moved.first > 1e300) report_non_finite();
  if (too_fast != 0) report_fast_particle();
  // Likewise a tool and a particle together may move the skin before they could touch.
  double tool_moved = 0.0;
  if (!meshes_.empty()) {
    for (MeshBody& body : meshes_) {
      if (body.moves()) body.place(time_);
    }
    tool_moved = mesh_contacts_.max_mesh_displacement(meshes_);
  }
  // The tools' candidates are complete while a particle's displacement from where they were
  // searched plus the tool's since then stays within the skin they were searched with. They
  // are searched again on their own when only that fails, and kept by a list rebuild when it
  // holds. Without particles a moving tool has nothing to find (and the skin may still be zero).
  const bool tools_stale =
      n > 0 && !meshes_.empty() &&
      (!mesh_contacts_.covers(n) || tool_moved + std::sqrt(tool_moved2) > mesh_contacts_.skin());
  // The second excess counts as no less than minus the largest share, so that no particle moves
  // more than the whole skin between rebuilds: the walls' culling counts on that
  // (find_wall_candidates). With one particle, or shares all equal, this is the criterion of
  // one skin for all: the two largest displacements together within the skin.
  if (pending_insertions_ || moved.first + std::max(moved.second, -0.5 * skin_) > 0.0) {
    rebuild(tools_stale);
  } else if (tools_stale) {
    rebuild_tool_candidates();
  }
  compute_forces(dt, true);
  if (time_ < settings_.relax_time) {
    // The closing half kick of a deep overlap would undo the cap in the state that is written.
    for (std::size_t i = 0; i < p.size(); ++i) {
      cap_speed(p.velocity[i], p.angular_velocity[i], settings_.relax_speed, p.radius[i]);
    }
  }
  if (energy_tracking_) {
    add_tool_work(dt);
    // Also between rebuilds: an instability that shakes particles in place moves none of them
    // far enough for a rebuild. One pass over the particles every so many steps costs little.
    constexpr std::int64_t kEnergyCheckSteps = 64;
    if (step_ % kEnergyCheckSteps == 0) check_energy();
  }
}

SimulationState Simulation::save_state() const {
  const SimulationStateView v = state_view();  // the same fields, copied
  return {v.time,
          v.step,
          v.skin,
          v.lost,
          v.particles,
          v.reference_position,
          v.listed_radius,
          v.listed_count,
          v.wall_history,
          {v.neighbors.offsets, v.neighbors.partner, v.neighbors.history.unpacked(),
           v.neighbors.builds},
          v.factories,
          v.mesh_contacts};
}

SimulationStateView Simulation::state_view() const {
  SimulationStateView view{time_,
                           step_,
                           skin_,
                           lost_,
                           particles_,
                           reference_position_,
                           listed_radius_,
                           listed_count_,
                           wall_history_,
                           neighbors_.view(),
                           {},
                           mesh_contacts_.save()};
  for (const ParticleFactory& f : factories_) view.factories.push_back(f.save());
  return view;
}

bool Simulation::factories_finished() const {
  for (const ParticleFactory& f : factories_) {
    if (!f.finished()) return false;
  }
  return true;
}

bool Simulation::clear_of_tools(const Vec3& x, double r) const {
  for (const MeshBody& body : meshes_) {
    for (const TriangleIndices& tri : body.local.triangles) {
      const Vec3 &a = body.world[tri[0]], &b = body.world[tri[1]], &c = body.world[tri[2]];
      bool far = false;
      for (int k = 0; k < 3 && !far; ++k) {
        far = std::min({a[k], b[k], c[k]}) > x[k] + r || std::max({a[k], b[k], c[k]}) < x[k] - r;
      }
      if (!far && norm2(x - closest_point_on_triangle(x, a, b, c).point) < r * r) return false;
    }
  }
  return true;
}

void Simulation::add_mesh(MeshBody mesh) {
  mesh.place(time_);
  meshes_.push_back(std::move(mesh));
  pending_insertions_ = true;
}

Wrench Simulation::mesh_wrench(std::size_t m) const {
  Wrench w;
  const std::size_t count = meshes_.size();
  if (count == 0) return w;
  for (std::size_t b = 0; b * count + m < mesh_block_force_.size(); ++b) {
    w.force += mesh_block_force_[b * count + m];
    w.torque += mesh_block_torque_[b * count + m];
  }
  return w;
}

void Simulation::insert_due_particles() {
  ScopedPhase phase(timers_.insert);
  // Factories stalled this long have a full or blocked region: a clear error beats a run that
  // silently never gets its particles.
  constexpr int kMaxStalledBatches = 50;
  const FreeSpace clear_of_walls = [this](const Vec3& x, double r) {
    for (const PlaneWall& w : walls_) {
      if (w.distance(x) < r) return false;
    }
    return !domain_.outside(x) && clear_of_tools(x, r);
  };
  for (ParticleFactory& factory : factories_) {
    if (factory.finished()) continue;
    const std::vector<ParticleSpec> due =
        factory.due(time_, particles_.position, particles_.radius, clear_of_walls);
    for (const ParticleSpec& spec : due) add_particle(spec);
    if (factory.stalled_batches() > kMaxStalledBatches) {
      throw ResultError("factory '" + factory.spec().name + "' found no room for " +
                        std::to_string(kMaxStalledBatches) +
                        " batches in a row (region full, or inside a wall); it placed " +
                        std::to_string(factory.inserted()) +
                        " particles: enlarge its region or lower its rate");
    }
  }
}

void Simulation::restore_state(SimulationState state) {
  const std::size_t n = state.particles.size();
  if (state.wall_history.size() != n * walls_.size()) {
    throw InputError("checkpoint: it was written for a scene with " +
                     std::to_string(n > 0 ? state.wall_history.size() / n : 0) +
                     " wall planes, this scene has " + std::to_string(walls_.size()));
  }
  for (int m : state.particles.material) {
    if (m < 0 || m >= materials_.size()) {
      throw InputError("checkpoint: a particle's material index " + std::to_string(m) +
                       " does not exist in this scene's materials");
    }
  }
  time_ = state.time;
  step_ = state.step;
  skin_ = state.skin;
  lost_ = state.lost;
  particles_ = std::move(state.particles);
  reference_position_ = std::move(state.reference_position);
  listed_radius_ = std::move(state.listed_radius);
  listed_count_ = state.listed_count;
  wall_history_ = std::move(state.wall_history);
  neighbors_.restore(std::move(state.neighbors));
  if (state.factories.size() != factories_.size()) {
    throw InputError("checkpoint: it has " + std::to_string(state.factories.size()) +
                     " factories, this scene has " + std::to_string(factories_.size()));
  }
  for (std::size_t k = 0; k < factories_.size(); ++k) factories_[k].restore(state.factories[k]);
  for (MeshBody& body : meshes_) body.place(time_);
  mesh_contacts_.restore(std::move(state.mesh_contacts), meshes_);
  double r_max = 0.0;
  for (double r : particles_.radius) r_max = std::max(r_max, r);
  r_min_ = smallest_radius();
  cohesive_gap_bound_ = materials_.max_cohesive_gap(r_max);
  pair_shares_.reset(particles_.size(), neighbors_.pair_count());
  find_reduce_dependencies();
  pending_insertions_ = false;
  initialized_ = true;
  find_wall_candidates();  // from the restored reference positions: the list's own
  start_energy_budget();   // anew: what entered before the checkpoint is not in it
}

std::size_t Simulation::active_pair_contacts() const {
  std::size_t count = 0;
  const PairHistory& history = neighbors_.history();
  for (std::size_t k = 0; k < history.size(); ++k) count += history.bonded(k) ? 1 : 0;
  return count;
}

std::size_t Simulation::active_wall_contacts() const {
  std::size_t count = 0;
  for (const ContactHistory& h : wall_history_) count += h.bonded != 0.0 ? 1 : 0;
  return count;
}

double Simulation::kinetic_energy() const {
  double energy = 0.0;
  const Particles& p = particles_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    energy +=
        0.5 * p.mass[i] * norm2(p.velocity[i]) + 0.5 * p.inertia[i] * norm2(p.angular_velocity[i]);
  }
  return energy;
}

Vec3 Simulation::wall_group_force(int group) const {
  Vec3 total;
  const std::size_t walls = walls_.size();
  if (walls == 0) return total;
  const std::size_t blocks = wall_block_force_.size() / walls;
  for (std::size_t b = 0; b < blocks; ++b) {
    for (std::size_t w = 0; w < walls; ++w) {
      if (walls_[w].group == group) total += wall_block_force_[b * walls + w];
    }
  }
  return total;
}

}  // namespace clod
