// Every count-like input has a bound, checked before anything is allocated: the clod
// executable answers absurd counts at once with a message, instead of hanging or failing with
// std::bad_alloc. Each command runs under `timeout`, so a hang fails the test instead of
// holding the suite. (Exit codes are not pinned here beyond "failed, did not hang".)
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace clod {
namespace {

struct Outcome {
  int code = 0;
  std::string output;
};

class Limits : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("clod_limits_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    std::ofstream(dir_ / "box.yaml") << R"(simulation: {time_step: auto, end_time: 0.01}
materials:
  soil: {density: 2600, shear_modulus: 1.0e6, poisson: 0.36}
interactions:
  - {materials: [soil, soil], restitution: 0.5, static_friction: 0.3}
particles:
  - box: {min: [0, 0, 0], max: [10, 10, 10]}
    count: 100
    material: soil
    radius: 0.001
)";
    // A stepped cone of touching 1 mm spheres, 2 cm high.
    std::ofstream pile(dir_ / "pile.csv");
    pile << "time,id,x,y,z,radius,material\n";
    int id = 0;
    for (int k = 0; k < 10; ++k) {
      const double reach = 0.03 - 0.003 * k;
      for (double x = -reach; x <= reach; x += 0.002) {
        for (double y = -reach; y <= reach; y += 0.002) {
          if (x * x + y * y <= reach * reach) {
            pile << "0," << id++ << "," << x << "," << y << "," << 0.001 + 0.002 * k
                 << ",0.001,soil\n";
          }
        }
      }
    }
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// `clod ARGS` with a 30 s limit; the output is stdout and stderr together.
  Outcome clod(const std::string& args) const {
    const fs::path log = dir_ / "out.log";
    const std::string command = "cd " + dir_.string() + " && timeout 30 " +
                                std::string(CLOD_BINARY) + " " + args + " > " + log.string() +
                                " 2>&1";
    Outcome o;
    o.code = WEXITSTATUS(std::system(command.c_str()));
    std::ifstream in(log);
    std::stringstream s;
    s << in.rdbuf();
    o.output = s.str();
    return o;
  }

  static void refused(const Outcome& o, const std::string& text) {
    EXPECT_NE(o.code, 0) << o.output;
    EXPECT_NE(o.code, 124) << "hung: " << o.output;
    EXPECT_NE(o.output.find(text), std::string::npos) << o.output;
    EXPECT_EQ(o.output.find("bad_alloc"), std::string::npos) << o.output;
  }

  fs::path dir_;
};

TEST_F(Limits, ValidateRefusesABillionParticlesAtOnce) {
  refused(clod("validate box.yaml --set particles.0.count=1000000000"), "of memory");
  refused(clod("validate box.yaml --set particles.0.count=3000000000"), "more than Clod can index");
  refused(clod("run box.yaml --out run --set particles.0.count=1000000000"), "of memory");
  EXPECT_FALSE(fs::exists(dir_ / "run"));
}

TEST_F(Limits, ParticlesFarAwayDoNotHangValidate) {
  // Far outside a periodic box (the wrap took one period at a time: forever), and 1e20 m
  // apart in open space (more grid cells per axis than an int holds).
  const std::string head =
      "simulation: {time_step: 1.0e-7, end_time: 1.0e-5}\n"
      "materials:\n  glass: {density: 2500, shear_modulus: 2.6e10, poisson: 0.25}\n"
      "interactions:\n  - {materials: [glass, glass], restitution: 0.5}\n";
  std::ofstream(dir_ / "periodic.yaml")
      << head
      << "domain: {min: [0, 0, 0], max: [0.02, 0.02, 0.02], periodic: [true, true, false]}\n"
         "particles:\n  - {material: glass, radius: 0.001, position: [1.0e20, 0.01, 0.01]}\n";
  std::ofstream(dir_ / "open.yaml")
      << head
      << "particles:\n  - {material: glass, radius: 0.001, position: [1.0e20, 0.01, 0.01]}\n"
         "  - {material: glass, radius: 0.001, position: [0, 0.01, 0.01]}\n";
  for (const char* scene : {"periodic.yaml", "open.yaml"}) {
    const Outcome o = clod(std::string("validate ") + scene);
    EXPECT_EQ(o.code, 0) << scene << ": " << o.output;
    EXPECT_NE(o.output.find("valid;"), std::string::npos) << o.output;
  }
}

TEST_F(Limits, ThreadCountsAreBounded) {
  refused(clod("run box.yaml --out run --threads 2000000000"), "--threads");
  EXPECT_FALSE(fs::exists(dir_ / "run"));
}

TEST_F(Limits, ReposeDirectionsAndBinWidthAreBounded) {
  refused(clod("repose pile.csv --directions 2000000000"), "at most 3600");
  refused(clod("repose pile.csv --bin-width 1e-12"), "at least a hundredth");
}

TEST_F(Limits, ShapeDivisionsAreBounded) {
  refused(clod("shape cylinder --out c.stl --segments 2000000000"), "triangles");
  refused(clod("shape funnel --out f.stl --rings 2000000000"), "triangles");
  refused(clod("shape punch-bionic --out b.stl --stations 2000000000"), "triangles");
  refused(clod("shape plate --out p.stl --divisions 100000 100000"), "triangles");
  EXPECT_FALSE(fs::exists(dir_ / "c.stl"));
}

TEST_F(Limits, SceneShapeDivisionsAreBounded) {
  std::ofstream(dir_ / "funnel.yaml")
      << "simulation: {time_step: 1.0e-5, end_time: 0.01}\n"
         "materials:\n  soil: {density: 2600, shear_modulus: 1.0e6, poisson: 0.36}\n"
         "interactions:\n  - {materials: [soil, soil], restitution: 0.5}\n"
         "meshes:\n  - {shape: {kind: funnel, segments: 64, rings: 200000000}, material: soil}\n"
         "particles:\n  - {material: soil, radius: 0.001, position: [0, 0, 0.5]}\n";
  refused(clod("validate funnel.yaml"), "triangles");
  refused(clod("validate funnel.yaml --set meshes.0.shape.rings=1e12"), "whole number");
}

TEST_F(Limits, DesignCountsAreBounded) {
  refused(clod("doe design ccd --factors 4 --center 2000000000 --out d.csv"),
          "centre points must be 0 to 1000");
  refused(clod("doe design pb --factors 4 --center 2000000000 --out d.csv"),
          "centre points must be 0 to 1000");
  refused(clod("doe design factorial --factors 99999999999 --out d.csv"), "at most 100");
}

}  // namespace
}  // namespace clod
