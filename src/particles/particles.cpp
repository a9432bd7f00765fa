#include "particles/particles.hpp"

#include <algorithm>
#include <cmath>

namespace clod {

std::size_t Particles::add(const ParticleSpec& spec, double density, std::int64_t particle_id) {
  const double r = spec.radius;
  const double m = density * 4.0 / 3.0 * M_PI * r * r * r;
  const double inertia_value = 0.4 * m * r * r;
  position.push_back(spec.position);
  velocity.push_back(spec.velocity);
  angular_velocity.push_back(spec.angular_velocity);
  force.push_back({});
  torque.push_back({});
  rolling_resistance.push_back(0.0);
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(inertia_value);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / inertia_value);
  material.push_back(spec.material);
  tag.push_back(spec.tag);
  id.push_back(particle_id);
  next_id_ = std::max(next_id_, particle_id + 1);
  return position.size() - 1;
}

namespace {
template <class T>
void gather(std::vector<T>& values, std::span<const std::size_t> order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = values[order[k]];
  values.swap(out);
}
}  // namespace

void Particles::reorder(std::span<const std::size_t> order) {
  gather(position, order);
  gather(velocity, order);
  gather(angular_velocity, order);
  gather(force, order);
  gather(torque, order);
  gather(rolling_resistance, order);
  gather(radius, order);
  gather(mass, order);
  gather(inertia, order);
  gather(inv_mass, order);
  gather(inv_inertia, order);
  gather(material, order);
  gather(tag, order);
  gather(id, order);
}

}  // namespace clod
