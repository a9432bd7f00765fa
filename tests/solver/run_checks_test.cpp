// The run-time checks of Simulation: a particle too fast for the time step, an energy jump
// that only an unstable integration makes, and a NaN whose message names what the state
// shows (coincident particles, a runaway speed) instead of always blaming the time step.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "geometry/mesh_body.hpp"
#include "geometry/shapes.hpp"
#include "solver/simulation.hpp"
#include "support/two_body.hpp"

namespace clod {
namespace {

Interaction plain(double e) {
  Interaction in;
  in.restitution = e;
  in.static_friction = 0.3;
  return in;
}

/// Runs up to `steps` steps and returns the message of the error that stopped the run, or "".
std::string error_within(Simulation& sim, int steps) {
  try {
    for (int s = 0; s < steps; ++s) sim.step();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(RunChecks, ParticleFastEnoughToTunnelThroughAPlateStopsTheRun) {
  // The case: at 10^4 m/s a 1 mm particle crosses 200 radii per 2e-5 s step and comes
  // out under a 5 mm plate without ever touching it.
  auto sim = test::make_simulation({test::soil(), test::steel()}, plain(0.5), {}, 2e-5);
  MeshBody plate;
  plate.name = "plate";
  PlateParams params;
  params.length = params.width = 0.1;
  params.thickness = 0.005;
  plate.local = make_plate(params);  // top face z = 0
  plate.material = 1;
  sim->add_mesh(std::move(plate));
  sim->add_particle(test::sphere({0, 0, 0.01}, 1e-3, {0, 0, -1e4}));
  const std::string e = error_within(*sim, 10);
  ASSERT_NE(e, "") << "it ran on; the particle is at z = " << sim->particles().position[0].z;
  EXPECT_NE(e.find("particle 0 at (0, 0,"), std::string::npos) << e;
  EXPECT_NE(e.find("1e+04 m/s"), std::string::npos) << e;
  EXPECT_NE(e.find("tunnelling"), std::string::npos) << e;
  EXPECT_NE(e.find("initial velocity"), std::string::npos) << e;
  EXPECT_GT(sim->particles().position[0].z, -0.005) << "stopped before it passed the plate";
}

TEST(RunChecks, SlowParticlesAreNotStopped) {
  auto sim = test::make_simulation({test::soil()}, plain(0.5), {}, 2e-5);
  // 0.5 of the radius per step is the limit: 24 m/s for 1 mm and 2e-5 s.
  sim->add_particle(test::sphere({0, 0, 0}, 1e-3, {24.0, 0, 0}));
  EXPECT_EQ(error_within(*sim, 10), "");
  SimulationSettings off;
  off.time_step = 2e-5;
  off.max_step_motion = 0.0;  // the check can be turned off
  MaterialTable table({test::soil()});
  table.set_interaction(0, 0, plain(0.5));
  Simulation unchecked(table, {}, {}, off);
  unchecked.add_particle(test::sphere({0, 0, 0}, 1e-3, {1e4, 0, 0}));
  EXPECT_EQ(error_within(unchecked, 10), "");
}

/// A column of five 1 mm soil spheres settling onto a floor, with the energy check on.
std::unique_ptr<Simulation> column(double dt, double max_step_motion) {
  const double r = 1e-3;
  MaterialTable table({test::soil()});
  table.set_interaction(0, 0, plain(0.9));
  SimulationSettings settings;
  settings.gravity = {0, 0, -9.81};
  settings.time_step = dt;
  settings.max_energy_gain = 10.0;
  settings.max_step_motion = max_step_motion;
  std::vector<PlaneWall> floor{{{0, 0, 0}, {0, 0, 1}, 0, 0, {}}};
  auto sim = std::make_unique<Simulation>(table, Domain{}, floor, settings);
  for (int k = 0; k < 5; ++k) sim->add_particle(test::sphere({0, 0, r + 2.0 * r * k}, r));
  return sim;
}

TEST(RunChecks, EnergyJumpOfAnUnstableIntegrationStopsTheRun) {
  // With a time step about three Rayleigh times long the contacts oscillate with growing
  // amplitude: the kinetic energy soon exceeds ten times all the energy there ever was (the
  // spheres' elastic energy and gravity's work). The step check is off to show the energy
  // check alone; with both on, the first to see the instability stops the run.
  auto unstable = column(5e-4, 0.0);
  const std::string e = error_within(*unstable, 20000);
  ASSERT_NE(e, "") << "ran on; kinetic energy " << unstable->kinetic_energy() << " J";
  EXPECT_NE(e.find("kinetic energy jumped"), std::string::npos) << e;
  EXPECT_NE(e.find("times all the energy that entered"), std::string::npos) << e;
  EXPECT_NE(e.find("time step is too large"), std::string::npos) << e;
  // At 20 % of the Rayleigh time the same column settles without a word.
  auto stable = column(3.2e-5, 0.5);
  EXPECT_EQ(error_within(*stable, 20000), "");
}

TEST(RunChecks, NanFromCoincidentParticlesSaysSo) {
  // Two particles at one point have no contact normal: 0/0 at the first force evaluation.
  auto sim = test::make_simulation({test::glass()}, plain(0.5), {}, 1e-7);
  sim->add_particle(test::sphere({0.01, 0, 0}, 1e-3));
  sim->add_particle(test::sphere({0.01, 0, 0}, 1e-3));
  const std::string e = error_within(*sim, 10);
  EXPECT_NE(e.find("NaN"), std::string::npos) << e;
  EXPECT_NE(e.find("particles 0 and 1 are at the same point"), std::string::npos) << e;
  EXPECT_NE(e.find("(0.01, 0, 0)"), std::string::npos) << e;
  EXPECT_EQ(e.find("time step"), std::string::npos) << "not blamed on the time step: " << e;
}

TEST(RunChecks, NanFromARunawaySpeedSaysSo) {
  MaterialTable table({test::glass()});
  table.set_interaction(0, 0, plain(0.5));
  SimulationSettings settings;
  settings.time_step = 1e-5;
  settings.max_step_motion = 0.0;
  Simulation sim(table, {}, {}, settings);
  sim.add_particle(test::sphere({0, 0, 0}, 1e-3));
  sim.add_particle(test::sphere({0.1, 0, 0}, 1e-3, {1e160, 0, 0}));
  const std::string e = error_within(sim, 10);
  EXPECT_NE(e.find("NaN or infinite"), std::string::npos) << e;
  EXPECT_NE(e.find("particle 1 at (0.1, 0, 0)"), std::string::npos) << e;
  EXPECT_NE(e.find("speed grew without bound (1e+160 m/s)"), std::string::npos) << e;
}

}  // namespace
}  // namespace clod
