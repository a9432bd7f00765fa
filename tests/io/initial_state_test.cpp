// Starting states that are not physical are refused before the run, naming the particles, the
// wall or the tool and the fix: deep overlaps (from single particles, a CSV bed, a box fill),
// particles behind a wall or outside a box, inside a solid tool, coincident ones, absurd radii
// and speeds, and counts the machine cannot hold. A relaxation pushes deep overlaps apart on
// request.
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

/// Two 1 mm soil spheres on the x axis whose surfaces overlap by `overlap` (m).
std::string pair(double overlap) {
  return kHeader + "particles:\n  - {material: soil, radius: 0.001, position: [0, 0, 0]}\n" +
         "  - {material: soil, radius: 0.001, position: [" + std::to_string(0.002 - overlap) +
         ", 0, 0]}\n";
}

std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    build_scene(parse_scene(text, "scene.yaml", sets));
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(InitialState, DeepOverlapIsRefusedNamingTheParticlesAndTheFix) {
  // The issue's case: 90 % overlapped (of the diameter), released at once.
  const std::string e = error_of(pair(0.0018));
  EXPECT_NE(e.find("particle 0 = particles[0] and particle 1 = particles[1] overlap by 0.0018 m, "
                   "180 % of the smaller radius"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("simulation.initial_overlap (now 0.2"), std::string::npos) << e;
  EXPECT_NE(e.find("simulation.relax_overlaps"), std::string::npos) << e;
}

TEST(InitialState, OverlapsOfASettledBedAreAccepted) {
  // A settled soil bed (G = 1 MPa) has overlaps up to about 8 % of the radius; 20 % is the
  // default limit.
  EXPECT_EQ(error_of(pair(0.00008)), "");
  EXPECT_EQ(error_of(pair(0.00019)), "");
  EXPECT_NE(error_of(pair(0.00021)), "");
  // The limit is a scene key.
  EXPECT_EQ(error_of(pair(0.0005), {"simulation.initial_overlap=0.6"}), "");
  EXPECT_NE(error_of(pair(0.0005), {"simulation.initial_overlap=1.5"}).find("at most 1"),
            std::string::npos);
}

TEST(InitialState, ParticleBehindAPlaneWallIsRefused) {
  const std::string e =
      error_of(kHeader +
               "walls:\n  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}\n"
               "particles:\n  - {material: soil, radius: 0.001, position: [0, 0, 0.01]}\n"
               "  - {material: soil, radius: 0.001, position: [0.01, 0, -0.004]}\n");
  EXPECT_NE(e.find("particle 1 = particles[1] at (0.01, 0, -0.004) lies outside walls[0], its "
                   "centre 0.004 m behind the plane"),
            std::string::npos)
      << e;
}

TEST(InitialState, ParticleOutsideABoxIsRefusedNamingTheFace) {
  // The issue's case: started outside the box walls, it was shot in at 14 m/s.
  const std::string e =
      error_of(kHeader +
               "walls:\n  - {type: box, min: [0, 0, 0], max: [0.1, 0.1, 0.1], material: steel}\n"
               "particles:\n  - {material: soil, radius: 0.001, position: [0.05, 0.05, 0.05]}\n"
               "  - {material: soil, radius: 0.001, position: [0.05, 0.12, 0.05]}\n");
  EXPECT_NE(e.find("particle 1 = particles[1] at (0.05, 0.12, 0.05) lies outside walls[0], the "
                   "box's face y = max"),
            std::string::npos)
      << e;
}

TEST(InitialState, DeepOverlapWithAWallIsRefused) {
  const std::string e =
      error_of(kHeader +
               "walls:\n  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}\n"
               "particles:\n  - {material: soil, radius: 0.001, position: [0, 0, 0.0005]}\n");
  EXPECT_NE(e.find("particle 0 = particles[0] overlaps walls[0] by 0.0005 m, 50 % of its radius"),
            std::string::npos)
      << e;
}

TEST(InitialState, DeepOverlapWithAToolAndParticlesInsideASolidToolAreRefused) {
  const std::string plate =
      kHeader +
      "meshes:\n  - {name: plate, shape: {kind: plate, length: 0.1, width: 0.1, thickness: "
      "0.005}, material: steel}\n";  // top face z = 0, bottom z = -0.005
  const std::string overlap = error_of(
      plate + "particles:\n  - {material: soil, radius: 0.001, position: [0, 0, 0.0004]}\n");
  EXPECT_NE(overlap.find("particle 0 = particles[0] overlaps mesh 'plate' by 0.0006 m, 60 % of its "
                         "radius"),
            std::string::npos)
      << overlap;
  const std::string inside = error_of(
      plate + "particles:\n  - {material: soil, radius: 0.001, position: [0.02, 0.01, -0.0025]}\n");
  EXPECT_NE(inside.find("particle 0 = particles[0] at (0.02, 0.01, -0.0025) lies inside the solid "
                        "mesh 'plate'"),
            std::string::npos)
      << inside;
  // Resting on it is fine.
  EXPECT_EQ(error_of(plate + "particles:\n  - {material: soil, radius: 0.001, position: [0, 0, "
                             "0.00099]}\n"),
            "");
}

TEST(InitialState, CsvBedWithARowTwiceIsRefusedNamingTheRows) {
  const fs::path dir = fs::temp_directory_path() / ("clod_initial_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "bed.csv") << "time,id,x,y,z,radius,material\n"
                                 << "0,7,0,0,0.01,0.001,soil\n"
                                 << "0,8,0.005,0,0.01,0.001,soil\n"
                                 << "0,9,0.005,0,0.01,0.001,soil\n";
  const std::string text = kHeader + "particles:\n  - {csv: bed.csv}\n";
  std::string e;
  try {
    build_scene(parse_scene(text, (dir / "scene.yaml").string()));
  } catch (const SceneError& error) {
    e = error.what();
  }
  EXPECT_NE(e.find("particle 1 = particles[0] (bed.csv, data row 2, id 8) and particle 2 = "
                   "particles[0] (bed.csv, data row 3, id 9) are at the same point"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("remove the duplicate"), std::string::npos) << e;
  // Coincident particles cannot be relaxed apart (no direction to push them).
  std::string relaxed;
  try {
    build_scene(parse_scene(text, (dir / "scene.yaml").string(),
                            {"simulation.relax_overlaps={time: 0.01}"}));
  } catch (const SceneError& error) {
    relaxed = error.what();
  }
  EXPECT_NE(relaxed.find("are at the same point"), std::string::npos) << relaxed;
  fs::remove_all(dir);
}

TEST(InitialState, BoxFillReachingBehindAWallIsRefused) {
  const std::string e = error_of(
      kHeader +
      "walls:\n  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}\n"
      "particles:\n  - {box: {min: [0, 0, -0.01], max: [0.02, 0.02, 0.01]}, count: 200, material: "
      "soil, radius: 0.001}\n");
  EXPECT_NE(e.find("of its box) at ("), std::string::npos) << e;
  EXPECT_NE(e.find("lies outside walls[0]"), std::string::npos) << e;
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

TEST(InitialState, InitialSpeedTooHighForTheTimeStepIsRefused) {
  const std::string e = error_of(kHeader +
                                 "particles:\n  - {material: soil, radius: 0.001, position: [0, "
                                 "0, 0], velocity: [0, 0, -1.0e4]}\n");
  EXPECT_NE(e.find("particles[0]: an initial speed of 1e+04 m/s moves a particle of radius 0.001 "
                   "m by"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("tunnelling"), std::string::npos) << e;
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
  EXPECT_NE(index.find("particles[0].count"), std::string::npos) << index;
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

TEST(InitialState, RelaxationPushesDeepOverlapsApartSlowly) {
  // Released at once, the pair overlapping by 90 % of its radius leaves at several m/s; with
  // the relaxation no particle exceeds its capped speed, and the pair ends apart and slow.
  const std::string text = pair(0.0009);
  const BuiltScene built = build_scene(
      parse_scene(text, "scene.yaml", {"simulation.relax_overlaps={time: 0.02, max_speed: 0.1}"}));
  Simulation& sim = *built.simulation;
  double fastest = 0.0;
  while (sim.time() < 0.04) {
    sim.step();
    for (const Vec3& v : sim.particles().velocity) fastest = std::max(fastest, norm(v));
  }
  const Particles& p = sim.particles();
  EXPECT_LE(fastest, 0.1 + 1e-12);
  EXPECT_GT(norm(p.position[1] - p.position[0]), 0.0019) << "pushed apart";
  // Without it the same pair flies apart fast (too slow for the step check to stop it).
  const BuiltScene at_once =
      build_scene(parse_scene(text, "scene.yaml", {"simulation.initial_overlap=1"}));
  fastest = 0.0;
  while (at_once.simulation->time() < 0.04) {
    at_once.simulation->step();
    for (const Vec3& v : at_once.simulation->particles().velocity)
      fastest = std::max(fastest, norm(v));
  }
  EXPECT_GT(fastest, 1.0);
}

}  // namespace
}  // namespace clod
