// A key a scene leaves out takes the default of the struct that owns it: a minimal scene, with
// one entry of every kind and only its required keys, reads as default-constructed structs.
// (Before the key tables, static_friction fell back to 0 in a scene and 0.5 in Interaction{}.)
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/scene_key_tables.hpp"
#include "io/scene_spec.hpp"
#include "support/table_defaults.hpp"

namespace fs = std::filesystem;

namespace clod {
namespace {

const std::string kMinimal = R"(simulation:
  end_time: 1.0e-4
  stop: {kinetic_energy: 1.0e-9, clog: {mesh: mesh0}}
  relax_overlaps: {time: 1.0e-5}
domain: {min: [-1, -1, -1], max: [1, 1, 1]}
materials:
  glass: {density: 2500, shear_modulus: 2.6e10, poisson: 0.25}
interactions:
  - {materials: [glass, glass], restitution: 0.5}
particles:
  - {material: glass, radius: 0.005, position: [0, 0, 0.1]}
  - {box: {min: [-0.1, -0.1, 0.2], max: [0.1, 0.1, 0.3]}, count: 2, material: glass, radius: 0.005}
  - {csv: bed.csv}
factories:
  - {region: {box: {min: [-0.1, -0.1, 0.4], max: [0.1, 0.1, 0.5]}}, material: glass, radius: 0.005, count: 1}
meshes:
  - {shape: {kind: plate, length: 0.1, width: 0.1}, material: glass}
  - shape: {kind: plate, length: 0.1, width: 0.1}
    material: glass
    rotate: {axis: [0, 0, 1], angle_deg: 10}
    motion: {type: translation, velocity: [1, 0, 0]}
  - shape: {kind: plate, length: 0.1, width: 0.1}
    material: glass
    motion: {type: rotation, axis: [0, 0, 1], angular_speed: 1}
  - shape: {kind: plate, length: 0.1, width: 0.1}
    material: glass
    motion: {type: rolling, velocity: [1, 0, 0], hub: [0, 0, 0.1], radius: 0.1}
  - {shape: {kind: plate, length: 0.1, width: 0.1}, material: glass}
mechanism:
  mjcf: model.xml
  bodies: {mesh4: body}
  drives: [{joint: hinge, rate: 1}]
output:
  section: {min: [-1, -1, -1], max: [1, 1, 1], interval: 0.001}
)";

class SceneDefaults : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("clod_scene_defaults_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    // The reader only checks that these exist.
    std::ofstream(dir_ / "bed.csv") << "x,y,z,radius\n0,0,0.6,0.005\n";
    std::ofstream(dir_ / "model.xml") << "<mujoco/>\n";
    scene_ = parse_scene(kMinimal, (dir_ / "minimal.yaml").string());
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
  SceneSpec scene_;
};

TEST_F(SceneDefaults, SimulationStopClogAndRelaxAreTheStructs) {
  test::expect_table_defaults(simulation_keys(), scene_.simulation, {"end_time"}, "simulation");
  SimulationSpec s = scene_.simulation;
  s.end_time = SimulationSpec{}.end_time;
  ASSERT_TRUE(s.stop && s.stop->clog && s.relax_overlaps);
  s.stop.reset();
  s.relax_overlaps.reset();
  EXPECT_TRUE(s == SimulationSpec{});

  StopSpec stop = *scene_.simulation.stop;
  test::expect_table_defaults(stop_keys(), stop, {"kinetic_energy"}, "simulation.stop");
  stop.kinetic_energy = 0.0;
  stop.clog.reset();
  EXPECT_TRUE(stop == StopSpec{});

  ClogSpec clog = *scene_.simulation.stop->clog;
  test::expect_table_defaults(clog_keys(), clog, {}, "simulation.stop.clog");
  clog.mesh.clear();
  clog.where.clear();
  EXPECT_TRUE(clog == ClogSpec{});

  RelaxSpec relax = *scene_.simulation.relax_overlaps;
  relax.time = RelaxSpec{}.time;
  EXPECT_TRUE(relax == RelaxSpec{});
}

TEST_F(SceneDefaults, DomainAndInteractionAreTheStructs) {
  test::expect_table_defaults(domain_keys(), scene_.domain, {"min", "max"}, "domain");
  EXPECT_EQ(scene_.domain.periodic, Domain{}.periodic);

  ASSERT_EQ(scene_.interactions.size(), 1u);
  Interaction in = scene_.interactions[0].values;
  test::expect_table_defaults(interaction_keys(), in, {"restitution"}, "interactions[0]");
  in.restitution = Interaction{}.restitution;
  EXPECT_TRUE(in == Interaction{});
  EXPECT_EQ(scene_.interactions[0].values.static_friction, 0.0);  // docs/scene.md: 0
}

TEST_F(SceneDefaults, ParticleSourcesAndFactoriesAreTheStructs) {
  ASSERT_EQ(scene_.particles.size(), 3u);
  const ParticleSourceSpec none{};
  const ParticleSourceSpec& single = scene_.particles[0];
  test::expect_table_defaults(single_particle_keys(), single, {"material", "radius", "position"},
                              "particles[0]");
  EXPECT_EQ(single.velocity, none.velocity);
  EXPECT_EQ(single.angular_velocity, none.angular_velocity);
  EXPECT_EQ(single.tag, none.tag);
  const ParticleSourceSpec& box = scene_.particles[1];
  test::expect_table_defaults(particle_box_keys(), box, {"material"}, "particles[1]");
  EXPECT_FALSE(box.seed.has_value());  // derived from simulation.seed by the builder
  const ParticleSourceSpec& csv = scene_.particles[2];
  EXPECT_EQ(csv.material, none.material);
  EXPECT_EQ(csv.tag, ParticleSourceSpec::kTagFromFile);

  ASSERT_EQ(scene_.factories.size(), 1u);
  const FactorySpec& f = scene_.factories[0].spec;
  test::expect_table_defaults(factory_keys(), f, {}, "factories[0]");
  const FactorySpec fresh{};
  EXPECT_EQ(f.mass, fresh.mass);
  EXPECT_EQ(f.rate, fresh.rate);
  EXPECT_EQ(f.start_time, fresh.start_time);
  EXPECT_EQ(f.velocity, fresh.velocity);
  EXPECT_EQ(f.tag, fresh.tag);
  EXPECT_EQ(f.name, "factory0");
}

TEST_F(SceneDefaults, MeshesAndMotionsAreTheStructs) {
  ASSERT_EQ(scene_.meshes.size(), 5u);
  const MeshSpec fresh{};
  const MeshSpec& plain = scene_.meshes[0];
  test::expect_table_defaults(mesh_keys(), plain, {"material"}, "meshes[0]");
  EXPECT_EQ(plain.name, "mesh0");
  EXPECT_EQ(plain.rotate_axis, fresh.rotate_axis);
  EXPECT_EQ(plain.rotate_angle, fresh.rotate_angle);
  EXPECT_EQ(plain.rotate_about, fresh.rotate_about);
  EXPECT_EQ(plain.motion.kind, PrescribedMotion::Kind::kFixed);

  const MeshSpec& turned = scene_.meshes[1];
  test::expect_table_defaults(rotate_keys(), turned, {"angle_deg"}, "meshes[1].rotate");
  const PrescribedMotion still{};
  const PrescribedMotion& t = turned.motion;
  test::expect_table_defaults(translation_keys(), t, {"velocity"}, "meshes[1].motion");
  EXPECT_EQ(t.start_time, still.start_time);
  EXPECT_EQ(t.stop_time, still.stop_time);

  const PrescribedMotion& r = scene_.meshes[2].motion;
  test::expect_table_defaults(rotation_keys(), r, {}, "meshes[2].motion");
  EXPECT_EQ(r.pivot, still.pivot);
  EXPECT_EQ(r.velocity, still.velocity);
  EXPECT_EQ(r.kind, PrescribedMotion::Kind::kRotation);

  const PrescribedMotion& w = scene_.meshes[3].motion;
  const RollingWheelSpec wheel{};
  EXPECT_EQ(w.axis, normalized_or_zero(wheel.axle));
  EXPECT_EQ(w.slip, wheel.slip);
  EXPECT_EQ(w.start_time, wheel.start_time);
  EXPECT_EQ(w.stop_time, wheel.stop_time);
  EXPECT_EQ(wheel.start_time, still.start_time);
  EXPECT_EQ(wheel.stop_time, still.stop_time);
}

TEST_F(SceneDefaults, OutputAndMechanismAreTheStructs) {
  OutputSpec out = scene_.output;
  test::expect_table_defaults(output_keys(), out, {}, "output");
  ASSERT_TRUE(out.section);
  out.section.reset();
  EXPECT_TRUE(out == OutputSpec{});

  ASSERT_TRUE(scene_.mechanism);
  test::expect_table_defaults(mechanism_keys(), *scene_.mechanism, {}, "mechanism");
  EXPECT_EQ(scene_.mechanism->coupling_interval, MechanismSpec{}.coupling_interval);
  ASSERT_EQ(scene_.mechanism->drives.size(), 1u);
  EXPECT_EQ(scene_.mechanism->drives[0].start_time, JointDriveSpec{}.start_time);
}

// A scene without output: at all has the struct's output, as one with an empty mapping.
TEST_F(SceneDefaults, NoOutputSectionIsTheStruct) {
  const std::string without = kMinimal.substr(0, kMinimal.find("output:"));
  EXPECT_TRUE(parse_scene(without, (dir_ / "minimal.yaml").string()).output == OutputSpec{});
}

}  // namespace
}  // namespace clod
