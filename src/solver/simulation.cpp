#include "solver/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "contact/contact_law.hpp"

namespace clod {

namespace {
// Wall forces are summed per block of this many particles, then over blocks in order: the sum
// is the same whatever the thread count.
constexpr std::size_t kWallBlock = 1024;
// Below this many particles a parallel region costs more than it saves.
constexpr std::size_t kParallelMinimum = 2048;
}  // namespace

Simulation::Simulation(MaterialTable materials, Domain domain, std::vector<PlaneWall> walls,
                       SimulationSettings settings)
    : materials_(std::move(materials)),
      domain_(domain),
      walls_(std::move(walls)),
      settings_(settings) {}

std::size_t Simulation::add_particle(const ParticleSpec& spec) {
  const std::size_t slot =
      particles_.add(spec, materials_.material(spec.material).density, particles_.next_id());
  wall_history_.resize(particles_.size() * walls_.size());
  pending_insertions_ = true;
  return slot;
}

void Simulation::initialize() {
  if (initialized_) return;
  double r_min = 0.0;
  if (!particles_.empty()) {
    r_min = *std::min_element(particles_.radius.begin(), particles_.radius.end());
  }
  skin_ = settings_.skin > 0.0 ? settings_.skin : 0.1 * r_min;
  initialized_ = true;
  rebuild();
  compute_forces(0.0);  // initial forces; contact history is not advanced
}

bool Simulation::needs_rebuild() const {
  if (pending_insertions_) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  const std::size_t n = particles_.size();
  const Vec3* x = particles_.position.data();
  const Vec3* x0 = reference_position_.data();
  double worst = 0.0;
#pragma omp parallel for reduction(max : worst) schedule(static) if (n > kParallelMinimum)
  for (std::size_t i = 0; i < n; ++i) {
    const double d2 = norm2(x[i] - x0[i]);
    // NaN compares false: map it to infinity so a broken state cannot hide.
    worst = std::max(worst, d2 <= 1e300 ? d2 : 1e301);
  }
  if (worst > 1e300) {
    throw std::runtime_error("particle state became NaN or infinite at step " +
                             std::to_string(step_) + " (t = " + std::to_string(time_) +
                             " s): the time step is probably too large for these materials; "
                             "use simulation.time_step: auto or a smaller value");
  }
  return worst > limit2;
}

void Simulation::rebuild() {
  ScopedPhase phase(timers_.neighbor);
  const std::size_t n = particles_.size();
  const std::size_t walls = walls_.size();
  for (Vec3& x : particles_.position) domain_.wrap(x);

  // New slot k holds old slot order[k]: lost particles dropped, periodically sorted by cell.
  std::vector<std::size_t> order;
  order.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!domain_.outside(particles_.position[i])) order.push_back(i);
  }
  lost_ += n - order.size();
  double r_max = 0.0;
  for (double r : particles_.radius) r_max = std::max(r_max, r);
  const double extra = skin_ + materials_.max_cohesive_gap(r_max);
  const double cell_size = 2.0 * r_max + extra;
  const bool sort = neighbors_.builds() % static_cast<std::size_t>(std::max(1, settings_.sort_every)) == 0;
  if (sort && !order.empty()) {
    CellGrid grid;
    grid.build(particles_.position, domain_, cell_size);
    std::vector<std::size_t> sorted;
    sorted.reserve(order.size());
    for (std::uint32_t i : grid.sorted()) {
      if (!domain_.outside(particles_.position[i])) sorted.push_back(i);
    }
    order.swap(sorted);
  }
  const bool identity = order.size() == n && std::is_sorted(order.begin(), order.end());
  if (!identity) {
    particles_.reorder(order);
    std::vector<ContactHistory> history(order.size() * walls);
    for (std::size_t k = 0; k < order.size(); ++k) {
      for (std::size_t w = 0; w < walls; ++w) history[k * walls + w] = wall_history_[order[k] * walls + w];
    }
    wall_history_.swap(history);
  }
  // Particles inserted since the last build have no history in the old list.
  std::vector<std::size_t> old_slot(order);
  const std::size_t previously_listed = reference_position_.size();
  for (std::size_t& s : old_slot) {
    if (s >= previously_listed) s = NeighborList::kNewSlot;
  }
  for (int a = 0; a < 3; ++a) {
    if (domain_.periodic[a] && domain_.length(a) < 2.0 * cell_size) {
      throw std::runtime_error("domain: periodic length along " + std::string(1, "xyz"[a]) +
                               " is shorter than twice the contact range (" +
                               std::to_string(2.0 * cell_size) + " m); enlarge domain.min/max");
    }
  }
  neighbors_.build(particles_.position, particles_.radius, domain_, extra, cell_size, old_slot);
  reference_position_ = particles_.position;
  pending_insertions_ = false;
  const std::size_t pairs = neighbors_.pair_count();
  pair_force_.resize(pairs);
  pair_torque_i_.resize(pairs);
  pair_torque_j_.resize(pairs);
}

void Simulation::compute_forces(double history_dt) {
  compute_pair_forces(history_dt);
  gather_pair_forces();
  compute_wall_forces(history_dt);
}

void Simulation::compute_pair_forces(double history_dt) {
  ScopedPhase phase(timers_.pair_forces);
  const std::size_t n = particles_.size();
  const Particles& p = particles_;
  std::vector<ContactHistory>& history = neighbors_.history();
#pragma omp parallel for schedule(dynamic, 256) if (n > kParallelMinimum)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 xi = p.position[i];
    const double ri = p.radius[i];
    const int mi = p.material[i];
    for (std::size_t k = neighbors_.row_begin(i); k < neighbors_.row_end(i); ++k) {
      const std::uint32_t j = neighbors_.partner(k);
      const PairParams& params = materials_.pair(mi, p.material[j]);
      const Vec3 d = domain_.minimum_image(xi - p.position[j]);
      const double dist2 = norm2(d);
      const double rj = p.radius[j];
      const double touch = ri + rj;
      if (params.cohesion == CohesionModel::kNone && dist2 >= touch * touch) {
        history[k] = ContactHistory{};
        pair_force_[k] = pair_torque_i_[k] = pair_torque_j_[k] = Vec3{};
        continue;
      }
      const double dist = std::sqrt(dist2);
      ContactInput c;
      c.overlap = touch - dist;
      c.normal = d / dist;
      c.r_eff = ri * rj / touch;
      c.m_eff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
      c.arm_i = ri - 0.5 * c.overlap;
      c.arm_j = rj - 0.5 * c.overlap;
      c.omega_i = p.angular_velocity[i];
      c.omega_j = p.angular_velocity[j];
      c.v_rel = p.velocity[i] - p.velocity[j] - cross(c.arm_i * c.omega_i + c.arm_j * c.omega_j, c.normal);
      if (params.rolling == RollingModel::kEpsd) {
        const double ii = p.inertia[i] + p.mass[i] * ri * ri;
        const double ij = p.inertia[j] + p.mass[j] * rj * rj;
        c.rolling_inertia = ii * ij / (ii + ij);
      }
      const ContactOutput out = evaluate_contact(params, c, history[k], history_dt);
      pair_force_[k] = out.force;
      pair_torque_i_[k] = out.torque_i;
      pair_torque_j_[k] = out.torque_j;
    }
  }
}

void Simulation::gather_pair_forces() {
  ScopedPhase phase(timers_.gather);
  const std::size_t n = particles_.size();
  Vec3* force = particles_.force.data();
  Vec3* torque = particles_.torque.data();
#pragma omp parallel for schedule(static) if (n > kParallelMinimum)
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 f, t;
    for (std::size_t k = neighbors_.row_begin(i); k < neighbors_.row_end(i); ++k) {
      f += pair_force_[k];
      t += pair_torque_i_[k];
    }
    for (std::uint32_t k : neighbors_.incoming(i)) {
      f -= pair_force_[k];
      t += pair_torque_j_[k];
    }
    force[i] = f;
    torque[i] = t;
  }
}

void Simulation::compute_wall_forces(double history_dt) {
  if (walls_.empty()) return;
  ScopedPhase phase(timers_.walls);
  const std::size_t n = particles_.size();
  const std::size_t walls = walls_.size();
  const std::size_t blocks = (n + kWallBlock - 1) / kWallBlock;
  wall_block_force_.assign(blocks * walls, Vec3{});
  Particles& p = particles_;
#pragma omp parallel for schedule(static) if (n > kParallelMinimum)
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t end = std::min(n, (b + 1) * kWallBlock);
    for (std::size_t i = b * kWallBlock; i < end; ++i) {
      const double r = p.radius[i];
      for (std::size_t w = 0; w < walls; ++w) {
        const PlaneWall& wall = walls_[w];
        ContactHistory& history = wall_history_[i * walls + w];
        const PairParams& params = materials_.pair(p.material[i], wall.material);
        const double gap = wall.distance(p.position[i]);
        ContactInput c;
        c.overlap = r - gap;
        if (!contact_in_range(params, c.overlap, r, history)) {
          history = ContactHistory{};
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
        p.force[i] += out.force;
        p.torque[i] += out.torque_i;
        wall_block_force_[b * walls + w] -= out.force;
      }
    }
  }
}

void Simulation::step() {
  if (!initialized_) initialize();
  const double dt = settings_.time_step;
  const std::size_t n = particles_.size();
  const Vec3 g = settings_.gravity;
  Particles& p = particles_;
  {
    ScopedPhase phase(timers_.integrate);
#pragma omp parallel for schedule(static) if (n > kParallelMinimum)
    for (std::size_t i = 0; i < n; ++i) {
      p.velocity[i] += (0.5 * dt) * (p.force[i] * p.inv_mass[i] + g);
      p.angular_velocity[i] += (0.5 * dt * p.inv_inertia[i]) * p.torque[i];
      p.position[i] += dt * p.velocity[i];
    }
  }
  time_ += dt;
  ++step_;
  bool rebuild_now;
  {
    ScopedPhase phase(timers_.neighbor);
    rebuild_now = needs_rebuild();
  }
  if (rebuild_now) rebuild();
  compute_forces(dt);
  {
    ScopedPhase phase(timers_.integrate);
    const std::size_t m = particles_.size();
#pragma omp parallel for schedule(static) if (m > kParallelMinimum)
    for (std::size_t i = 0; i < m; ++i) {
      p.velocity[i] += (0.5 * dt) * (p.force[i] * p.inv_mass[i] + g);
      p.angular_velocity[i] += (0.5 * dt * p.inv_inertia[i]) * p.torque[i];
    }
  }
}

std::size_t Simulation::active_pair_contacts() const {
  std::size_t count = 0;
  for (const ContactHistory& h : neighbors_.history()) count += h.bonded != 0.0 ? 1 : 0;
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
    energy += 0.5 * p.mass[i] * norm2(p.velocity[i]) + 0.5 * p.inertia[i] * norm2(p.angular_velocity[i]);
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
