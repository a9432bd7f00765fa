// A checkpoint written from the live state (Simulation::state_view, what `clod run` writes) is
// byte for byte the one written from a copy of it (save_state), and reads back to that state.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/checkpoint.hpp"
#include "particles/box_fill.hpp"
#include "support/two_body.hpp"

namespace fs = std::filesystem;

namespace clod {
namespace {

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CheckpointView, TheLiveStateAndItsCopyWriteTheSameFile) {
  Interaction in;
  in.restitution = 0.4;
  in.static_friction = 0.5;
  in.rolling_friction = 0.2;
  in.surface_energy = 0.14;
  Domain d;
  d.bounded = true;
  d.min = {0, 0, -0.01};
  d.max = {0.02, 0.02, 0.1};
  d.periodic = {true, true, false};
  std::vector<PlaneWall> walls{{{0, 0, 0}, {0, 0, 1}, 0, 0, {}}};
  auto sim = test::make_simulation({test::soil()}, in, walls, 2e-5, {0, 0, -9.81}, d);
  BoxFillRequest fill;
  fill.min = {0, 0, 0};
  fill.max = {0.02, 0.02, 0.03};
  fill.count = 600;
  fill.size = SizeDistribution::uniform(0.8e-3, 1.2e-3);
  fill.seed = 9;
  const BoxFillResult placed = fill_box(fill, {}, {});
  for (std::size_t k = 0; k < placed.centres.size(); ++k) {
    sim->add_particle(test::sphere(placed.centres[k], placed.radii[k], {0, 0, -0.5}));
  }
  for (int s = 0; s < 300; ++s) sim->step();
  ASSERT_GT(sim->active_pair_contacts(), 100u);  // history to write

  const fs::path dir = fs::temp_directory_path() / ("clod_ckpt_view_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  write_checkpoint((dir / "copy.ckpt").string(), sim->save_state(), "scene", "physics");
  write_checkpoint((dir / "view.ckpt").string(), sim->state_view(), "scene", "physics");
  const std::string copy = bytes_of(dir / "copy.ckpt"), view = bytes_of(dir / "view.ckpt");
  EXPECT_GT(copy.size(), 100000u);
  EXPECT_TRUE(copy == view) << "the files differ (sizes " << copy.size() << ", " << view.size()
                            << ")";
  // No temporary is left beside them.
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 2u);

  const LoadedCheckpoint loaded = read_checkpoint((dir / "view.ckpt").string());
  EXPECT_EQ(loaded.state.step, sim->save_state().step);
  EXPECT_EQ(loaded.state.neighbors.history.size(), sim->save_state().neighbors.history.size());
  EXPECT_EQ(loaded.state.particles.position, sim->particles().position);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace clod
