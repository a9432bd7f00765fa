#include "particles/factory.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "particles/placement_grid.hpp"

namespace clod {

ParticleFactory::ParticleFactory(FactorySpec spec)
    : spec_(std::move(spec)), rng_(spec_.seed), next_batch_(spec_.start_time) {}

double ParticleFactory::particle_mass(double r) const {
  return spec_.density * 4.0 / 3.0 * M_PI * r * r * r;
}

bool ParticleFactory::finished() const {
  if (spec_.mass > 0.0) {
    // Done when the next particle would overshoot the target by more than half its mass.
    const double typical =
        particle_mass(pending_radius_ > 0.0 ? pending_radius_ : spec_.size.max_radius());
    return inserted_mass_ + 0.5 * typical >= spec_.mass;
  }
  return inserted_ >= spec_.count;
}

double ParticleFactory::batch_interval() const {
  // A flat region refills once the previous batch has left its slab (one largest diameter):
  // at the inserted speed, or after falling from rest under 9.81 m/s^2.
  const double slab = 2.0 * spec_.size.max_radius();
  const double speed = norm(spec_.velocity);
  const double by_speed = speed > 0.0 ? 1.05 * slab / speed : INFINITY;
  const double by_fall = 1.05 * std::sqrt(2.0 * slab / 9.81);
  return std::min(by_speed, by_fall);
}

Vec3 ParticleFactory::sample_point(double r) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  switch (spec_.region) {
    case FactorySpec::Region::kBox:
      return {spec_.min.x + r + (spec_.max.x - spec_.min.x - 2 * r) * unit(rng_),
              spec_.min.y + r + (spec_.max.y - spec_.min.y - 2 * r) * unit(rng_),
              spec_.min.z + r + (spec_.max.z - spec_.min.z - 2 * r) * unit(rng_)};
    case FactorySpec::Region::kRectangle:
      return {spec_.min.x + r + (spec_.max.x - spec_.min.x - 2 * r) * unit(rng_),
              spec_.min.y + r + (spec_.max.y - spec_.min.y - 2 * r) * unit(rng_),
              spec_.min.z + (spec_.size.max_radius() - r) * (2.0 * unit(rng_) - 1.0)};
    case FactorySpec::Region::kDisc: {
      // Uniform over the disc that keeps the whole sphere inside the rim.
      const double rho = (spec_.disc_radius - r) * std::sqrt(unit(rng_));
      const double phi = 2.0 * M_PI * unit(rng_);
      return {spec_.centre.x + rho * std::cos(phi), spec_.centre.y + rho * std::sin(phi),
              spec_.centre.z + (spec_.size.max_radius() - r) * (2.0 * unit(rng_) - 1.0)};
    }
  }
  return spec_.centre;
}

std::vector<ParticleSpec> ParticleFactory::due(double t, std::span<const Vec3> existing_centres,
                                               std::span<const double> existing_radii,
                                               const FreeSpace& free_space) {
  std::vector<ParticleSpec> out;
  if (finished() || t < next_batch_) return out;
  const bool at_once = spec_.rate <= 0.0;
  const bool flat = spec_.region != FactorySpec::Region::kBox;
  // How much this batch may insert: all that is left, or what the rate has made due by now.
  const double elapsed = t - spec_.start_time;
  double budget_count = INFINITY, budget_mass = INFINITY;
  if (!at_once) {
    if (spec_.mass > 0.0) {
      budget_mass = spec_.rate * (elapsed + batch_interval()) - inserted_mass_;
    } else {
      budget_count =
          std::floor(spec_.rate * (elapsed + batch_interval())) - static_cast<double>(inserted_);
    }
  }
  // Neighbours for the overlap test: a grid over the existing particles near the region.
  const double r_max = spec_.size.max_radius();
  double existing_max = 0.0;
  for (double r : existing_radii) existing_max = std::max(existing_max, r);
  Vec3 lo = spec_.min, hi = spec_.max;
  if (spec_.region == FactorySpec::Region::kDisc) {
    lo = spec_.centre - Vec3{spec_.disc_radius, spec_.disc_radius, r_max};
    hi = spec_.centre + Vec3{spec_.disc_radius, spec_.disc_radius, r_max};
  } else if (spec_.region == FactorySpec::Region::kRectangle) {
    lo.z = spec_.min.z - r_max;
    hi = {spec_.max.x, spec_.max.y, spec_.min.z + r_max};
  }
  // Every sphere that can reach into the region, and those placed now, in a grid: a test per
  // attempt against the spheres of 27 cells instead of all of them. A box that waits for room
  // (the layers of a bed, every step until the soil below has settled) made the old scan over
  // every nearby sphere, for every attempt, a serial part of each step.
  const double reach = r_max + existing_max;
  std::vector<std::size_t> near;
  for (std::size_t k = 0; k < existing_centres.size(); ++k) {
    const Vec3& x = existing_centres[k];
    if (x.x > lo.x - reach && x.x < hi.x + reach && x.y > lo.y - reach && x.y < hi.y + reach &&
        x.z > lo.z - reach && x.z < hi.z + reach) {
      near.push_back(k);
    }
  }
  // How many this batch may add at most: the grid's size hint (its cells and its arrays).
  const double left = spec_.mass > 0.0 ? std::max(0.0, spec_.mass - inserted_mass_) /
                                             particle_mass(spec_.size.min_radius())
                                       : static_cast<double>(spec_.count - inserted_);
  const double hint = left >= 0.0 ? std::min({left, budget_count, 1.0e6}) : 0.0;
  PlacementGrid grid(lo, hi, 2.0 * std::max(r_max, existing_max),
                     near.size() + static_cast<std::size_t>(hint) + 1);
  for (std::size_t k : near) grid.insert(existing_centres[k], existing_radii[k]);
  std::size_t placed_now = 0;
  double mass_now = 0.0;
  while (!finished()) {
    if (pending_radius_ <= 0.0) pending_radius_ = spec_.size.sample(rng_);
    const double r = pending_radius_;
    const double m = particle_mass(r);
    if (static_cast<double>(placed_now) + 1.0 > budget_count || mass_now + 0.5 * m > budget_mass)
      break;
    bool placed = false;
    for (int attempt = 0; attempt < spec_.attempts_per_particle && !placed; ++attempt) {
      const Vec3 x = sample_point(r);
      if (!grid.free(x, r) || (free_space && !free_space(x, r))) continue;
      out.push_back({x, spec_.velocity, {}, r, spec_.material, spec_.tag});
      grid.insert(x, r);
      placed = true;
    }
    if (!placed) break;  // the region is full for now: try again next batch
    ++placed_now;
    ++inserted_;
    mass_now += m;
    inserted_mass_ += m;
    pending_radius_ = 0.0;
  }
  stalled_ = out.empty() && !finished() ? stalled_ + 1 : 0;
  next_batch_ = t + (flat || !at_once ? batch_interval() : 0.0);
  return out;
}

std::string ParticleFactory::save() const {
  std::ostringstream s;
  s.precision(17);
  s << inserted_ << ' ' << inserted_mass_ << ' ' << next_batch_ << ' ' << pending_radius_ << ' '
    << stalled_ << ' ' << rng_;
  return s.str();
}

void ParticleFactory::restore(const std::string& state) {
  std::istringstream s(state);
  s >> inserted_ >> inserted_mass_ >> next_batch_ >> pending_radius_ >> stalled_ >> rng_;
}

}  // namespace clod
