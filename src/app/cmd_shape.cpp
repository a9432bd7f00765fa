// clod shape KIND [parameters] --out FILE.stl: a generated mesh as an STL file.
#include "app/cmd_shape.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "core/error.hpp"
#include "geometry/immersion.hpp"
#include "geometry/punch_spec.hpp"
#include "geometry/shapes.hpp"
#include "geometry/stl.hpp"
#include "geometry/triangle_mesh.hpp"

namespace clod {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

struct ShapeOptions {
  std::string kind;
  std::string out;
  bool ascii = false;
  bool overwrite = false;
  double scale = 1.0;
  double length = 0, width = 0, thickness = 0, height = 0, radius = 0;
  double top_diameter = 0, bottom_diameter = 0, wall_thickness = 0;
  double tip_length = 0, tip_width = 0, tip_thickness = 0, inclination_deg = 0, wheel_radius = 0;
  int segments = 0, rings = 0, stations = 0;
  std::string mapping;
  std::vector<int> divisions;
  std::vector<double> immersion;  // depths from the tip (m) to measure the immersed part at
  std::map<std::string, CLI::Option*> given;  // parameter options, by name without "--"
};

// Which parameters each kind takes (the rest are refused, so a typo'd kind/parameter pair
// cannot silently fall back to a default). The punches' come from geometry/punch_spec, with
// dashes for underscores.
std::string dashed(std::string key) {
  std::replace(key.begin(), key.end(), '_', '-');
  return key;
}

const std::map<std::string, std::vector<std::string>>& kind_parameters() {
  static const std::map<std::string, std::vector<std::string>> table = [] {
    std::map<std::string, std::vector<std::string>> t{
        {"plate", {"length", "width", "thickness", "divisions"}},
        {"box", {"length", "width", "height", "wall-thickness"}},
        {"cylinder", {"radius", "height", "segments"}},
        {"funnel", {"top-diameter", "bottom-diameter", "height", "segments", "rings"}},
    };
    for (PunchKind k : {PunchKind::square, PunchKind::cone, PunchKind::bionic}) {
      std::vector<std::string>& keys = t[std::string("punch-") + punch_kind_name(k)];
      for (const std::string& key : punch_keys(k)) keys.push_back(dashed(key));
      for (const char* extra : {"inclination-deg", "wheel-radius", "immersion"})
        keys.push_back(extra);
    }
    return t;
  }();
  return table;
}

std::string defaults_text() {
  const PlateParams plate;
  const OpenBoxParams box;
  const CylinderParams cyl;
  const FunnelParams funnel;
  char buffer[1024];
  std::snprintf(
      buffer, sizeof buffer,
      "Kinds and their defaults (SI metres; see docs/shapes.md):\n"
      "  plate         --length %g --width %g --thickness %g --divisions %d %d (top face z = 0)\n"
      "  box           --length %g --width %g --height %g --wall-thickness %g (soil bin, inner "
      "size; 0 = open 5-face surface)\n"
      "  cylinder      --radius %g --height %g --segments %d\n"
      "  funnel        --top-diameter %g --bottom-diameter %g --height %g --segments %d --rings %d "
      "(open surface)\n",
      plate.length, plate.width, plate.thickness, plate.divisions_length, plate.divisions_width,
      box.length, box.width, box.height, box.wall_thickness, cyl.radius, cyl.height, cyl.segments,
      funnel.top_diameter, funnel.bottom_diameter, funnel.height, funnel.segments, funnel.rings);
  std::string text = buffer;
  for (PunchKind k : {PunchKind::square, PunchKind::cone, PunchKind::bionic}) {
    PunchSpec spec;
    spec.kind = k;
    std::string line = std::string("  punch-") + punch_kind_name(k);
    line.resize(15, ' ');  // the column of the other kinds' parameters
    for (const auto& [key, value] : punch_parameters(spec)) {
      char v[32];
      if (const double* x = std::get_if<double>(&value))
        std::snprintf(v, sizeof v, "%g", *x);
      else
        std::snprintf(v, sizeof v, "%s", std::get<std::string>(value).c_str());
      line += " --" + dashed(key) + " " + v;
    }
    text += line + "\n";
  }
  char tail[512];
  std::snprintf(tail, sizeof tail,
                "Punches: root at z = 0, tip at z = -length. --wheel-radius R mounts the punch at "
                "the bottom of a wheel (axle = y axis) with its axis at --inclination-deg (default "
                "%g) to the wheel's tangent. --immersion D1,D2,... prints the volume, wetted, "
                "waterline and frontal (shadow along x) areas of the part within D of the lowest "
                "point.",
                kPunchInclination / kDegree);
  return text + tail;
}

bool given(const ShapeOptions& o, const std::string& name) {
  const auto it = o.given.find(name);
  return it != o.given.end() && it->second->count() > 0;
}

template <class T>
void take(const ShapeOptions& o, const std::string& name, T value, T& target) {
  if (given(o, name)) target = value;
}

struct Generated {
  TriangleMesh mesh;
  bool open_surface = false;
  const char* description = "";
};

Generated generate(const ShapeOptions& o) {
  Generated g;
  if (o.kind == "plate") {
    PlateParams p;
    take(o, "length", o.length, p.length);
    take(o, "width", o.width, p.width);
    take(o, "thickness", o.thickness, p.thickness);
    if (given(o, "divisions")) {
      p.divisions_length = o.divisions.front();
      p.divisions_width = o.divisions.back();
    }
    g.mesh = make_plate(p);
  } else if (o.kind == "box") {
    OpenBoxParams p;
    take(o, "length", o.length, p.length);
    take(o, "width", o.width, p.width);
    take(o, "height", o.height, p.height);
    take(o, "wall-thickness", o.wall_thickness, p.wall_thickness);
    g.mesh = make_open_box(p);
    g.open_surface = p.wall_thickness == 0.0;
    g.description = g.open_surface ? "open surface: floor and four walls, normals into the bin"
                                   : "closed thin-walled shell, consistently oriented";
  } else if (o.kind == "cylinder") {
    CylinderParams p;
    take(o, "radius", o.radius, p.radius);
    take(o, "height", o.height, p.height);
    take(o, "segments", o.segments, p.segments);
    g.mesh = make_cylinder(p);
  } else if (o.kind == "funnel") {
    FunnelParams p;
    take(o, "top-diameter", o.top_diameter, p.top_diameter);
    take(o, "bottom-diameter", o.bottom_diameter, p.bottom_diameter);
    take(o, "height", o.height, p.height);
    take(o, "segments", o.segments, p.segments);
    take(o, "rings", o.rings, p.rings);
    g.mesh = make_funnel(p);
    g.open_surface = true;
    g.description = "open surface: both ends open, normals towards the axis";
  } else {
    // A punch: every option given goes through the one key table of geometry/punch_spec.
    PunchSpec spec;
    spec.kind = *punch_kind_from_name(o.kind);
    const std::map<std::string, PunchValue> values{{"length", o.length},
                                                   {"width", o.width},
                                                   {"thickness", o.thickness},
                                                   {"tip-length", o.tip_length},
                                                   {"tip-width", o.tip_width},
                                                   {"tip-thickness", o.tip_thickness},
                                                   {"segments", static_cast<double>(o.segments)},
                                                   {"stations", static_cast<double>(o.stations)},
                                                   {"mapping", o.mapping}};
    for (const std::string& key : punch_keys(spec.kind)) {
      const std::string option = dashed(key);
      if (given(o, option)) set_punch_parameter(spec, key, values.at(option));
    }
    g.mesh = make_punch(spec);
  }
  if (given(o, "wheel-radius")) {
    const double inclination =
        given(o, "inclination-deg") ? o.inclination_deg * kDegree : kPunchInclination;
    const Placement place = punch_on_wheel(o.wheel_radius, inclination);
    transform(g.mesh, place.rotation, place.translation);
  }
  return g;
}

void run_shape(const ShapeOptions& o) {
  const std::vector<std::string>& allowed = kind_parameters().at(o.kind);
  for (const auto& [name, option] : o.given) {
    if (option->count() == 0) continue;
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "--" : ", --") + a;
      throw std::invalid_argument("--" + name + " does not apply to " + o.kind + " (it takes " +
                                  list + ")");
    }
  }
  if (given(o, "inclination-deg") && !given(o, "wheel-radius"))
    throw std::invalid_argument(
        "--inclination-deg only takes effect with --wheel-radius: the punch is written in its "
        "own frame (axis along -z) unless it is mounted on a wheel");
  if (given(o, "divisions") && (o.divisions.empty() || o.divisions.size() > 2))
    throw std::invalid_argument("--divisions takes one number (both axes) or two (length, width)");
  if (!std::isfinite(o.scale) || !(o.scale > 0.0))
    throw std::invalid_argument("--scale must be finite and > 0 (1000 writes millimetres)");
  for (const double depth : o.immersion)
    if (!std::isfinite(depth) || !(depth > 0.0))
      throw std::invalid_argument("--immersion depths must be finite and > 0 (m)");
  std::error_code ec;
  if (std::filesystem::exists(o.out, ec) && !o.overwrite)
    throw RefusedError(o.out + " already exists; pass --overwrite to replace it");

  const Generated g = generate(o);
  const MeshCheck check =
      g.open_surface ? check_oriented_surface(g.mesh) : check_closed_and_oriented(g.mesh);
  if (!check.ok)
    throw InternalError("the generated " + o.kind + " mesh is invalid (" + check.message +
                        "); please report this with the parameters used");

  StlWriteOptions write;
  write.format = o.ascii ? StlFormat::ascii : StlFormat::binary;
  write.scale = o.scale;
  write.solid_name = o.kind;
  write_stl(g.mesh, o.out, write);

  const Aabb box = bounding_box(g.mesh);
  const Vec3 size = box.size();
  std::printf("%s: %zu triangles, %zu vertices, %s\n", o.kind.c_str(), g.mesh.triangles.size(),
              g.mesh.vertices.size(),
              g.open_surface
                  ? g.description
                  : (*g.description ? g.description : "closed and consistently oriented"));
  std::printf("  bounding box: x [%.6g, %.6g], y [%.6g, %.6g], z [%.6g, %.6g] m\n", box.min.x,
              box.max.x, box.min.y, box.max.y, box.min.z, box.max.z);
  std::printf("  size: %.6g x %.6g x %.6g m\n", size.x, size.y, size.z);
  if (g.open_surface)
    std::printf("  volume: none (open surface); area %.6g m^2\n", surface_area(g.mesh));
  else
    std::printf("  volume: %.6g m^3; area %.6g m^2\n", check.volume, surface_area(g.mesh));
  if (given(o, "immersion")) {
    std::printf(
        "  immersed part, within DEPTH of the lowest point (frontal: its shadow along x):\n"
        "  %10s %14s %14s %14s %14s\n",
        "depth_m", "volume_m3", "wetted_m2", "waterline_m2", "frontal_m2");
    for (const double depth : o.immersion) {
      const Immersion m = immersion_from_tip(g.mesh, depth);
      std::printf("  %10.6g %14.6g %14.6g %14.6g %14.6g\n", depth, m.volume, m.wetted_area,
                  m.waterline_area, m.frontal_area);
    }
  }
  std::printf("  wrote %s (%s STL%s)\n", o.out.c_str(), o.ascii ? "ASCII" : "binary",
              o.scale == 1.0 ? ", metres" : (", coordinates x " + std::to_string(o.scale)).c_str());
}

}  // namespace

void register_shape_command(CLI::App& app) {
  auto o = std::make_shared<ShapeOptions>();
  CLI::App* cmd = app.add_subcommand("shape",
                                     "Write a generated mesh (plate, soil bin, funnel, "
                                     "punches...) as an STL file");
  std::vector<std::string> kinds;
  for (const auto& entry : kind_parameters()) kinds.push_back(entry.first);
  cmd->add_option("kind", o->kind,
                  "plate | box | cylinder | funnel | punch-square | punch-cone | punch-bionic")
      ->required()
      ->check(CLI::IsMember(kinds));
  cmd->add_option("--out,-o", o->out, "Output STL file")->required();
  cmd->add_flag("--ascii", o->ascii, "Write ASCII STL (exact doubles) instead of binary (float32)");
  cmd->add_option("--scale", o->scale, "Multiply coordinates in the file (1000 writes mm)");
  cmd->add_flag("--overwrite", o->overwrite, "Replace an existing output file");
  auto number = [&](const char* name, double& target, const char* help) {
    o->given[name] = cmd->add_option(std::string("--") + name, target, help);
  };
  auto integer = [&](const char* name, int& target, const char* help) {
    o->given[name] = cmd->add_option(std::string("--") + name, target, help);
  };
  number("length", o->length, "Length (m): plate/box along x, punch root to tip");
  number("width", o->width, "Width (m): along y for plate/box, along x for punches");
  number("thickness", o->thickness, "Thickness (m): plate along z, punch along y");
  number("height", o->height, "Height (m): box inner height, cylinder, funnel");
  number("radius", o->radius, "Cylinder radius (m)");
  number("top-diameter", o->top_diameter, "Funnel mouth diameter (m)");
  number("bottom-diameter", o->bottom_diameter, "Funnel outlet diameter (m)");
  number("wall-thickness", o->wall_thickness, "Box wall thickness (m); 0 = open surface");
  number("tip-length", o->tip_length, "Square/cone punch: length of the tapered tip (m)");
  number("tip-width", o->tip_width, "Punch: width at the tip along x (m); 0 = pointed");
  number("tip-thickness", o->tip_thickness, "Bionic punch: thickness at the tip (m)");
  o->given["mapping"] = cmd->add_option("--mapping", o->mapping,
                                        "Bionic punch: how Eq. 8 is laid onto the punch: equal "
                                        "(one scale, chord along the axis) or stretched");
  o->given["immersion"] =
      cmd->add_option("--immersion", o->immersion,
                      "Punch: depths from the lowest point (m) at which to print the immersed "
                      "part's volume and areas")
          ->delimiter(',');
  number("inclination-deg", o->inclination_deg,
         "Punch axis to wheel tangent (degrees), with --wheel-radius");
  number("wheel-radius", o->wheel_radius, "Mount the punch at the bottom of a wheel of radius (m)");
  integer("segments", o->segments, "Polygon sides around the axis (multiple of 4)");
  integer("rings", o->rings, "Funnel bands along the height");
  integer("stations", o->stations, "Bionic punch cross-sections along the length");
  o->given["divisions"] =
      cmd->add_option("--divisions", o->divisions, "Plate cells: N (both) or NX NY")
          ->expected(1, 2);
  cmd->footer(defaults_text());
  cmd->callback([o] {
    try {
      run_shape(*o);
    } catch (const std::invalid_argument& e) {
      // The shape generators name the parameter; here it is an option the user gave.
      throw InputError(e.what());
    }
  });
}

}  // namespace clod
