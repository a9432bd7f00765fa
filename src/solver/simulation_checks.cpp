// Simulation's run-time checks: the energy budget, and the cold paths that stop a run whose
// state has gone wrong with a message that says which particle, where, and the probable cause
// that the state shows. None of them changes the state of a run that passes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "geometry/closest_point.hpp"
#include "solver/initial_state.hpp"
#include "solver/simulation.hpp"

namespace clod {

namespace {

constexpr std::size_t kParallelMinimum = 2048;

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

std::string vec(const Vec3& v) {
  return "(" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ")";
}

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

double Simulation::cohesion_allowance(double r) const {
  // Snapping into a cohesive contact releases at most the pull-off force (3/2) pi gamma R*
  // (R* <= r) over the attractive range delta_c and the equilibrium overlap (about 1.2 delta_c);
  // a particle takes part in at most about 12 contacts.
  double gamma = 0.0;
  for (int a = 0; a < materials_.size(); ++a) {
    for (int b = 0; b < materials_.size(); ++b) {
      if (materials_.has_interaction(a, b)) {
        gamma = std::max(gamma, materials_.pair(a, b).surface_energy);
      }
    }
  }
  if (gamma <= 0.0) return 0.0;
  return 12.0 * 3.0 * M_PI * gamma * r * materials_.max_cohesive_gap(r);
}

void Simulation::start_energy_budget() {
  energy_tracking_ = settings_.max_energy_gain > 0.0;
  energy_input_ = 0.0;
  if (!energy_tracking_) return;
  const InitialStateReport state =
      inspect_initial_state(particles_, domain_, walls_, meshes_, materials_, INFINITY);
  double allowance = 0.0;
  for (double r : particles_.radius) allowance += cohesion_allowance(r);
  const auto [kinetic, gravity_work] = kinetic_and_gravity_work();
  energy_budget_ = kinetic + state.elastic_energy + allowance;
  gravity_work_counted_ = gravity_work;  // done before the budget started
}

void Simulation::add_tool_work(double dt) {
  // |power| dt: work the tools do on the particles adds energy, work they take out does not
  // lower the budget (so that it stays an upper bound on what the particles can have).
  for (std::size_t m = 0; m < meshes_.size(); ++m) {
    const MeshBody& body = meshes_[m];
    if (!body.moves()) continue;
    const Wrench w = mesh_wrench(m);
    const Vec3 v = body.velocity.at(body.reference_point());
    energy_input_ += std::abs(dot(w.force, v) + dot(w.torque, body.velocity.angular)) * dt;
  }
  for (std::size_t k = 0; k < walls_.size(); ++k) {
    if (norm2(walls_[k].velocity) == 0.0) continue;
    Vec3 force;
    const std::size_t walls = walls_.size();
    for (std::size_t b = 0; b * walls + k < wall_block_force_.size(); ++b) {
      force += wall_block_force_[b * walls + k];
    }
    energy_input_ += std::abs(dot(force, walls_[k].velocity)) * dt;
  }
}

std::pair<double, double> Simulation::kinetic_and_gravity_work() const {
  const Particles& p = particles_;
  const std::size_t n = p.size();
  const std::size_t listed = std::min(n, reference_position_.size());
  const Vec3* x0 = reference_position_.data();
  const Vec3 g = settings_.gravity;
  double kinetic = 0.0, gravity_work = 0.0;
#pragma omp parallel for reduction(+ : kinetic, gravity_work) schedule(static) \
    if (n > kParallelMinimum)
  for (std::size_t i = 0; i < n; ++i) {
    kinetic +=
        0.5 * p.mass[i] * norm2(p.velocity[i]) + 0.5 * p.inertia[i] * norm2(p.angular_velocity[i]);
    if (i < listed) gravity_work += p.mass[i] * dot(g, p.position[i] - x0[i]);
  }
  return {kinetic, gravity_work};
}

void Simulation::check_energy() {
  const Particles& p = particles_;
  const std::size_t n = p.size();
  const auto [kinetic, gravity_work] = kinetic_and_gravity_work();
  // Gravity's work since the last check is exact (a conservative force: m g . displacement);
  // only what it added counts, what it took back is not subtracted.
  energy_budget_ += std::max(0.0, gravity_work - gravity_work_counted_) + energy_input_;
  gravity_work_counted_ = gravity_work;
  energy_input_ = 0.0;
  if (!(kinetic > settings_.max_energy_gain * energy_budget_)) return;
  std::size_t fastest = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (norm2(p.velocity[i]) > norm2(p.velocity[fastest])) fastest = i;
  }
  throw ResultError(
      "the kinetic energy jumped to " + num(kinetic) + " J at step " + std::to_string(step_) +
      " (t = " + num(time_) + " s), more than " + num(settings_.max_energy_gain) +
      " times all the energy that entered the run (" + num(energy_budget_) +
      " J: the initial kinetic and elastic energy, cohesion, gravity's and the tools' work and "
      "the inserted particles). No physical process does that: the integration is unstable. "
      "The fastest particle is particle " +
      std::to_string(p.id[fastest]) + " at " + vec(p.position[fastest]) + " m, " +
      num(norm(p.velocity[fastest])) +
      " m/s. Probable cause: the time step is too large for these materials (use "
      "simulation.time_step: auto or a smaller value); simulation.max_energy_gain: 0 turns "
      "this check off");
}

void Simulation::report_fast_particle() const {
  const Particles& p = particles_;
  const double dt = settings_.time_step;
  std::size_t worst = 0;
  double worst_ratio = -1.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double ratio = norm(p.velocity[i]) * dt / p.radius[i];
    if (ratio > worst_ratio) {
      worst_ratio = ratio;
      worst = i;
    }
  }
  const double speed = norm(p.velocity[worst]);
  // The velocity change the contacts gave it over the last step (two half kicks), beside its
  // weight: what flung it, if anything did.
  const double contact_kick = norm(p.force[worst]) * p.inv_mass[worst] * dt;
  const double weight = p.mass[worst] * norm(settings_.gravity);
  std::string cause;
  if (contact_kick >= 0.5 * speed) {
    cause = "a contact force of " + num(norm(p.force[worst])) + " N" +
            (weight > 0.0 ? " (" + num(norm(p.force[worst]) / weight) + " times its weight)"
                          : std::string()) +
            " flung it: a deep overlap (particles pressed into each other or into a tool, "
            "e.g. by a tool moving too fast, or a time step too large for these materials)";
  } else if (step_ <= 1) {
    cause = "it starts this fast: its initial velocity is too high for this time step";
  } else {
    cause =
        "it gathered speed over several steps: the time step may be too large for these "
        "materials (an unstable integration), or a tool or wall drives it this fast";
  }
  throw ResultError(
      "particle " + std::to_string(p.id[worst]) + " at " + vec(p.position[worst]) + " m moves " +
      num(worst_ratio) + " of its radius (" + num(p.radius[worst]) + " m) in one step at step " +
      std::to_string(step_) + " (t = " + num(time_) + " s): speed " + num(speed) +
      " m/s with a time step of " + num(dt) + " s (at most " + num(settings_.max_step_motion) +
      " of the radius per step is resolved). A particle this fast passes through particles and "
      "thin tool walls before a contact can stop it (tunnelling). Probable cause: " +
      cause +
      ". Lower simulation.time_step (or rayleigh_fraction) or what drives the particle; "
      "simulation.max_step_motion: 0 turns this check off");
}

void Simulation::report_non_finite() const {
  const Particles& p = particles_;
  const std::size_t n = p.size();
  // The broken particle with the smallest id: the integrate loop kept its last finite position.
  std::size_t bad = n;
  for (std::size_t i = 0; i < n; ++i) {
    const bool broken = !finite(p.velocity[i]) || !finite(p.force[i]) || !finite(p.position[i]) ||
                        !std::isfinite(p.mass[i]) ||
                        !(norm2(settings_.time_step * p.velocity[i]) <= 1e300);
    if (broken && (bad == n || p.id[i] < p.id[bad])) bad = i;
  }
  std::string what = "particle state became NaN or infinite at step " + std::to_string(step_) +
                     " (t = " + num(time_) + " s)";
  if (bad == n) {
    throw ResultError(what +
                      ": the time step is probably too large for these materials; use "
                      "simulation.time_step: auto or a smaller value");
  }
  const Vec3 x = p.position[bad];
  const double r = p.radius[bad];
  what += ": particle " + std::to_string(p.id[bad]) + " at " + vec(x) + " m (its last finite " +
          "position), velocity " + vec(p.velocity[bad]) + " m/s, contact force " +
          vec(p.force[bad]) + " N";
  // What the state shows, most specific first.
  std::string cause;
  if (!std::isfinite(p.mass[bad]) || !std::isfinite(p.inertia[bad]) || !std::isfinite(r)) {
    cause = "its mass is not finite (radius " + num(r) +
            " m): a particle this large cannot be simulated";
  }
  std::size_t partner = n;
  double deepest = 0.0;
  for (std::size_t j = 0; j < n && cause.empty(); ++j) {
    if (j == bad || !finite(p.position[j])) continue;
    const double small = std::min(r, p.radius[j]);
    const double dist = norm(domain_.minimum_image(x - p.position[j]));
    if (dist <= 1e-9 * small) {
      cause = "particles " + std::to_string(p.id[bad]) + " and " + std::to_string(p.id[j]) +
              " are at the same point, so their contact has no normal (0/0); remove the "
              "duplicate";
    } else if ((r + p.radius[j] - dist) / small > deepest) {
      deepest = (r + p.radius[j] - dist) / small;
      partner = j;
    }
  }
  if (cause.empty() && deepest > 0.5) {
    cause = "a deep overlap: particles " + std::to_string(p.id[bad]) + " and " +
            std::to_string(p.id[partner]) + " overlap by " + num(100.0 * deepest) +
            " % of the smaller radius, and the contact force overflowed";
  }
  for (std::size_t w = 0; w < walls_.size() && cause.empty(); ++w) {
    const double gap = walls_[w].distance(x);
    if (gap < 0.0) {
      cause = "the particle is behind wall plane " + std::to_string(w) +
              " (its centre on the wrong side)";
    } else if (r - gap > 0.5 * r) {
      cause = "a deep overlap with wall plane " + std::to_string(w) + " (" +
              num(100.0 * (r - gap) / r) + " % of its radius)";
    }
  }
  for (std::size_t m = 0; m < meshes_.size() && cause.empty(); ++m) {
    const MeshBody& body = meshes_[m];
    double d2 = INFINITY;
    for (const TriangleIndices& t : body.local.triangles) {
      d2 = std::min(d2, norm2(x - closest_point_on_triangle(x, body.world[t[0]], body.world[t[1]],
                                                            body.world[t[2]])
                                      .point));
    }
    if (d2 < 0.25 * r * r) {
      cause = "a deep overlap with mesh '" + body.name + "' (" +
              num(100.0 * (r - std::sqrt(d2)) / r) + " % of its radius)";
    }
  }
  const Vec3 v = p.velocity[bad];
  if (cause.empty() && finite(p.force[bad]) && !std::isnan(v.x + v.y + v.z)) {
    cause = "its speed grew without bound (" + num(std::hypot(v.x, v.y, v.z)) +
            " m/s), an unstable integration: the time step is probably too large for these "
            "materials; use simulation.time_step: auto or a smaller value";
  }
  if (cause.empty()) {
    throw ResultError(what +
                      ". No coincident particles, deep overlap or infinite mass: the "
                      "time step is probably too large for these materials; use "
                      "simulation.time_step: auto or a smaller value");
  }
  throw ResultError(what + ". Cause: " + cause);
}

}  // namespace clod
