// A checkpoint written from the live state (Simulation::state_view, what `clod run` writes) is
// byte for byte the one written from a copy of it (save_state), and reads back to that state.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/checkpoint.hpp"
#include "support/falling_bed.hpp"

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
  auto sim = test::falling_bed(600, 0.02, 0.03, 9, {0, 0, -0.5});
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
