// Two cohesive soil spheres in a simulation: they settle at JKR's zero-load overlap, and when
// pulled apart slowly the force passes through the maximum tension 3 pi gamma R* and vanishes
// at delta_c (reference study Eq. 5-6).
#include <gtest/gtest.h>

#include <cmath>

#include "contact/normal_jkr.hpp"
#include "support/two_body.hpp"

namespace clod {
namespace {

constexpr double kR = 1e-3, kGamma = 0.14;

std::unique_ptr<Simulation> touching_pair(CohesionModel model) {
  Interaction in;
  in.restitution = 0.5;
  in.static_friction = 0.5;
  in.surface_energy = kGamma;
  in.cohesion = model;
  auto sim = test::make_simulation({test::soil()}, in, {}, 2e-6);
  sim->add_particle(test::sphere({0, 0, 0}, kR));
  sim->add_particle(test::sphere({2 * kR, 0, 0}, kR));
  return sim;
}

// Slots change when the particles are spatially sorted; ids do not.
std::size_t slot(const Simulation& sim, std::int64_t id) {
  return sim.particles().id[0] == id ? 0 : 1;
}

double overlap(const Simulation& sim) {
  return 2 * kR - norm(sim.particles().position[1] - sim.particles().position[0]);
}

class JkrPull : public ::testing::TestWithParam<CohesionModel> {};

TEST_P(JkrPull, SettlesAtZeroLoadOverlapThenBreaksAtDeltaC) {
  auto sim = touching_pair(GetParam());
  const Material soil = test::soil();
  const double e_star = effective_youngs_modulus(soil, soil), r_eff = kR / 2;
  for (int s = 0; s < 20000; ++s) sim->step();
  const double a0 = std::cbrt(9.0 * M_PI * kGamma * r_eff * r_eff / e_star);
  const double delta0 = jkr_overlap_of_radius(a0, r_eff, e_star, kGamma);
  EXPECT_NEAR(overlap(*sim) / delta0, 1.0, 0.005);

  // Displacement-controlled separation at 20 micrometres per second: positions are prescribed
  // before each step (a velocity alone would be overridden by the half-step kick of the
  // cohesive force), and forces are read where the step evaluated them.
  const double v = 2e-5, dt = sim->settings().time_step;
  const double start = norm(sim->particles().position[1] - sim->particles().position[0]);
  const Vec3 centre = 0.5 * (sim->particles().position[0] + sim->particles().position[1]);
  double max_tension = 0.0, break_overlap = 0.0, previous = overlap(*sim);
  for (int s = 0; s < 1000000; ++s) {
    const double half = 0.5 * (start + v * dt * s);
    Particles& p = sim->particles();
    p.position[slot(*sim, 0)] = centre - Vec3{half, 0, 0};
    p.position[slot(*sim, 1)] = centre + Vec3{half, 0, 0};
    p.velocity[slot(*sim, 0)] = {-v / 2, 0, 0};
    p.velocity[slot(*sim, 1)] = {v / 2, 0, 0};
    sim->step();
    const double f = sim->particles().force[slot(*sim, 1)].x;  // attraction pulls 1 back: f < 0
    max_tension = std::max(max_tension, -f);
    if (f == 0.0) {
      break_overlap = previous;
      break;
    }
    previous = overlap(*sim);
  }
  EXPECT_NEAR(max_tension / (3.0 * M_PI * kGamma * r_eff), 1.0, 0.005);
  EXPECT_NEAR(break_overlap / jkr_critical_overlap(r_eff, e_star, kGamma), 1.0, 0.005);
}

INSTANTIATE_TEST_SUITE_P(BothJkrModels, JkrPull,
                         ::testing::Values(CohesionModel::kJkr, CohesionModel::kJkrHysteretic));

}  // namespace
}  // namespace clod
