// Elastic normal impact against Hertz theory (Johnson 1985, Section 11.4):
//   delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5),  F_max = 4/3 E* sqrt(R*) delta_max^(3/2)
//   t_c = 2.9432 (15 m* / (16 E* sqrt(R*)))^(2/5) v^(-1/5)
#include <gtest/gtest.h>

#include <cmath>

#include "support/two_body.hpp"

namespace clod {
namespace {

struct ImpactRecord {
  double duration = 0.0, max_overlap = 0.0, max_force = 0.0;
};

ImpactRecord record(Simulation& sim, bool wall, double r, double steps_limit) {
  ImpactRecord rec;
  const double dt = sim.settings().time_step;
  for (int s = 0; s < steps_limit; ++s) {
    sim.step();
    const Particles& p = sim.particles();
    const double overlap =
        wall ? r - p.position[0].z : 2.0 * r - norm(p.position[1] - p.position[0]);
    if (overlap > 0.0) rec.duration += dt;
    rec.max_overlap = std::max(rec.max_overlap, overlap);
    rec.max_force = std::max(rec.max_force, norm(p.force[0]));
  }
  return rec;
}

struct Theory {
  double duration, max_overlap, max_force;
};

Theory hertz(double m_eff, double r_eff, double e_star, double v) {
  const double k = 15.0 * m_eff / (16.0 * e_star * std::sqrt(r_eff));
  const double d = std::pow(k * v * v, 0.4);
  return {2.9432 * std::pow(k, 0.4) * std::pow(v, -0.2), d,
          4.0 / 3.0 * e_star * std::sqrt(r_eff) * std::pow(d, 1.5)};
}

Interaction elastic_frictionless() {
  Interaction in;
  in.restitution = 1.0;
  in.static_friction = 0.0;
  return in;
}

TEST(HertzImpact, SphereSphereMatchesTheoryWithinOnePercent) {
  const double r = 5e-3, v = 0.5, dt = 2e-8;
  auto sim = test::make_simulation({test::glass()}, elastic_frictionless(), {}, dt);
  sim->add_particle(test::sphere({0, 0, 0}, r, {v, 0, 0}));
  sim->add_particle(test::sphere({2 * r + 1e-6, 0, 0}, r, {-v, 0, 0}));
  const ImpactRecord rec = record(*sim, false, r, 3000);
  const Material g = test::glass();
  const double m = test::sphere_mass(g.density, r);
  const Theory t = hertz(m / 2, r / 2, effective_youngs_modulus(g, g), 2 * v);
  EXPECT_NEAR(rec.duration / t.duration, 1.0, 0.01);
  EXPECT_NEAR(rec.max_overlap / t.max_overlap, 1.0, 0.01);
  EXPECT_NEAR(rec.max_force / t.max_force, 1.0, 0.01);
  // Elastic and frictionless: the spheres leave with the speed they came.
  EXPECT_NEAR(sim->particles().velocity[0].x / -v, 1.0, 1e-6);
}

TEST(HertzImpact, SphereWallMatchesTheoryWithinOnePercent) {
  const double r = 5e-3, v = 0.5, dt = 2e-8;
  std::vector<PlaneWall> walls{{{0, 0, 0}, {0, 0, 1}, 1, 0, {}}};
  auto sim =
      test::make_simulation({test::glass(), test::steel()}, elastic_frictionless(), walls, dt);
  sim->add_particle(test::sphere({0, 0, r + 1e-7}, r, {0, 0, -v}));
  const ImpactRecord rec = record(*sim, true, r, 3000);
  const Material g = test::glass(), s = test::steel();
  const Theory t = hertz(test::sphere_mass(g.density, r), r, effective_youngs_modulus(g, s), v);
  EXPECT_NEAR(rec.duration / t.duration, 1.0, 0.01);
  EXPECT_NEAR(rec.max_overlap / t.max_overlap, 1.0, 0.01);
  EXPECT_NEAR(rec.max_force / t.max_force, 1.0, 0.01);
  EXPECT_NEAR(sim->particles().velocity[0].z / v, 1.0, 1e-6);
  // The wall feels the reaction: at the end the contact is over and its force is zero.
  EXPECT_EQ(norm(sim->wall_group_force(0)), 0.0);
}

}  // namespace
}  // namespace clod
