// STL reading and writing: exact round trips, units, format detection, and clear errors.
#include "geometry/stl.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "geometry/shapes.hpp"
#include "temp_folder.hpp"
#include "test_meshes.hpp"

namespace clod {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The message of the StlError that `body` throws ("" if none).
template <class Body>
std::string stl_error(Body body) {
  try {
    body();
  } catch (const StlError& e) {
    return e.what();
  }
  return "";
}

// Same triangles with the same corners in the same order, and the same vertex count.
void expect_same_mesh(const TriangleMesh& a, const TriangleMesh& b) {
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  EXPECT_EQ(a.vertices.size(), b.vertices.size());
  for (std::size_t t = 0; t < a.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      ASSERT_EQ(a.vertices[a.triangles[t][k]], b.vertices[b.triangles[t][k]])
          << "triangle " << t << " corner " << k;
}

// Vertices in first-appearance order (what reading an STL gives), so the meshes compare equal
// index for index.
TriangleMesh in_file_order(const TriangleMesh& m) {
  TriangleMesh s = test::soup(m);
  weld_vertices(s, 0.0);
  return s;
}

// Through a volatile: GCC 12.2 at -O2 miscompiles p = {float(p.x), float(p.y), ...} (its SLP
// vectorizer drops the x and y conversions; -fno-tree-slp-vectorize avoids it).
double to_float(double x) {
  volatile float f = static_cast<float>(x);
  return f;
}

TriangleMesh rounded_to_float(TriangleMesh m) {
  for (Vec3& p : m.vertices) p = {to_float(p.x), to_float(p.y), to_float(p.z)};
  return m;
}

TEST(Stl, BinaryRoundTripIsExact) {
  test::TempFolder dir;
  // Float-representable coordinates survive binary STL's float32 exactly.
  const TriangleMesh m = in_file_order(rounded_to_float(make_bionic_punch()));
  const std::string path = dir.file("bionic.stl");
  write_stl(m, path);
  StlInfo info;
  const TriangleMesh r = read_stl(path, {}, &info);
  EXPECT_TRUE(info.binary);
  EXPECT_EQ(info.facets, m.triangles.size());
  EXPECT_EQ(info.flipped_normals, 0u);
  expect_same_mesh(m, r);
  EXPECT_EQ(r.vertices, m.vertices);
  EXPECT_EQ(r.triangles, m.triangles);
  EXPECT_TRUE(check_closed_and_oriented(r).ok);
  EXPECT_EQ(std::filesystem::file_size(path), 84 + 50 * m.triangles.size());
}

TEST(Stl, BinaryRoundsToFloat32) {
  TriangleMesh m = test::tetrahedron();
  scale(m, 0.1);  // 0.1 is not a float
  const TriangleMesh r = parse_stl(format_stl(m), "memory");
  EXPECT_EQ(bounding_box(r).max.x, static_cast<double>(0.1f));
  EXPECT_NE(bounding_box(r).max.x, 0.1);
}

TEST(Stl, AsciiRoundTripIsExactForAnyDouble) {
  test::TempFolder dir;
  TriangleMesh m = make_bionic_punch();
  rotate(m, {0.3, 1, 0.2}, 0.77);  // arbitrary doubles
  translate(m, {1.0 / 3.0, -2.0 / 7.0, 1e-3});
  m = in_file_order(m);
  const std::string path = dir.file("bionic_ascii.stl");
  write_stl(m, path, {StlFormat::ascii, 1.0, "bionic"});
  StlInfo info;
  const TriangleMesh r = read_stl(path, {}, &info);
  EXPECT_FALSE(info.binary);
  EXPECT_EQ(info.solid_name, "bionic");
  EXPECT_EQ(r.vertices, m.vertices);
  EXPECT_EQ(r.triangles, m.triangles);
}

TEST(Stl, ScaleOnImportAndExport) {
  // A part drawn in millimetres, as CAD exports it.
  const std::string mm =
      "solid part\n"
      "facet normal 0 0 -1\n outer loop\n  vertex 0 0 0\n  vertex 0 36.3 0\n  vertex 74 0 0\n"
      " endloop\nendfacet\n"
      "facet normal 0 -1 0\n outer loop\n  vertex 0 0 0\n  vertex 74 0 0\n  vertex 0 0 30\n"
      " endloop\nendfacet\n"
      "facet normal -1 0 0\n outer loop\n  vertex 0 0 0\n  vertex 0 0 30\n  vertex 0 36.3 0\n"
      " endloop\nendfacet\n"
      "facet normal 1 1 1\n outer loop\n  vertex 74 0 0\n  vertex 0 36.3 0\n  vertex 0 0 30\n"
      " endloop\nendfacet\n"
      "endsolid part\n";
  const TriangleMesh r = parse_stl(mm, "part.stl", {0.001, 0.0});
  const Vec3 size = bounding_box(r).size();
  EXPECT_DOUBLE_EQ(size.x, 0.074);
  EXPECT_DOUBLE_EQ(size.y, 0.0363);
  EXPECT_DOUBLE_EQ(size.z, 0.030);
  EXPECT_EQ(r.vertices.size(), 4u);
  EXPECT_TRUE(check_closed_and_oriented(r).ok) << check_closed_and_oriented(r).message;
  EXPECT_NEAR(signed_volume(r), 0.074 * 0.0363 * 0.030 / 6.0, 1e-18);

  // Export in millimetres and import back in metres.
  const TriangleMesh m = make_cone_punch();
  StlWriteOptions to_mm;
  to_mm.format = StlFormat::ascii;
  to_mm.scale = 1000.0;
  const TriangleMesh back = parse_stl(format_stl(m, to_mm), "cone_mm.stl", {0.001, 0.0});
  const Vec3 s = bounding_box(back).size();
  EXPECT_NEAR(s.x, 0.0363, 1e-15);
  EXPECT_NEAR(s.z, 0.074, 1e-15);
  EXPECT_NEAR(signed_volume(back), signed_volume(m), 1e-15);

  EXPECT_TRUE(contains(stl_error([&] { parse_stl(mm, "part.stl", {0.0, 0.0}); }), "scale"));
  EXPECT_TRUE(contains(stl_error([&] { parse_stl(mm, "part.stl", {-1.0, 0.0}); }), "0.001"));
}

TEST(Stl, BinaryHeaderBeginningWithSolidIsStillBinary) {
  std::string bytes = format_stl(test::cube());
  bytes.replace(0, 6, "solid ");  // as some CAD exporters write it
  StlInfo info;
  const TriangleMesh r = parse_stl(bytes, "solidworks.stl", {}, &info);
  EXPECT_TRUE(info.binary);
  EXPECT_EQ(r.triangles.size(), 12u);
  EXPECT_EQ(r.vertices.size(), 8u);
}

TEST(Stl, AsciiVariantsAreAccepted) {
  // Upper case keywords, '+' signs, exponents, several solids, no name.
  const std::string text =
      "SOLID\n"
      "FACET NORMAL 0 0 0\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX +1e0 0 0\nVERTEX 0 1.0E+0 0\n"
      "ENDLOOP\nENDFACET\nENDSOLID\n"
      "solid second\n"
      "  facet normal 0 0 1\n outer loop\n vertex 0 0 1\n vertex 1 0 1\n vertex 0 1 1\n"
      "  endloop\n  endfacet\nendsolid second\n";
  StlInfo info;
  const TriangleMesh r = parse_stl(text, "variants.stl", {}, &info);
  EXPECT_EQ(r.triangles.size(), 2u);
  EXPECT_EQ(info.solid_name, "");
  EXPECT_EQ(r.vertices[1], (Vec3{1, 0, 0}));
}

TEST(Stl, FlippedFacetNormalsAreCounted) {
  std::string text =
      "solid t\nfacet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
      "endloop\nendfacet\nendsolid t\n";
  StlInfo info;
  parse_stl(text, "t.stl", {}, &info);
  EXPECT_EQ(info.flipped_normals, 1u);  // the corner order says +z
}

TEST(Stl, MergeToleranceJoinsCornersThatDifferByRounding) {
  // A cube whose shared corners were printed with different rounding.
  TriangleMesh s = test::soup(test::cube(0.05));
  for (std::size_t i = 0; i < s.vertices.size(); ++i) s.vertices[i].x += (i % 3) * 1e-12;
  StlWriteOptions ascii;
  ascii.format = StlFormat::ascii;
  const std::string bytes = format_stl(s, ascii);
  const TriangleMesh exact = parse_stl(bytes, "rounded.stl");
  EXPECT_FALSE(check_closed_and_oriented(exact).ok);
  StlInfo info;
  const TriangleMesh merged = parse_stl(bytes, "rounded.stl", {1.0, 1e-6}, &info);
  EXPECT_EQ(merged.vertices.size(), 8u);
  EXPECT_EQ(info.merged_vertices, 28u);
  EXPECT_TRUE(check_closed_and_oriented(merged).ok);
  EXPECT_TRUE(contains(stl_error([&] {
                         parse_stl(bytes, "rounded.stl", {1.0, 0.5});
                       }),
                       "merge_tolerance"));
}

TEST(Stl, MissingFileIsAClearError) {
  test::TempFolder dir;
  const std::string path = dir.file("no_such_tool.stl");
  const std::string e = stl_error([&] { read_stl(path); });
  EXPECT_TRUE(contains(e, path)) << e;
  EXPECT_TRUE(contains(e, "not found")) << e;
  EXPECT_TRUE(contains(e, "check the path")) << e;
  EXPECT_TRUE(contains(stl_error([&] { read_stl(dir.path().string()); }), "is a folder"));
}

TEST(Stl, TruncatedBinaryNamesTheByteOffset) {
  test::TempFolder dir;
  const std::string bytes = format_stl(test::cube());  // 84 + 12 × 50 = 684 bytes
  const std::string path = dir.write("cut.stl", bytes.substr(0, 84 + 50 * 5 + 17));
  const std::string e = stl_error([&] { read_stl(path); });
  EXPECT_TRUE(contains(e, path + ": binary STL is truncated")) << e;
  EXPECT_TRUE(contains(e, "declares 12 triangles")) << e;
  EXPECT_TRUE(contains(e, "684 bytes")) << e;
  EXPECT_TRUE(contains(e, "ends at byte offset 351")) << e;
  EXPECT_TRUE(contains(e, "inside triangle 5")) << e;
  EXPECT_TRUE(contains(e, "re-export")) << e;

  EXPECT_TRUE(
      contains(stl_error([&] { parse_stl(bytes.substr(0, 40), "short.stl"); }), "too short"));
  EXPECT_TRUE(contains(stl_error([&] { parse_stl(bytes + "xyz", "long.stl"); }),
                       "3 bytes after the 12 triangles"));
  EXPECT_TRUE(
      contains(stl_error([&] { parse_stl("", "empty.stl"); }), "empty.stl: the file is empty"));
  std::string none = bytes.substr(0, 84);
  none[80] = none[81] = none[82] = none[83] = '\0';
  EXPECT_TRUE(contains(stl_error([&] { parse_stl(none, "none.stl"); }), "no triangles"));
}

TEST(Stl, TruncatedAsciiNamesTheLine) {
  StlWriteOptions ascii;
  ascii.format = StlFormat::ascii;
  const std::string text = format_stl(test::cube(), ascii);
  // Cut the third facet (lines 16–22) after the keyword of its third vertex, line 20.
  std::size_t pos = 0;
  for (int line = 1; line < 1 + 2 * 7 + 5; ++line) pos = text.find('\n', pos) + 1;
  const std::string cut = text.substr(0, pos + 12);
  const std::string e = stl_error([&] { parse_stl(cut, "cut.stl"); });
  EXPECT_TRUE(contains(e, "cut.stl:20: ")) << e;
  EXPECT_TRUE(contains(e, "truncated")) << e;
  EXPECT_TRUE(contains(e, "facet that starts on line 16")) << e;

  const std::string no_end = text.substr(0, text.rfind("endsolid"));
  EXPECT_TRUE(contains(stl_error([&] { parse_stl(no_end, "noend.stl"); }),
                       "without 'endsolid': it is truncated"));
}

TEST(Stl, MalformedAsciiNamesTheLineAndTheProblem) {
  const std::string two_vertices =
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n"
      "endfacet\nendsolid t\n";
  const std::string e = stl_error([&] { parse_stl(two_vertices, "two.stl"); });
  EXPECT_TRUE(contains(e, "two.stl:6: expected 'vertex'")) << e;
  EXPECT_TRUE(contains(e, "exactly three vertices")) << e;
  EXPECT_TRUE(contains(e, "found 'endloop'")) << e;

  const std::string bad_number =
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0,5 0\nvertex 0 1 0\n"
      "endloop\nendfacet\nendsolid t\n";
  const std::string n = stl_error([&] { parse_stl(bad_number, "comma.stl"); });
  EXPECT_TRUE(contains(n, "comma.stl:5: '0,5' is not a finite number")) << n;
  EXPECT_TRUE(contains(n, "y coordinate of the vertex 2")) << n;

  EXPECT_TRUE(
      contains(stl_error([&] { parse_stl("solid x\nendsolid x\n", "nothing.stl"); }), "no facets"));
  EXPECT_TRUE(contains(stl_error([&] { parse_stl("solid x\nfacet normal 0 0 nan\n", "nan.stl"); }),
                       "nan.stl:2: 'nan' is not a finite number"));
}

TEST(Stl, WritingIsAtomicAndFailsClearly) {
  test::TempFolder dir;
  const std::string path = dir.file("plate.stl");
  write_stl(make_plate(), path);
  write_stl(make_plate(), path);  // replaces
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1);  // no temporary left behind
  const std::string e = stl_error([&] { write_stl(make_plate(), dir.file("missing/plate.stl")); });
  EXPECT_TRUE(contains(e, "does not exist")) << e;
  EXPECT_TRUE(contains(stl_error([&] {
                         format_stl(make_plate(), {StlFormat::binary, 0.0, ""});
                       }),
                       "scale"));
}

}  // namespace
}  // namespace clod
