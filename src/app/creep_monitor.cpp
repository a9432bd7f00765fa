#include "app/creep_monitor.hpp"

#include <algorithm>
#include <numeric>

#include "analysis/creep.hpp"

namespace clod {

double CreepMonitor::check(const Simulation& sim) {
  const Particles& p = sim.particles();
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  std::vector<std::int64_t> ids(order.size());
  std::vector<Vec3> positions(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    ids[k] = p.id[order[k]];
    positions[k] = p.position[order[k]];
  }
  double speed = -1.0;
  const double interval = sim.time() - time_;
  if (!ids_.empty() && interval > 0.0) {
    const double moved = median_displacement(ids_, positions_, ids, positions);
    if (moved >= 0.0) speed = moved / interval;
  }
  ids_.swap(ids);
  positions_.swap(positions);
  time_ = sim.time();
  last_speed_ = speed;
  return speed;
}

}  // namespace clod
