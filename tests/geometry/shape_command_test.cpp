// `clod shape`: writes the STL, prints its measures, refuses what does not apply.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "app/cmd_shape.hpp"
#include "app/exit_status.hpp"
#include "geometry/shapes.hpp"
#include "geometry/stl.hpp"
#include "temp_folder.hpp"

namespace clod {
namespace {

struct Result {
  int code = 0;
  std::string out, err;
};

Result run(std::vector<std::string> args) {
  CLI::App app{"clod"};
  app.require_subcommand(1);
  register_shape_command(app);
  args.insert(args.begin(), "clod");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  Result r;
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  r.code = run_command_line(app, static_cast<int>(argv.size()), argv.data());
  r.out = testing::internal::GetCapturedStdout();
  r.err = testing::internal::GetCapturedStderr();
  return r;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ShapeCommand, WritesTheBionicPunchWithItsMeasures) {
  test::TempFolder dir;
  const std::string path = dir.file("bionic.stl");
  const Result r = run({"shape", "punch-bionic", "--out", path});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "punch-bionic: ")) << r.out;
  EXPECT_TRUE(contains(r.out, "triangles")) << r.out;
  EXPECT_TRUE(contains(r.out, "closed and consistently oriented")) << r.out;
  EXPECT_TRUE(contains(r.out, "size: 0.0363 x 0.03 x 0.074 m")) << r.out;
  EXPECT_TRUE(contains(r.out, "volume: ")) << r.out;
  const TriangleMesh m = read_stl(path);
  EXPECT_TRUE(check_closed_and_oriented(m).ok);
  EXPECT_NEAR(bounding_box(m).size().z, 0.074, 1e-8);
}

TEST(ShapeCommand, ParametersScaleAndAscii) {
  test::TempFolder dir;
  const std::string path = dir.file("cyl.stl");
  const Result r = run({"shape", "cylinder", "--radius", "0.02", "--height", "0.05", "--segments",
                        "16", "--scale", "1000", "--ascii", "--out", path});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "64 triangles")) << r.out;
  EXPECT_TRUE(contains(r.out, "ASCII STL, coordinates x 1000")) << r.out;
  StlInfo info;
  const TriangleMesh mm = read_stl(path, {}, &info);
  EXPECT_FALSE(info.binary);
  EXPECT_NEAR(bounding_box(mm).size().x, 40.0, 1e-12);  // millimetres in the file
  const TriangleMesh m = read_stl(path, {0.001, 0.0});
  EXPECT_NEAR(bounding_box(m).size().z, 0.05, 1e-15);
}

TEST(ShapeCommand, OpenSurfacesAreSaidToBeOpen) {
  test::TempFolder dir;
  const Result r = run({"shape", "funnel", "--out", dir.file("f.stl")});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "open surface")) << r.out;
  EXPECT_TRUE(contains(r.out, "volume: none")) << r.out;
  const Result b = run({"shape", "box", "--wall-thickness", "0", "--out", dir.file("b.stl")});
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_TRUE(contains(b.out, "10 triangles")) << b.out;
  EXPECT_TRUE(contains(b.out, "open surface")) << b.out;
}

TEST(ShapeCommand, MountsOnAWheel) {
  test::TempFolder dir;
  const std::string path = dir.file("cone.stl");
  // A pointed cone (--tip-width 0), so that it has an apex to find.
  const Result r = run({"shape", "punch-cone", "--tip-width", "0", "--wheel-radius", "0.15",
                        "--inclination-deg", "80", "--ascii", "--out", path});
  ASSERT_EQ(r.code, 0) << r.err;
  const TriangleMesh m = read_stl(path);
  // The apex is 74 mm from the rim point (0, 0, −0.15), 10° off the radial direction.
  double lowest = 0;
  Vec3 apex;
  for (const Vec3& v : m.vertices)
    if (v.z < lowest) lowest = v.z, apex = v;
  const Vec3 d = apex - Vec3{0, 0, -0.15};
  EXPECT_NEAR(norm(d), 0.074, 1e-12);
  EXPECT_NEAR(std::atan2(-d.x, -d.z) * 180 / 3.14159265358979323846, 10.0, 1e-9);
}

TEST(ShapeCommand, PunchReadingsAndTheImmersedPart) {
  test::TempFolder dir;
  const std::string path = dir.file("b.stl");
  Result r = run({"shape", "punch-bionic", "--mapping", "stretched", "--immersion", "0.03,0.04",
                  "--ascii", "--out", path});
  ASSERT_EQ(r.code, 0) << r.err;
  BionicPunchParams stretched;
  stretched.mapping = BionicMapping::stretched;
  const TriangleMesh b = read_stl(path);
  EXPECT_NEAR(signed_volume(b), signed_volume(make_bionic_punch(stretched)), 1e-15);
  EXPECT_TRUE(contains(r.out, "volume_m3")) << r.out;
  EXPECT_TRUE(contains(r.out, "frontal_m2")) << r.out;
  EXPECT_TRUE(contains(r.out, "      0.03 ")) << r.out;
  EXPECT_TRUE(contains(r.out, "      0.04 ")) << r.out;

  r = run({"shape", "punch-bionic", "--mapping", "curly", "--out", dir.file("c.stl")});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "use equal or stretched")) << r.err;
  r = run({"shape", "punch-square", "--mapping", "equal", "--out", dir.file("c.stl")});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "--mapping does not apply to punch-square")) << r.err;
  r = run({"shape", "punch-square", "--immersion", "0.03,-1", "--out", dir.file("c.stl")});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "--immersion")) << r.err;
  r = run({"shape", "cylinder", "--immersion", "0.03", "--out", dir.file("c.stl")});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "--immersion does not apply to cylinder")) << r.err;
  ASSERT_EQ(run({"shape", "punch-cone", "--tip-width", "0.02", "--tip-length", "0.05", "--ascii",
                 "--out", dir.file("cone.stl")})
                .code,
            0);
  ConePunchParams cone;
  cone.tip_width = 0.02;
  cone.tip_length = 0.05;
  EXPECT_NEAR(signed_volume(read_stl(dir.file("cone.stl"))), signed_volume(make_cone_punch(cone)),
              1e-15);
}

TEST(ShapeCommand, RefusesWhatDoesNotApply) {
  test::TempFolder dir;
  const std::string path = dir.file("p.stl");
  Result r = run({"shape", "punch-square", "--radius", "0.1", "--out", path});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "--radius does not apply to punch-square")) << r.err;
  EXPECT_TRUE(contains(r.err, "--tip-length")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path));

  r = run({"shape", "punch-bionic", "--inclination-deg", "80", "--out", path});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "--wheel-radius")) << r.err;

  r = run({"shape", "cylinder", "--segments", "10", "--out", path});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "cylinder.segments = 10")) << r.err;

  // A count beyond any use is refused by name, not with std::bad_alloc or hours of work.
  r = run({"shape", "cylinder", "--segments", "2000000000", "--out", path});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "clod shape: error: cylinder: these divisions give 8e+09 triangles"))
      << r.err;
  r = run({"shape", "funnel", "--rings", "2000000000", "--out", path});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "funnel: these divisions give")) << r.err;
  r = run({"shape", "plate", "--divisions", "100000", "--out", path});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "plate: these divisions give")) << r.err;
  EXPECT_FALSE(contains(r.err, "bad_alloc")) << r.err;

  r = run({"shape", "sphere", "--out", path});
  EXPECT_EQ(r.code, 2);  // CLI11's own check, a usage error

  ASSERT_EQ(run({"shape", "plate", "--out", path}).code, 0);
  r = run({"shape", "plate", "--out", path});
  EXPECT_EQ(r.code, 3);  // refused, to keep the existing file
  EXPECT_TRUE(contains(r.err, "already exists; pass --overwrite")) << r.err;
  EXPECT_EQ(run({"shape", "plate", "--divisions", "4", "--overwrite", "--out", path}).code, 0);
  EXPECT_EQ(read_stl(path).triangles.size(), 4u * (16 + 8));
}

}  // namespace
}  // namespace clod
