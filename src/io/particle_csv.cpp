#include "io/particle_csv.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string_view>

#include "io/scene_error.hpp"

namespace clod {

namespace {

constexpr std::array<const char*, 17> kColumns = {"time", "id", "x",      "y",        "z",  "vx",
                                                  "vy",   "vz", "wx",     "wy",       "wz", "fx",
                                                  "fy",   "fz", "radius", "material", "tag"};

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

void append_number(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

}  // namespace

std::vector<CsvParticle> read_particle_csv_last_time(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw SceneError(path + ": is a folder, not a particle CSV file");
  }
  std::ifstream in(path);
  if (!in) throw SceneError(path + ": cannot open the particle CSV file");
  return parse_particle_csv_last_time(in, path);
}

std::vector<CsvParticle> parse_particle_csv_last_time(std::istream& in, const std::string& path) {
  std::string line;
  if (!std::getline(in, line))
    throw SceneError(path + ":1: the file is empty; expected the header " +
                     std::string(kParticleCsvHeader));
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const auto header = split(line);
  std::array<int, kColumns.size()> column{};
  for (std::size_t c = 0; c < kColumns.size(); ++c) {
    column[c] = -1;
    for (std::size_t h = 0; h < header.size(); ++h) {
      if (header[h] == kColumns[c]) column[c] = static_cast<int>(h);
    }
    // Velocities, forces and tag may be absent (a bed made elsewhere); the rest may not.
    const std::string_view name = kColumns[c];
    const bool optional = name[0] == 'v' || name[0] == 'w' || name[0] == 'f' || name == "tag" ||
                          name == "id" || name == "time";
    if (column[c] < 0 && !optional) {
      throw SceneError(path + ":1: missing column '" + std::string(name) +
                       "'; the header must be " + kParticleCsvHeader);
    }
  }
  std::vector<CsvParticle> rows;
  double last_time = -INFINITY;
  std::size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto fields = split(line);
    if (fields.size() != header.size()) {
      throw SceneError(path + ":" + std::to_string(line_number) + ": expected " +
                       std::to_string(header.size()) + " fields, found " +
                       std::to_string(fields.size()));
    }
    auto number = [&](std::size_t c, double fallback) {
      if (column[c] < 0) return fallback;
      const std::string_view f = fields[static_cast<std::size_t>(column[c])];
      double v = 0.0;
      const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
      if (r.ec != std::errc() || r.ptr != f.data() + f.size() || !std::isfinite(v)) {
        throw SceneError(path + ":" + std::to_string(line_number) + ": column '" + kColumns[c] +
                         "': not a finite number: '" + std::string(f) + "'");
      }
      return v;
    };
    // A whole number within [low, high]: casting 1e300 or 2.5 to an integer would be undefined
    // or silently wrong.
    auto whole = [&](std::size_t c, double fallback, double low, double high) {
      const double v = number(c, fallback);
      if (!(v >= low && v <= high) || v != std::floor(v)) {
        throw SceneError(path + ":" + std::to_string(line_number) + ": column '" + kColumns[c] +
                         "': expected a whole number from " + std::to_string(std::llround(low)) +
                         " to " + std::to_string(std::llround(high)) + ", got '" +
                         std::string(fields[static_cast<std::size_t>(column[c])]) + "'");
      }
      return v;
    };
    CsvParticle p;
    p.time = number(0, 0.0);
    p.id = static_cast<std::int64_t>(whole(1, static_cast<double>(rows.size()), -9e15, 9e15));
    p.position = {number(2, 0), number(3, 0), number(4, 0)};
    p.velocity = {number(5, 0), number(6, 0), number(7, 0)};
    p.angular_velocity = {number(8, 0), number(9, 0), number(10, 0)};
    p.force = {number(11, 0), number(12, 0), number(13, 0)};
    p.radius = number(14, 0);
    if (!(p.radius > 0.0)) {
      throw SceneError(path + ":" + std::to_string(line_number) +
                       ": column 'radius': must be positive");
    }
    p.material = std::string(fields[static_cast<std::size_t>(column[15])]);
    p.tag = static_cast<int>(whole(16, 0, -2147483648.0, 2147483647.0));
    if (p.time > last_time) {
      rows.clear();  // a later frame starts: keep only the last time
      last_time = p.time;
    } else if (p.time < last_time) {
      continue;
    }
    rows.push_back(std::move(p));
  }
  if (rows.empty()) throw SceneError(path + ": the file holds no particle rows");
  return rows;
}

void write_particle_csv_frame(std::ostream& out, double time, const Particles& p,
                              const std::vector<std::string>& material_names, const Vec3* box_min,
                              const Vec3* box_max) {
  std::string buffer;
  buffer.reserve(p.size() * 200);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (box_min && box_max) {
      const Vec3& x = p.position[i];
      bool inside = true;
      for (int a = 0; a < 3; ++a) inside = inside && x[a] >= (*box_min)[a] && x[a] <= (*box_max)[a];
      if (!inside) continue;
    }
    append_number(buffer, time);
    buffer += ',';
    buffer += std::to_string(p.id[i]);
    for (const Vec3* v : {&p.position[i], &p.velocity[i], &p.angular_velocity[i], &p.force[i]}) {
      for (int a = 0; a < 3; ++a) {
        buffer += ',';
        append_number(buffer, (*v)[a]);
      }
    }
    buffer += ',';
    append_number(buffer, p.radius[i]);
    buffer += ',';
    buffer += material_names[static_cast<std::size_t>(p.material[i])];
    buffer += ',';
    buffer += std::to_string(p.tag[i]);
    buffer += '\n';
  }
  out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
}

}  // namespace clod
