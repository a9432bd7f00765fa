#include "geometry/stl.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <system_error>
#include <vector>

namespace clod {

namespace {

namespace fs = std::filesystem;

constexpr std::size_t kHeaderBytes = 80;
constexpr std::size_t kPreambleBytes = 84;  // header + uint32 triangle count
constexpr std::size_t kTriangleBytes = 50;  // 12 float32 + uint16 attribute

std::uint32_t read_u32le(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

void write_u32le(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
}

float read_f32le(const unsigned char* p) {
  return std::bit_cast<float>(read_u32le(p));
}

void write_f32le(std::string& out, double v) {
  write_u32le(out, std::bit_cast<std::uint32_t>(static_cast<float>(v)));
}

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

// ASCII STL is text: a control character other than white space means binary data.
std::size_t first_binary_byte(std::string_view bytes) {
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    const auto c = static_cast<unsigned char>(bytes[i]);
    if ((c < 0x20 && !is_space(static_cast<char>(c))) || c == 0x7f) return i;
  }
  return std::string_view::npos;
}

bool begins_with_solid(std::string_view bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && is_space(bytes[i])) ++i;
  return bytes.size() - i >= 5 && iequals(bytes.substr(i, 5), "solid") &&
         (bytes.size() - i == 5 || is_space(bytes[i + 5]));
}

// The soup read from a file: three corners per facet, plus the file's facet normals.
struct Soup {
  std::vector<Vec3> corners;
  std::vector<Vec3> normals;
};

Soup parse_binary(std::string_view bytes, const std::string& source) {
  const std::size_t size = bytes.size();
  if (size < kPreambleBytes)
    throw StlError(source + ": too short for a binary STL (" + std::to_string(size) +
                   " bytes; the header and triangle count alone take 84) and it does not begin "
                   "with 'solid' as an ASCII STL does; the file is truncated or not an STL: "
                   "re-export it");
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::uint64_t n = read_u32le(data + kHeaderBytes);
  const std::uint64_t expected = kPreambleBytes + kTriangleBytes * n;
  if (size < expected) {
    const std::uint64_t complete = (size - kPreambleBytes) / kTriangleBytes;
    throw StlError(source + ": binary STL is truncated: its header declares " + std::to_string(n) +
                   " triangles (84 + 50 x " + std::to_string(n) + " = " + std::to_string(expected) +
                   " bytes) but the file ends at byte offset " + std::to_string(size) +
                   ", inside triangle " + std::to_string(complete) +
                   " (counting from 0; it starts at byte offset " +
                   std::to_string(kPreambleBytes + kTriangleBytes * complete) +
                   "); re-export or copy the file again");
  }
  if (size > expected)
    throw StlError(source + ": binary STL has " + std::to_string(size - expected) +
                   " bytes after the " + std::to_string(n) +
                   " triangles its header declares at byte offset 80 (expected " +
                   std::to_string(expected) + " bytes, found " + std::to_string(size) +
                   "); the triangle count is wrong or the file is not an STL: re-export it");
  if (n == 0) throw StlError(source + ": binary STL contains no triangles; re-export the part");
  Soup soup;
  soup.corners.reserve(3 * n);
  soup.normals.reserve(n);
  for (std::uint64_t t = 0; t < n; ++t) {
    const unsigned char* p = data + kPreambleBytes + kTriangleBytes * t;
    Vec3 v[4];
    for (int k = 0; k < 4; ++k)
      for (int axis = 0; axis < 3; ++axis) v[k][axis] = read_f32le(p + 12 * k + 4 * axis);
    for (int k = 1; k < 4; ++k) {
      if (!std::isfinite(v[k].x) || !std::isfinite(v[k].y) || !std::isfinite(v[k].z))
        throw StlError(source + ": binary STL triangle " + std::to_string(t) + " (byte offset " +
                       std::to_string(kPreambleBytes + kTriangleBytes * t) +
                       ") has a non-finite corner coordinate (NaN or infinity); repair or "
                       "re-export the file");
      soup.corners.push_back(v[k]);
    }
    soup.normals.push_back(v[0]);
  }
  return soup;
}

// Whitespace-separated tokens with the line each starts on.
struct Lexer {
  std::string_view text;
  std::size_t pos = 0;
  std::size_t line = 1;

  bool next(std::string_view& token, std::size_t& token_line) {
    while (pos < text.size() && is_space(text[pos])) {
      if (text[pos] == '\n') ++line;
      ++pos;
    }
    if (pos == text.size()) return false;
    const std::size_t start = pos;
    while (pos < text.size() && !is_space(text[pos])) ++pos;
    token = text.substr(start, pos - start);
    token_line = line;
    return true;
  }
  // The rest of the current line (a solid's name), trimmed.
  std::string_view rest_of_line() {
    const std::size_t start = pos;
    while (pos < text.size() && text[pos] != '\n') ++pos;
    std::string_view rest = text.substr(start, pos - start);
    while (!rest.empty() && is_space(rest.front())) rest.remove_prefix(1);
    while (!rest.empty() && is_space(rest.back())) rest.remove_suffix(1);
    return rest;
  }
};

class AsciiParser {
 public:
  AsciiParser(std::string_view text, const std::string& source) : lexer_{text}, source_(source) {}

  Soup parse(std::string& solid_name) {
    Soup soup;
    expect("solid", "at the start of an ASCII STL");
    solid_name = std::string(lexer_.rest_of_line());
    std::string_view token;
    std::size_t line = 0;
    for (;;) {
      if (!lexer_.next(token, line))
        fail(lexer_.line, "the file ends after " + std::to_string(facets_) +
                              " facets without 'endsolid': it is truncated; re-export it");
      if (iequals(token, "endsolid")) {
        lexer_.rest_of_line();
        if (!lexer_.next(token, line)) break;
        if (!iequals(token, "solid"))
          fail(line, "expected 'solid' or the end of the file after 'endsolid', found '" +
                         std::string(token) + "'");
        lexer_.rest_of_line();
        continue;
      }
      if (!iequals(token, "facet"))
        fail(line, "expected 'facet' or 'endsolid', found '" + std::string(token) + "'");
      facet_line_ = line;
      ++facets_;
      expect("normal", "after 'facet'");
      soup.normals.push_back(read_vec3("facet normal"));
      expect("outer", "after the facet normal");
      expect("loop", "after 'outer'");
      for (int k = 0; k < 3; ++k) {
        expect("vertex", k == 0 ? "after 'outer loop'" : "(a facet has exactly three vertices)");
        soup.corners.push_back(read_vec3("vertex " + std::to_string(k + 1)));
      }
      expect("endloop", "after three vertices (a facet has exactly three vertices)");
      expect("endfacet", "after 'endloop'");
    }
    if (facets_ == 0)
      throw StlError(source_ + ": ASCII STL contains no facets; re-export the part");
    return soup;
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw StlError(source_ + ":" + std::to_string(line) + ": " + what);
  }

  std::string where() const {
    return facets_ == 0 ? std::string()
                        : " in the facet that starts on line " + std::to_string(facet_line_);
  }

  void expect(std::string_view keyword, const std::string& context) {
    std::string_view token;
    std::size_t line = 0;
    if (!lexer_.next(token, line))
      fail(lexer_.line, "the file ends where '" + std::string(keyword) + "' was expected " +
                            context + where() + ": it is truncated; re-export it");
    if (!iequals(token, keyword))
      fail(line, "expected '" + std::string(keyword) + "' " + context + where() + ", found '" +
                     std::string(token) + "'");
  }

  Vec3 read_vec3(const std::string& what) {
    Vec3 v;
    static constexpr const char* kAxis[3] = {"x", "y", "z"};
    for (int axis = 0; axis < 3; ++axis) {
      std::string_view token;
      std::size_t line = 0;
      if (!lexer_.next(token, line))
        fail(lexer_.line, std::string("the file ends where the ") + kAxis[axis] +
                              " coordinate of the " + what + " was expected" + where() +
                              ": it is truncated; re-export it");
      std::string_view number = token;
      if (!number.empty() && number.front() == '+') number.remove_prefix(1);
      double value = 0.0;
      const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
      if (ec != std::errc{} || end != number.data() + number.size() || !std::isfinite(value))
        fail(line, "'" + std::string(token) + "' is not a finite number (the " + kAxis[axis] +
                       " coordinate of the " + what + where() + ")");
      v[axis] = value;
    }
    return v;
  }

  Lexer lexer_;
  const std::string& source_;
  std::size_t facets_ = 0;
  std::size_t facet_line_ = 0;
};

void format_number(std::string& out, double v) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  (void)ec;  // 32 characters always hold the shortest round-trip form of a double
  out.append(buffer, end);
}

void format_vec3(std::string& out, const Vec3& v) {
  format_number(out, v.x);
  out.push_back(' ');
  format_number(out, v.y);
  out.push_back(' ');
  format_number(out, v.z);
  out.push_back('\n');
}

std::string sanitized_name(const std::string& name) {
  std::string s = name;
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '_';
  return s;
}

void check_scale(double scale, const char* what) {
  if (!std::isfinite(scale) || !(scale > 0.0))
    throw StlError(std::string("STL ") + what + " scale must be finite and > 0 (got " +
                   std::to_string(scale) + "); use 0.001 for a file in millimetres");
}

}  // namespace

TriangleMesh parse_stl(std::string_view bytes, const std::string& source,
                       const StlReadOptions& options, StlInfo* info) {
  check_scale(options.scale, "import");
  if (!std::isfinite(options.merge_tolerance) || options.merge_tolerance < 0.0 ||
      options.merge_tolerance >= 0.01)
    throw StlError(source +
                   ": STL merge_tolerance must be in [0, 0.01) (a fraction of the "
                   "bounding-box diagonal), got " +
                   std::to_string(options.merge_tolerance));
  if (bytes.empty()) throw StlError(source + ": the file is empty (0 bytes); re-export the STL");

  StlInfo local;
  bool binary = false;
  if (bytes.size() >= kPreambleBytes) {
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    const std::uint64_t n = read_u32le(data + kHeaderBytes);
    binary = kPreambleBytes + kTriangleBytes * n == bytes.size();
  }
  // Binary files may begin with "solid" too (some CAD exporters write it into the header):
  // only text without binary bytes is parsed as ASCII.
  if (!binary)
    binary = !begins_with_solid(bytes) || first_binary_byte(bytes) != std::string_view::npos;
  local.binary = binary;
  Soup soup =
      binary ? parse_binary(bytes, source) : AsciiParser(bytes, source).parse(local.solid_name);

  TriangleMesh mesh;
  mesh.vertices = std::move(soup.corners);
  for (Vec3& p : mesh.vertices) p *= options.scale;
  const std::size_t facets = soup.normals.size();
  mesh.triangles.resize(facets);
  for (std::size_t t = 0; t < facets; ++t) {
    const auto i = static_cast<std::uint32_t>(3 * t);
    mesh.triangles[t] = {i, i + 1, i + 2};
    if (dot(soup.normals[t], triangle_area_vector(mesh, t)) < 0.0) ++local.flipped_normals;
  }
  local.facets = facets;
  const double tolerance = options.merge_tolerance * norm(bounding_box(mesh).size());
  const WeldStats weld = weld_vertices(mesh, tolerance);
  local.merged_vertices = 3 * facets - mesh.vertices.size();
  local.dropped_triangles = weld.dropped_triangles;
  if (mesh.triangles.empty())
    throw StlError(source + ": every one of the " + std::to_string(facets) +
                   " facets has coincident corners (zero area); the file holds no surface");
  if (info) *info = std::move(local);
  return mesh;
}

TriangleMesh read_stl(const std::string& path, const StlReadOptions& options, StlInfo* info) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) {
    const fs::path absolute = fs::absolute(path, ec);
    throw StlError(path + ": STL file not found (looked for " + absolute.string() +
                   "); check the path and the current folder");
  }
  if (fs::is_directory(status))
    throw StlError(path + ": is a folder, not an STL file; give the path of the .stl file");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw StlError(path + ": cannot open the STL file for reading (" +
                   std::string(std::strerror(errno)) + "); check its permissions");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw StlError(path + ": reading the STL file failed; check the disk and retry");
  const std::string bytes = std::move(buffer).str();
  return parse_stl(bytes, path, options, info);
}

std::string format_stl(const TriangleMesh& mesh, const StlWriteOptions& options) {
  check_scale(options.scale, "export");
  const double s = options.scale;
  auto corner = [&](std::size_t t, int k) {
    return s * mesh.vertices.at(mesh.triangles[t][static_cast<std::size_t>(k)]);
  };
  std::string out;
  const std::string name = sanitized_name(options.solid_name);
  if (options.format == StlFormat::ascii) {
    out.reserve(256 * mesh.triangles.size() + 64);
    out += "solid " + name + "\n";
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      out += "  facet normal ";
      format_vec3(out, triangle_normal(mesh, t));
      out += "    outer loop\n";
      for (int k = 0; k < 3; ++k) {
        out += "      vertex ";
        format_vec3(out, corner(t, k));
      }
      out += "    endloop\n  endfacet\n";
    }
    out += "endsolid " + name + "\n";
    return out;
  }
  if (mesh.triangles.size() > 0xffffffffULL)
    throw StlError("a binary STL holds at most 2^32 - 1 triangles; write ASCII instead");
  // The header must not begin with "solid", or readers may take the file for ASCII.
  std::string header = "binary STL written by clod: " + name;
  header.resize(kHeaderBytes, ' ');
  out.reserve(kPreambleBytes + kTriangleBytes * mesh.triangles.size());
  out += header;
  write_u32le(out, static_cast<std::uint32_t>(mesh.triangles.size()));
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Vec3 n = triangle_normal(mesh, t);
    for (int axis = 0; axis < 3; ++axis) write_f32le(out, n[axis]);
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = corner(t, k);
      for (int axis = 0; axis < 3; ++axis) write_f32le(out, p[axis]);
    }
    out.push_back('\0');  // uint16 attribute byte count: 0
    out.push_back('\0');
  }
  return out;
}

void write_stl(const TriangleMesh& mesh, const std::string& path, const StlWriteOptions& options) {
  const std::string bytes = format_stl(mesh, options);
  const fs::path target(path);
  const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw StlError(path + ": cannot write the STL file: the folder " + folder.string() +
                   " does not exist; create it first");
  std::random_device entropy;
  const fs::path temporary =
      folder / ("." + target.filename().string() + ".tmp" + std::to_string(entropy()));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out)
      throw StlError(path + ": cannot write the STL file (" + std::string(std::strerror(errno)) +
                     "); check that the folder is writable");
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      fs::remove(temporary, ec);
      throw StlError(path + ": writing the STL file failed (disk full?); nothing was replaced");
    }
  }
  fs::rename(temporary, target, ec);
  if (ec) {
    const std::string reason = ec.message();
    fs::remove(temporary, ec);
    throw StlError(path + ": cannot replace the STL file (" + reason + "); nothing was written");
  }
}

}  // namespace clod
