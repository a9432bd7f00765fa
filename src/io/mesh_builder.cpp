#include "io/mesh_builder.hpp"

#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include "geometry/punch_spec.hpp"
#include "geometry/shapes.hpp"
#include "geometry/stl.hpp"
#include "io/scene_error.hpp"

namespace clod {

namespace {

class ShapeParams {
 public:
  explicit ShapeParams(const MeshSpec& spec) : spec_(spec) {
    for (const auto& [key, value] : spec.shape_params) values_[key] = value;
  }
  double get(const char* key, double fallback) {
    used_.insert(key);
    const auto it = values_.find(key);
    return it == values_.end() ? fallback : it->second;
  }
  int count(const char* key, int fallback) {
    const double v = get(key, fallback);
    // Within an int (the shape checks its own bounds and its triangle count).
    if (!(v >= -1e9 && v <= 1e9) || v != std::floor(v)) {
      throw SceneError(spec_.where + ".shape." + key + ": expected a whole number up to 10^9");
    }
    return static_cast<int>(v);
  }
  void finish() const {
    for (const auto& [key, word] : spec_.shape_words) {
      throw SceneError(spec_.where + ".shape." + key + ": expected a number, got '" + word + "'");
    }
    for (const auto& [key, value] : values_) {
      if (!used_.count(key)) {
        std::string known;
        for (const auto& u : used_) known += " " + u;
        throw SceneError(spec_.where + ".shape." + key + ": not a parameter of shape '" +
                         spec_.shape + "'; it takes:" + known);
      }
    }
  }

 private:
  const MeshSpec& spec_;
  std::map<std::string, double> values_;
  std::set<std::string> used_;
};

// A punch through the one key table of geometry/punch_spec, so scene files, `clod shape` and
// hole-forming experiments read its parameters alike.
TriangleMesh punch(const MeshSpec& spec, PunchKind kind) {
  PunchSpec p;
  p.kind = kind;
  const auto set = [&](const std::string& key, const PunchValue& value) {
    try {
      set_punch_parameter(p, key, value);
    } catch (const std::invalid_argument& e) {
      throw SceneError(spec.where + ".shape." + e.what());
    }
  };
  for (const auto& [key, value] : spec.shape_params) set(key, value);
  for (const auto& [key, word] : spec.shape_words) set(key, word);
  return make_punch(p);
}

TriangleMesh generated(const MeshSpec& spec, bool& open_surface) {
  ShapeParams p(spec);
  TriangleMesh mesh;
  open_surface = false;
  if (spec.shape == "plate") {
    PlateParams q;
    q.length = p.get("length", q.length);
    q.width = p.get("width", q.width);
    q.thickness = p.get("thickness", q.thickness);
    q.divisions_length = p.count("divisions_length", q.divisions_length);
    q.divisions_width = p.count("divisions_width", q.divisions_width);
    mesh = make_plate(q);
  } else if (spec.shape == "box") {
    OpenBoxParams q;
    q.length = p.get("length", q.length);
    q.width = p.get("width", q.width);
    q.height = p.get("height", q.height);
    q.wall_thickness = p.get("wall_thickness", q.wall_thickness);
    open_surface = q.wall_thickness == 0.0;
    mesh = make_open_box(q);
  } else if (spec.shape == "cylinder") {
    CylinderParams q;
    q.radius = p.get("radius", q.radius);
    q.height = p.get("height", q.height);
    q.segments = p.count("segments", q.segments);
    mesh = make_cylinder(q);
  } else if (spec.shape == "funnel") {
    FunnelParams q;
    q.top_diameter = p.get("top_diameter", q.top_diameter);
    q.bottom_diameter = p.get("bottom_diameter", q.bottom_diameter);
    q.height = p.get("height", q.height);
    q.segments = p.count("segments", q.segments);
    q.rings = p.count("rings", q.rings);
    open_surface = true;
    mesh = make_funnel(q);
  } else if (const std::optional<PunchKind> kind = punch_kind_from_name(spec.shape);
             kind && spec.shape.rfind("punch-", 0) == 0) {
    return punch(spec, *kind);
  } else if (spec.shape == "jaw") {
    HingedJawParams q;
    q.length = p.get("length", q.length);
    q.width = p.get("width", q.width);
    q.thickness = p.get("thickness", q.thickness);
    q.heel = p.get("heel", q.heel);
    mesh = make_hinged_jaw(q);
  } else {
    throw SceneError(
        spec.where + ".shape.kind: unknown shape '" + spec.shape +
        "'; use plate, box, cylinder, funnel, punch-square, punch-cone, punch-bionic or jaw");
  }
  p.finish();
  return mesh;
}

}  // namespace

TriangleMesh build_mesh(const MeshSpec& spec) {
  TriangleMesh mesh;
  bool open_surface = false;
  try {
    if (!spec.stl_path.empty()) {
      StlReadOptions options;
      options.scale = spec.scale;
      mesh = read_stl(spec.stl_path, options);
    } else {
      mesh = generated(spec, open_surface);
    }
  } catch (const StlError& e) {  // names the file, not the scene entry
    throw SceneError(spec.where + ": " + e.what());
  } catch (const std::invalid_argument& e) {  // a shape generator names the parameter
    throw SceneError(spec.where + ": " + e.what());
  }
  if (spec.rotate_angle != 0.0)
    rotate(mesh, spec.rotate_axis, spec.rotate_angle, spec.rotate_about);
  translate(mesh, spec.translate);
  const std::string check =
      spec.check == "auto" ? (open_surface ? "surface" : "closed") : spec.check;
  if (check != "none") {
    const MeshCheck result =
        check == "closed" ? check_closed_and_oriented(mesh) : check_oriented_surface(mesh);
    if (!result.ok) {
      throw SceneError(
          spec.where + ": the mesh is not a valid " +
          (check == "closed" ? std::string("closed solid") : std::string("oriented surface")) +
          ": " + result.message +
          (check == "closed" ? " (an open surface such as a funnel takes check: surface)" : ""));
    }
  }
  return mesh;
}

}  // namespace clod
