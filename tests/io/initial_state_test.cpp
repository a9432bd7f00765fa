// Starting states that are not physical are refused before the run: absurd radii, and counts
// the machine cannot hold.
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/scene_builder.hpp"
#include "io/scene_error.hpp"
#include "io/scene_spec.hpp"

namespace fs = std::filesystem;

namespace clod {
namespace {

const std::string kHeader =
    R"(simulation: {time_step: auto, end_time: 0.05, gravity: [0, 0, 0]}
materials:
  soil: {density: 2600, shear_modulus: 1.0e6, poisson: 0.36}
  steel: {density: 7800, shear_modulus: 7.0e10, poisson: 0.30}
interactions:
  - {materials: [soil, soil], restitution: 0.5, static_friction: 0.3}
  - {materials: [soil, steel], restitution: 0.5, static_friction: 0.3}
)";

std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    build_scene(parse_scene(text, "scene.yaml", sets));
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(InitialState, AbsurdRadiusIsRefused) {
  // The issue's case: a 1e11 m particle ran with a kinetic energy of 1e40 J.
  const std::string e = error_of(kHeader +
                                 "particles:\n  - {material: soil, radius: 1.0e11, position: [0, "
                                 "0, 0], velocity: [0, 0, -1]}\n");
  EXPECT_NE(e.find("scene.yaml:9: particles[0].radius: a radius of 1e+11 m is larger than any "
                   "particle Clod simulates (10 m)"),
            std::string::npos)
      << e;
}

TEST(InitialState, AbsurdCountsAreRefusedBeforeAnythingIsAllocated) {
  const std::string box = kHeader +
                          "particles:\n  - box: {min: [0, 0, 0], max: [10, 10, 10]}\n"
                          "    count: 1000\n    material: soil\n    radius: 0.001\n";
  const auto start = std::chrono::steady_clock::now();
  const std::string memory = error_of(box, {"particles.0.count=1000000000"});
  EXPECT_NE(
      memory.find("particles[0].count: the scene would have 1e+09 particles, which need about "
                  "4.1 TB of memory"),
      std::string::npos)
      << memory;
  EXPECT_NE(memory.find("this machine has"), std::string::npos) << memory;
  const std::string index = error_of(box, {"particles.0.count=3000000000"});
  EXPECT_NE(index.find("more than Clod can index"), std::string::npos) << index;
  const std::string mass =
      error_of(kHeader +
               "factories:\n  - {region: {box: {min: [0, 0, 0], max: [1, 1, 1]}}, material: soil, "
               "mass: 1.0e9, radius: 0.001}\n");
  EXPECT_NE(mass.find("factories[0].mass: the scene would have"), std::string::npos) << mass;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  // A box that cannot hold its count gives up at its first particle without room.
  const std::string full =
      error_of(box, {"particles.0.count=200000", "particles.0.box.max=[0.02, 0.02, 0.02]"});
  EXPECT_NE(full.find("could place only"), std::string::npos) << full;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
}

}  // namespace
}  // namespace clod
