// The experiment's devices: the default three in their default readings, entries with a kind
// and parameters, the seeder's envelope followed unless an entry gives its own, an STL punch
// placed by its bounding box, errors that name the file, line and key (a missing or open STL
// among them), the pass scene each kind of device writes (and that it loads), and the bed
// scene resized to the experiment's bin.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "geometry/shapes.hpp"
#include "geometry/stl.hpp"
#include "holeform/bed_scene.hpp"
#include "holeform/duckbill.hpp"
#include "holeform/experiment.hpp"
#include "holeform/pass_scene.hpp"
#include "io/mesh_builder.hpp"
#include "io/scene_error.hpp"
#include "io/scene_spec.hpp"

namespace fs = std::filesystem;

namespace clod {
namespace {

const std::string kBed = std::string(CLOD_SOURCE_DIR) + "/tests/mbd/data/tiny_bed.yaml";

class Folder {
 public:
  Folder() {
    std::random_device entropy;
    path_ = fs::temp_directory_path() / ("clod-devices-" + std::to_string(entropy()));
    fs::create_directories(path_);
  }
  ~Folder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string experiment(const std::string& body) const {
    const fs::path p = path_ / "experiment.yaml";
    std::ofstream(p) << "bed: " << kBed << "\n" << body;
    return p.string();
  }
  fs::path path() const { return path_; }

 private:
  fs::path path_;
};

std::string error_of(const std::string& file, const std::vector<std::string>& sets = {}) {
  try {
    load_holeform_experiment(file, sets);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

void expect_envelope(const HoleformDevice& d, double l, double w, double t) {
  const Aabb box = bounding_box(d.mesh);
  EXPECT_NEAR(box.size().z, l, 1e-15) << d.name;
  EXPECT_NEAR(box.size().x, w, 1e-15) << d.name;
  EXPECT_NEAR(box.size().y, t, 1e-15) << d.name;
  EXPECT_NEAR(box.max.z, 0.0, 1e-15) << d.name;
}

TEST(HoleformDevices, DefaultsAreTheStudysThreeInTheirDefaultReadings) {
  Folder f;
  const HoleformExperiment x = load_holeform_experiment(f.experiment(""));
  ASSERT_EQ(x.devices.size(), 3u);
  const char* names[] = {"square", "cone", "bionic"};
  for (int k = 0; k < 3; ++k) {
    const HoleformDevice& d = x.devices[static_cast<std::size_t>(k)];
    EXPECT_EQ(d.name, names[k]);
    EXPECT_EQ(d.study, names[k]);
    ASSERT_TRUE(d.punch);
    expect_envelope(d, 0.074, 0.0363, 0.030);
  }
  EXPECT_EQ(x.devices[2].punch->bionic.mapping, BionicMapping::equal);
  EXPECT_EQ(x.devices[0].punch->square.tip_length, SquarePunchParams{}.tip_length);
  EXPECT_FALSE(x.bin.resizes());
}

TEST(HoleformDevices, EntriesWithAKindAndParameters) {
  Folder f;
  const std::string file = f.experiment(
      "devices:\n"
      "  - square\n"
      "  - {name: bionic-stretched, kind: bionic, mapping: stretched}\n"
      "  - {name: cone-tipped, kind: cone, tip_width: 0, tip_length: 0.03}\n"
      "  - {name: bionic, tip_width: 0.004}\n"
      "seeder: {punch_length: 0.06}\n");
  const HoleformExperiment x = load_holeform_experiment(file);
  ASSERT_EQ(x.devices.size(), 4u);
  EXPECT_EQ(x.devices[1].punch->kind, PunchKind::bionic);
  EXPECT_EQ(x.devices[1].punch->bionic.mapping, BionicMapping::stretched);
  EXPECT_EQ(x.devices[1].study, "bionic");
  EXPECT_EQ(x.devices[2].punch->cone.tip_width, 0.0);
  EXPECT_EQ(x.devices[2].punch->cone.tip_length, 0.03);
  EXPECT_EQ(x.devices[3].punch->bionic.tip_width, 0.004);
  for (const HoleformDevice& d : x.devices) expect_envelope(d, 0.06, 0.0363, 0.030);
  // --set reaches an entry's parameter, or replaces an entry.
  const HoleformExperiment y = load_holeform_experiment(
      file, {"devices.1.mapping=equal", "devices.0={name: square, tip_length: 0}"});
  EXPECT_EQ(y.devices[1].punch->bionic.mapping, BionicMapping::equal);
  EXPECT_EQ(y.devices[0].punch->square.tip_length, 0.0);
  EXPECT_EQ(find_device(y, "cone-tipped", "here").name, "cone-tipped");
  try {
    find_device(y, "wedge", "--device");
    ADD_FAILURE();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("has: square bionic-stretched cone-tipped bionic"),
              std::string::npos)
        << e.what();
  }
}

TEST(HoleformDevices, StlPunchIsPlacedByItsBoundingBox) {
  Folder f;
  // A square punch in millimetres, off the axis and with its root at z = 100 mm.
  TriangleMesh m = make_square_punch();
  transform(m, {}, {0.01, -0.02, 0.1});
  write_stl(m, (f.path() / "mine.stl").string(), {StlFormat::ascii, 1000.0, "mine"});
  const HoleformExperiment x = load_holeform_experiment(
      f.experiment("devices: [{name: mine, stl: mine.stl, scale: 0.001, study: square}, cone]\n"));
  const HoleformDevice& d = x.devices.at(0);
  EXPECT_FALSE(d.punch);
  EXPECT_EQ(d.study, "square");
  EXPECT_EQ(d.stl, (f.path() / "mine.stl").lexically_normal().string());
  expect_envelope(d, 0.074, 0.0363, 0.030);
  EXPECT_NEAR(bounding_box(d.mesh).center().x, 0.0, 1e-12);
  EXPECT_NEAR(bounding_box(d.mesh).center().y, 0.0, 1e-12);
  EXPECT_NEAR(signed_volume(d.mesh), signed_volume(m), 1e-12);
  const SeederParams s = seeder_for_device(x.seeder, d);
  EXPECT_NEAR(s.punch_length, 0.074, 1e-12);
  EXPECT_NEAR(s.punch_width, 0.0363, 1e-12);
  EXPECT_NEAR(s.punch_thickness, 0.030, 1e-12);
}

TEST(HoleformDevices, ErrorsNameTheFileLineAndKey) {
  Folder f;
  std::string e = error_of(f.experiment("devices:\n  - {name: mine, stl: nothing.stl}\n"));
  EXPECT_NE(e.find("experiment.yaml:3: devices[0].stl:"), std::string::npos) << e;
  EXPECT_NE(e.find("STL file not found"), std::string::npos) << e;
  // An open mesh (a box's five faces) is no punch.
  write_stl(make_open_box({0.03, 0.03, 0.07, 0.0}), (f.path() / "open.stl").string());
  e = error_of(f.experiment("devices:\n  - {name: open, stl: open.stl}\n"));
  EXPECT_NE(e.find("devices[0].stl:"), std::string::npos) << e;
  EXPECT_NE(e.find("closed, outward-oriented solid"), std::string::npos) << e;
  std::ofstream(f.path() / "junk.stl")
      << "solid x\n facet normal 0 0 1\n outer loop\n vertex 1 2\n";
  e = error_of(f.experiment("devices:\n  - {name: junk, stl: junk.stl}\n"));
  EXPECT_NE(e.find("devices[0].stl:"), std::string::npos) << e;
  EXPECT_NE(e.find("junk.stl:"), std::string::npos) << e;
  e = error_of(f.experiment("devices:\n  - {name: mine, stl: x.stl, mapping: equal}\n"));
  EXPECT_NE(e.find("devices[0].mapping: an STL device takes only"), std::string::npos) << e;
  e = error_of(f.experiment("devices: [wedge]\n"));
  EXPECT_NE(e.find("devices[0]: unknown device 'wedge'"), std::string::npos) << e;
  e = error_of(f.experiment("devices: [{name: w, kind: wedge}]\n"));
  EXPECT_NE(e.find("devices[0].kind: 'wedge' is not a device kind"), std::string::npos) << e;
  e = error_of(f.experiment("devices: [{name: s, kind: square, mapping: equal}]\n"));
  EXPECT_NE(e.find("devices[0].mapping: not a parameter of the square punch"), std::string::npos)
      << e;
  e = error_of(f.experiment("devices: [{name: b, kind: bionic, maping: equal}]\n"));
  EXPECT_NE(e.find("did you mean 'mapping'"), std::string::npos) << e;
  e = error_of(f.experiment("devices: [{name: b, kind: bionic, mapping: wavy}]\n"));
  EXPECT_NE(e.find("devices[0].mapping: unknown mapping 'wavy'; use equal or stretched"),
            std::string::npos)
      << e;
  e = error_of(f.experiment("devices: [{name: c, kind: cone, tip_width: 0.05}]\n"));
  EXPECT_NE(e.find("cone_punch.tip_width"), std::string::npos) << e;
  e = error_of(f.experiment("devices: [square, {name: square, tip_length: 0}]\n"));
  EXPECT_NE(e.find("device name 'square' given twice"), std::string::npos) << e;
  e = error_of(f.experiment("devices: [{name: a/b, kind: cone}]\n"));
  EXPECT_NE(e.find("devices[0].name: 'a/b' is not usable as a folder name"), std::string::npos)
      << e;
  e = error_of(f.experiment("devices: [{name: short, kind: cone, length: 0.03}]\n"));
  EXPECT_NE(e.find("not longer than seeder.insertion_depth"), std::string::npos) << e;
  e = error_of(f.experiment("devices: []\n"));
  EXPECT_NE(e.find("list at least one device"), std::string::npos) << e;
}

std::string pass_scene(const HoleformExperiment& x, const HoleformDevice& d) {
  const BedInfo bed = describe_bed(x.bed_scene, "bed.csv");
  const SeederParams s = seeder_for_device(x.seeder, d);
  const SeederLayout layout = layout_seeder(s, 0.025, {0.05, 0.025, 0.025});
  return pass_scene_yaml(x, bed, d, s, layout, "seeder.xml");
}

// The pass scene's punch entry, built as `clod run` would from the pass folder, in the punch
// frame (unplaced) to compare with the device's mesh.
TriangleMesh punch_of_pass(const std::string& scene, const fs::path& folder) {
  YAML::Node root = YAML::Load(R"(simulation: {time_step: 1.0e-7, end_time: 1.0e-6}
materials:
  steel: {density: 7800, shear_modulus: 7.0e10, poisson: 0.3}
interactions:
  - {materials: [steel, steel], restitution: 0.5, static_friction: 0.3, rolling_friction: 0.0, surface_energy: 0.0}
particles:
  - {material: steel, radius: 0.001, position: [0.5, 0.5, 0.5]}
)");
  YAML::Node punch = YAML::Load(scene)["meshes"][0];
  punch["material"] = "steel";
  root["meshes"].push_back(punch);
  YAML::Emitter e;
  e << root;
  const SceneSpec spec = parse_scene(e.c_str(), (folder / "pass.yaml").string());
  MeshSpec m = spec.meshes.at(0);
  m.rotate_angle = 0.0;
  m.translate = {};
  return build_mesh(m);
}

TEST(HoleformDevices, PassScenesRecordTheReadingOrTheStl) {
  Folder f;
  TriangleMesh m = make_cone_punch();
  write_stl(m, (f.path() / "mine.stl").string(), {StlFormat::ascii, 1.0, "mine"});
  const HoleformExperiment x = load_holeform_experiment(f.experiment(
      "devices: [bionic, {name: old, kind: bionic, mapping: stretched}, {name: mine, stl: "
      "mine.stl}]\n"));
  const std::string equal = pass_scene(x, x.devices[0]);
  EXPECT_NE(equal.find("kind: punch-bionic"), std::string::npos) << equal;
  EXPECT_NE(equal.find("mapping: equal"), std::string::npos) << equal;
  EXPECT_NE(equal.find("stations: 64"), std::string::npos) << equal;
  const std::string stretched = pass_scene(x, x.devices[1]);
  EXPECT_NE(stretched.find("mapping: stretched"), std::string::npos) << stretched;
  EXPECT_EQ(signed_volume(punch_of_pass(stretched, f.path())), signed_volume(x.devices[1].mesh));
  const std::string stl = pass_scene(x, x.devices[2]);
  EXPECT_NE(stl.find(std::string("stl: ") + kPassPunchStl), std::string::npos) << stl;
  EXPECT_EQ(stl.find("punch-"), std::string::npos) << stl;
  // clod holeform writes the device's mesh beside pass.yaml; the pass scene reads it back.
  write_stl(x.devices[2].mesh, (f.path() / kPassPunchStl).string(), {StlFormat::ascii, 1.0, "p"});
  EXPECT_EQ(signed_volume(punch_of_pass(stl, f.path())), signed_volume(x.devices[2].mesh));
}

TEST(HoleformDevices, ADuckbillPassReadsBothHalvesAndTheJawIsHingedOnTheCut) {
  Folder f;
  const HoleformExperiment x = load_holeform_experiment(
      f.experiment("devices: [square]\nseeder: {jaw: {model: half, pretension: 0.003}}\n"));
  ASSERT_EQ(x.seeder.jaw.model, JawModel::half);
  const std::string scene = pass_scene(x, x.devices[0]);
  const YAML::Node meshes = YAML::Load(scene)["meshes"];
  EXPECT_EQ(meshes[0]["stl"].as<std::string>(), kPassFixedHalfStl) << scene;
  EXPECT_EQ(meshes[1]["stl"].as<std::string>(), kPassJawHalfStl) << scene;
  // The two halves, written as clod holeform writes them and read back as the pass reads them,
  // make up the punch: the fixed one in the punch frame, the jaw from its hinge (the root
  // centre, on the axis) with the same placement as the punch.
  const SeederParams s = seeder_for_device(x.seeder, x.devices[0]);
  const DuckbillHalves d = split_duckbill(x.devices[0].mesh, s);
  write_stl(d.fixed, (f.path() / kPassFixedHalfStl).string(), {StlFormat::ascii, 1.0, "f"});
  const TriangleMesh fixed = punch_of_pass(scene, f.path());
  EXPECT_NEAR(signed_volume(fixed), signed_volume(d.fixed), 1e-12);
  EXPECT_NEAR(bounding_box(fixed).max.x, 0.0, 1e-12);
  EXPECT_EQ(meshes[0]["rotate"]["angle_deg"].as<double>(),
            meshes[1]["rotate"]["angle_deg"].as<double>());
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(meshes[0]["translate"][k].as<double>(), meshes[1]["translate"][k].as<double>());
  }
  // A cut outside the punch is refused when the experiment is read, naming the key.
  const std::string e = error_of(f.experiment("seeder: {jaw: {model: half, split: 0.05}}\n"));
  EXPECT_NE(e.find("seeder.jaw.split"), std::string::npos) << e;
  // A hinge lower on the cut: the jaw's STL is placed that far down the punch.
  const HoleformExperiment lower = load_holeform_experiment(
      f.experiment("devices: [square]\nseeder: {jaw: {model: half, hinge_depth: 0.03}}\n"));
  const YAML::Node placed = YAML::Load(pass_scene(lower, lower.devices[0]))["meshes"];
  double moved2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double step =
        placed[1]["translate"][k].as<double>() - placed[0]["translate"][k].as<double>();
    moved2 += step * step;
  }
  EXPECT_NEAR(std::sqrt(moved2), 0.03, 1e-9);
  // The plate jaw hangs from the root: a hinge depth for it is refused, naming the key, and so
  // is a hinge below the punch's tip.
  const std::string plate = error_of(f.experiment("seeder: {jaw: {hinge_depth: 0.02}}\n"));
  EXPECT_NE(plate.find("hinge_depth"), std::string::npos) << plate;
  EXPECT_NE(plate.find("jaw.model: half"), std::string::npos) << plate;
  const std::string deep =
      error_of(f.experiment("seeder: {jaw: {model: half, hinge_depth: 0.2}}\n"));
  EXPECT_NE(deep.find("seeder.jaw.hinge_depth"), std::string::npos) << deep;
}

TEST(HoleformDevices, BinResizesTheBedScene) {
  Folder f;
  const HoleformExperiment x = load_holeform_experiment(
      f.experiment("bin: {length: 0.2, width: 0.1, depth: 0.05, scene_depth: 0.025}\n"));
  ASSERT_TRUE(x.bin.resizes());
  const YAML::Node bed = YAML::Load(resized_bed_scene(x.bed_scene, x.bin, x.file));
  const YAML::Node box = bed["walls"][0];
  EXPECT_DOUBLE_EQ(box["max"][0].as<double>(), 0.2);
  EXPECT_DOUBLE_EQ(box["max"][1].as<double>(), 0.1);
  EXPECT_DOUBLE_EQ(box["max"][2].as<double>(), 0.16);          // 80 mm high for 25 mm, twice for 50
  EXPECT_EQ(bed["factories"][0]["count"].as<int>(), 430 * 8);  // 2 x 2 x 2 the volume
  EXPECT_DOUBLE_EQ(bed["factories"][1]["region"]["box"]["min"][2].as<double>(), 0.024);
  EXPECT_DOUBLE_EQ(bed["factories"][2]["region"]["box"]["max"][0].as<double>(), 0.2);
  // Only the length: the rest as the bed scene has it.
  HoleformBin longer;
  longer.length = 0.15;
  const YAML::Node b2 = YAML::Load(resized_bed_scene(x.bed_scene, longer, x.file));
  EXPECT_DOUBLE_EQ(b2["walls"][0]["max"][1].as<double>(), 0.05);
  EXPECT_DOUBLE_EQ(b2["walls"][0]["max"][2].as<double>(), 0.08);
  EXPECT_EQ(b2["factories"][0]["count"].as<int>(), 645);
  // What it cannot stretch is refused, naming the experiment and the bed scene.
  const fs::path meshed = f.path() / "meshed_bed.yaml";
  std::ofstream(meshed) << "walls: [{type: box, min: [0, 0, 0], max: [1, 1, 1], material: s}]\n"
                        << "meshes: [{name: m, stl: m.stl, material: s}]\n";
  try {
    resized_bed_scene(meshed.string(), longer, "exp.yaml");
    ADD_FAILURE();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("exp.yaml: bin: cannot resize the bed scene"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("meshes"), std::string::npos) << e.what();
  }
  EXPECT_NE(error_of(f.experiment("bin: {length: 0.2, heigth: 0.1}\n")).find("bin.heigth"),
            std::string::npos);
  // --set makes the key where the file has none.
  const HoleformExperiment y = load_holeform_experiment(f.experiment(""), {"bin.width=0.15"});
  EXPECT_EQ(y.bin.width, 0.15);
  EXPECT_FALSE(y.bin.length);
}

}  // namespace
}  // namespace clod

namespace clod {
namespace {

TEST(HoleformDevices, WholePunchSoilContactAndASharedSpan) {
  const SeederParams p;
  SeederLayout l = layout_seeder(p, 0.05, {0.12, 0.04, 0.05});
  // The axis point at the tip alone gives the layout's own times.
  const SoilContact axis = punch_soil_contact(p, l, {{0, 0, -p.punch_length}});
  EXPECT_NEAR(axis.enter, l.enter_time, 1e-12);
  EXPECT_NEAR(axis.exit, l.exit_time, 1e-12);
  // A corner towards -x (the equal bionic's claw tip) leads the axis into the soil, one towards
  // +x trails it out; the punch's whole mesh spans both.
  const double w = 0.5 * p.punch_width;
  const SoilContact back = punch_soil_contact(p, l, {{-w, 0, -p.punch_length}});
  const SoilContact front = punch_soil_contact(p, l, {{w, 0, -p.punch_length}});
  EXPECT_LT(back.enter, l.enter_time - 1e-3);
  EXPECT_GT(front.exit, l.exit_time + 1e-3);
  EXPECT_NEAR(punch_point(p, l, 0, back.enter, {-w, 0, -p.punch_length}).z, 0.05, 1e-9);
  const SoilContact square = punch_soil_contact(p, l, make_square_punch().vertices);
  // The square's apex is the axis point, its corners 6 mm higher: between the two.
  EXPECT_LE(square.enter, l.enter_time + 1e-12);
  EXPECT_GT(square.enter, back.enter);
  // A new span moves the start, not the motion: every point is where it was at a given time.
  const Vec3 before = punch_tip(p, l, 0, 0.42);
  const double start = l.start_time - 0.02;
  set_span(p, l, start, l.end_time + 0.01);
  EXPECT_EQ(l.start_time, start);
  EXPECT_NEAR(norm(punch_tip(p, l, 0, 0.42) - before), 0.0, 1e-15);
  EXPECT_NEAR(norm(punch_tip(p, l, 0, start) - punch_point(p, l, 0, start, {0, 0, -0.074})), 0.0,
              1e-15);
}

}  // namespace
}  // namespace clod
