#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "io/mechanism_loader.hpp"
#include "io/scene_error.hpp"
#include "io/scene_key_tables.hpp"
#include "io/scene_spec.hpp"
#include "io/yaml_reader.hpp"

namespace clod {

namespace {

std::string where(const YamlReader& r) {
  return r.file() + ":" + std::to_string(r.line()) + ": " + r.path();
}

// A list index of a --set path ("particles.0.radius"), or nullopt when `part` is a key.
// from_chars, not std::stoul: 99999999999999999999 is an index out of range, not "stoul".
std::optional<std::size_t> list_index(const std::string& part) {
  std::size_t i = 0;
  const char* end = part.data() + part.size();
  if (part.empty() || part.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  if (std::from_chars(part.data(), end, i).ec != std::errc()) return SIZE_MAX;
  return i;
}

void apply_override(YAML::Node root, const std::string& assignment, const std::string& file) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw SceneError(file + ": --set '" + assignment +
                     "': expected KEY=VALUE, e.g. simulation.end_time=0.5");
  }
  const std::string key = assignment.substr(0, eq);
  auto refuse = [&](const std::string& why) { throw InputError(file, 0, "--set " + key, why); };
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::ParserException& e) {
    refuse("the value is not valid YAML (" + e.msg + "); quote text, e.g. --set 'a.b=[1, 2]'");
  }
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  if (parts.empty() || key.back() == '.') parts.push_back("");
  // Walk down by rebinding a handle (reset): assigning to it would change the tree. The last
  // part is assigned through its parent's operator[], which writes into the tree.
  YAML::Node node = root;
  std::string here = "the scene";
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string& p = parts[k];
    const bool last = k + 1 == parts.size();
    if (p.empty()) refuse("the key path has an empty part (two dots in a row?)");
    if (node.IsSequence()) {
      const std::optional<std::size_t> i = list_index(p);
      if (!i) refuse(here + " is a list; index its entries by number, e.g. " + here + ".0");
      if (node.size() == 0) refuse(here + " is an empty list; give its entries in the scene");
      if (*i >= node.size()) {
        refuse(here + " has " + std::to_string(node.size()) + " entries (0 to " +
               std::to_string(node.size() - 1) + "), not " + p);
      }
      if (last) {
        node[*i] = value;
        return;
      }
      node.reset(node[*i]);
    } else if (node.IsScalar()) {
      refuse(here + " is a single value (" + node.Scalar() + "), so it has no '" + p + "'; set " +
             here + " itself");
    } else {  // a mapping, or nothing yet (it becomes a mapping)
      if (last) {
        node[p] = value;
        return;
      }
      if (!node[p].IsDefined() || node[p].IsNull()) node[p] = YAML::Node(YAML::NodeType::Map);
      node.reset(node[p]);
    }
    here = k == 0 ? p : here + "." + p;
  }
}

// simulation.stop.clog: the region is a mesh's bounding box (the mesh name is checked once the
// meshes are read) or an explicit box.
ClogSpec parse_clog(const YamlReader& r) {
  r.allow_only(key_names(clog_keys()));
  ClogSpec c;
  c.where = where(r);
  if (r.has("mesh") == r.has("box")) {
    r.fail("give either mesh: NAME (its bounding box) or box: {min, max} as the region");
  }
  if (r.has("mesh")) {
    c.mesh = r.text("mesh");
  } else {
    const YamlReader box = r.child("box");
    box.allow_only({"min", "max"});
    c.box_min = box.vec3("min");
    c.box_max = box.vec3("max");
    for (int a = 0; a < 3; ++a) {
      if (!(c.box_max[a] > c.box_min[a])) box.fail("max", "each component must exceed min's");
    }
  }
  read_keys(r, clog_keys(), c);
  if (c.residue >= 1.0) r.fail("residue", "is a fraction of the particle mass, below 1");
  if (c.min_discharge >= 1.0) {
    r.fail("min_discharge", "is a fraction of the mass in the region, below 1");
  }
  return c;
}

void check_clog_mesh(const SceneSpec& scene) {
  const auto& stop = scene.simulation.stop;
  if (!stop || !stop->clog || stop->clog->mesh.empty()) return;
  std::string names;
  for (const MeshSpec& m : scene.meshes) {
    if (m.name == stop->clog->mesh) return;
    names += (names.empty() ? "" : ", ") + m.name;
  }
  throw SceneError(stop->clog->where + ": mesh: no mesh named '" + stop->clog->mesh + "' (" +
                   (names.empty() ? std::string("the scene has no meshes") : "meshes: " + names) +
                   "); name a mesh of meshes: or give box: {min, max}");
}

StopSpec parse_stop(const YamlReader& stop) {
  stop.allow_only(key_names(stop_keys()));
  StopSpec spec;
  read_keys(stop, stop_keys(), spec);
  if (stop.has("clog")) spec.clog = parse_clog(stop.child("clog"));
  if (spec.kinetic_energy <= 0.0 && spec.kinetic_energy_per_particle <= 0.0 && !spec.clog) {
    stop.fail(
        "give kinetic_energy (J, total), kinetic_energy_per_particle (J) or clog: {mesh: "
        "NAME}");
  }
  return spec;
}

SimulationSpec parse_simulation(const YamlReader& r) {
  r.allow_only(key_names(simulation_keys()));
  SimulationSpec s;
  if (r.has("time_step") && r.text("time_step") != "auto") s.time_step = r.positive("time_step");
  read_keys(r, simulation_keys(), s);
  if (r.has("stop")) s.stop = parse_stop(r.child("stop"));
  if (s.initial_overlap > 1.0) {
    r.fail("initial_overlap",
           "is a fraction of the smaller radius, at most 1 (deeper overlaps: relax_overlaps)");
  }
  if (r.has("relax_overlaps")) {
    const YamlReader relax = r.child("relax_overlaps");
    relax.allow_only(key_names(relax_keys()));
    RelaxSpec spec;
    read_keys(relax, relax_keys(), spec);
    s.relax_overlaps = spec;
  }
  if (s.max_energy_gain > 0.0 && s.max_energy_gain < 1.0) {
    r.fail("max_energy_gain",
           "must be at least 1 (the kinetic energy may always reach the energy put in), or 0 to "
           "turn the check off");
  }
  return s;
}

Domain parse_domain(const YamlReader& r) {
  r.allow_only(key_names(domain_keys()));
  Domain d;
  d.bounded = true;
  read_keys(r, domain_keys(), d);
  for (int a = 0; a < 3; ++a) {
    if (!(d.max[a] > d.min[a])) r.fail("max", "each component must exceed the one of domain.min");
  }
  return d;
}

SizeDistribution parse_size(const YamlReader& parent) {
  SizeDistribution s;
  const YamlReader r = parent.child("radius");
  if (r.is_scalar()) {
    s.radius = r.as_number();
    if (!(s.radius > 0.0)) r.fail("must be positive, got " + r.node().Scalar());
    return s;
  }
  r.allow_only({"distribution", "min", "max", "mean", "std", "nominal", "basis", "classes"});
  const std::string kind = r.text("distribution");
  if (kind == "sieve") {
    s.kind = SizeDistribution::Kind::kSieve;
    const std::string basis = r.text("basis", s.sieve_by_mass ? "mass" : "number");
    if (basis != "mass" && basis != "number") r.fail("basis", "use mass or number");
    s.sieve_by_mass = basis == "mass";
    const YamlReader classes = r.child("classes");
    classes.expect_sequence();
    double total = 0.0;
    for (std::size_t k = 0; k < classes.size(); ++k) {
      const YamlReader c = classes.at(k);
      c.allow_only({"min_diameter", "max_diameter", "fraction"});
      SizeDistribution::SieveClass sc;
      sc.min = 0.5 * c.positive("min_diameter");
      sc.max = 0.5 * c.positive("max_diameter");
      sc.fraction = c.non_negative("fraction", sc.fraction);
      if (sc.max < sc.min) c.fail("max_diameter", "must not be below min_diameter");
      total += sc.fraction;
      s.sieve.push_back(sc);
    }
    if (s.sieve.empty() || !(total > 0.0))
      classes.fail("give at least one class with a positive fraction");
    return s;
  }
  if (kind == "uniform") {
    s.kind = SizeDistribution::Kind::kUniformRadius;
    s.min = r.positive("min");
    s.max = r.positive("max");
  } else if (kind == "volume_factor") {
    s.kind = SizeDistribution::Kind::kVolumeFactor;
    s.radius = r.positive("nominal");
    s.min = r.positive("min");
    s.max = r.positive("max");
  } else if (kind == "normal" || kind == "lognormal") {
    s.kind =
        kind == "normal" ? SizeDistribution::Kind::kNormal : SizeDistribution::Kind::kLogNormal;
    s.mean = r.positive("mean");
    s.std = r.non_negative("std", s.std);
    s.min = r.positive("min", s.mean * 0.5);
    s.max = r.positive("max", s.mean * 1.5);
  } else {
    r.fail("distribution", "unknown distribution '" + kind +
                               "'; use uniform, volume_factor, normal, lognormal or sieve");
  }
  if (s.max < s.min) r.fail("max", "must not be below min");
  return s;
}

ParticleSourceSpec parse_particle_source(const YamlReader& r, const std::string& scene_dir) {
  ParticleSourceSpec p;
  p.where = where(r);
  if (r.has("csv")) {
    r.allow_only(key_names(particle_csv_keys()));
    p.kind = ParticleSourceSpec::Kind::kCsv;
    const std::filesystem::path csv = r.text("csv");
    p.csv_path =
        csv.is_absolute() ? csv.string() : (std::filesystem::path(scene_dir) / csv).string();
    p.tag = ParticleSourceSpec::kTagFromFile;
    read_keys(r, particle_csv_keys(), p);
    if (!std::filesystem::exists(p.csv_path)) r.fail("csv", "file not found: " + p.csv_path);
  } else if (r.has("box")) {
    r.allow_only(key_names(particle_box_keys()));
    p.kind = ParticleSourceSpec::Kind::kBox;
    const YamlReader box = r.child("box");
    box.allow_only({"min", "max"});
    p.box_min = box.vec3("min");
    p.box_max = box.vec3("max");
    for (int a = 0; a < 3; ++a) {
      if (!(p.box_max[a] > p.box_min[a])) box.fail("max", "each component must exceed box.min");
    }
    const long long count = r.integer("count", -1);
    if (count <= 0) r.fail("count", "a positive particle count is required");
    p.count = static_cast<std::size_t>(count);
    read_keys(r, particle_box_keys(), p);
    p.size = parse_size(r);
    if (r.has("seed")) p.seed = static_cast<std::uint64_t>(r.integer("seed", 1));
    const double r_max = p.size.max_radius();
    for (int a = 0; a < 3; ++a) {
      if (p.box_max[a] - p.box_min[a] < 2.0 * r_max) {
        box.fail("max",
                 "box is thinner than one particle diameter along " + std::string(1, "xyz"[a]));
      }
    }
  } else {
    r.allow_only(key_names(single_particle_keys()));
    p.kind = ParticleSourceSpec::Kind::kSingle;
    read_keys(r, single_particle_keys(), p);
  }
  return p;
}

FactorySceneSpec parse_factory(const YamlReader& r, std::size_t index, std::uint64_t scene_seed) {
  r.allow_only(key_names(factory_keys()));
  FactorySceneSpec f;
  f.where = where(r);
  FactorySpec& s = f.spec;
  s.name = r.text("name", "factory" + std::to_string(index));
  const YamlReader region = r.child("region");
  region.expect_map();
  if (region.has("box")) {
    region.allow_only({"box"});
    const YamlReader box = region.child("box");
    box.allow_only({"min", "max"});
    s.region = FactorySpec::Region::kBox;
    s.min = box.vec3("min");
    s.max = box.vec3("max");
  } else if (region.has("rectangle")) {
    region.allow_only({"rectangle"});
    const YamlReader rect = region.child("rectangle");
    rect.allow_only({"min", "max", "z"});
    s.region = FactorySpec::Region::kRectangle;
    const Vec3 lo = rect.vec3("min"), hi = rect.vec3("max");
    const double z = rect.number("z");
    s.min = {lo.x, lo.y, z};
    s.max = {hi.x, hi.y, z};
  } else if (region.has("disc")) {
    region.allow_only({"disc"});
    const YamlReader disc = region.child("disc");
    disc.allow_only({"centre", "radius"});
    s.region = FactorySpec::Region::kDisc;
    s.centre = disc.vec3("centre");
    s.disc_radius = disc.positive("radius");
  } else {
    region.fail(
        "give one of box: {min, max}, rectangle: {min: [x, y, 0], max: [x, y, 0], z}, disc: "
        "{centre, radius}");
  }
  f.material = r.text("material");
  s.size = parse_size(r);
  const double r_max = s.size.max_radius();
  if (s.region == FactorySpec::Region::kDisc && s.disc_radius < 1.5 * r_max) {
    region.fail(
        "the disc is too small for the particles (radius below 1.5 largest particle radii)");
  }
  if (s.region != FactorySpec::Region::kDisc) {
    for (int a = 0; a < (s.region == FactorySpec::Region::kBox ? 3 : 2); ++a) {
      if (s.max[a] - s.min[a] < 2.0 * r_max) {
        region.fail("the region is thinner than one particle diameter along " +
                    std::string(1, "xyz"[a]));
      }
    }
  }
  const long long count = r.integer("count", static_cast<long long>(s.count));
  read_keys(r, factory_keys(), s);
  if ((count > 0) == (s.mass > 0.0)) r.fail("give either count (particles) or mass (kg)");
  s.count = static_cast<std::size_t>(std::max(0LL, count));
  s.seed = static_cast<std::uint64_t>(
      r.integer("seed", static_cast<long long>(scene_seed * 7919ULL + index)));
  return f;
}

PrescribedMotion parse_motion(const YamlReader& r, const std::string& scene_dir) {
  PrescribedMotion m;
  const std::string type = r.text("type");
  if (type == "translation") {
    r.allow_only(key_names(translation_keys()));
    m.kind = PrescribedMotion::Kind::kTranslation;
    read_keys(r, translation_keys(), m);
  } else if (type == "rotation") {
    r.allow_only(key_names(rotation_keys()));
    m.kind = r.has("velocity") ? PrescribedMotion::Kind::kTranslationRotation
                               : PrescribedMotion::Kind::kRotation;
    m.axis = normalized_or_zero(r.vec3("axis"));
    if (norm(m.axis) == 0.0) r.fail("axis", "must not be the zero vector");
    read_keys(r, rotation_keys(), m);
    if (r.has("rpm")) {
      m.angular_speed = r.number("rpm") * 2.0 * M_PI / 60.0;
    } else {
      m.angular_speed = r.number("angular_speed");
    }
  } else if (type == "rolling") {
    r.allow_only(key_names(rolling_keys()));
    RollingWheelSpec w;
    read_keys(r, rolling_keys(), w);
    if (norm(w.axle) == 0.0) r.fail("axle", "must not be the zero vector");
    m = rolling_wheel(w.velocity, w.axle, w.hub, w.radius, w.slip, w.start_time);
    m.stop_time = w.stop_time;
  } else if (type == "table") {
    r.allow_only({"type", "rows", "csv"});
    m.kind = PrescribedMotion::Kind::kTable;
    // Rows: [t, x, y, z, axis_x, axis_y, axis_z, angle_deg] (orientation as axis and angle).
    std::vector<std::vector<double>> rows;
    if (r.has("rows")) {
      const YamlReader list = r.child("rows");
      list.expect_sequence();
      for (std::size_t k = 0; k < list.size(); ++k) {
        const YamlReader row = list.at(k);
        if (!row.is_sequence() || (row.size() != 4 && row.size() != 8)) {
          row.fail("expected [t, x, y, z] or [t, x, y, z, axis_x, axis_y, axis_z, angle_deg]");
        }
        std::vector<double> v;
        for (std::size_t c = 0; c < row.size(); ++c) v.push_back(row.at(c).as_number());
        rows.push_back(v);
      }
    } else {
      const std::filesystem::path csv = r.text("csv");
      const std::string path =
          csv.is_absolute() ? csv.string() : (std::filesystem::path(scene_dir) / csv).string();
      std::ifstream in(path);
      if (!in) r.fail("csv", "cannot open " + path);
      std::string line;
      std::size_t number = 0;
      while (std::getline(in, line)) {
        ++number;
        if (line.empty() || line[0] == '#' || std::isalpha(static_cast<unsigned char>(line[0])))
          continue;
        std::vector<double> v;
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');) {
          try {
            v.push_back(std::stod(cell));
          } catch (const std::exception&) {
            throw SceneError(path + ":" + std::to_string(number) + ": not a number: '" + cell +
                             "'");
          }
        }
        if (v.size() != 4 && v.size() != 8) {
          throw SceneError(path + ":" + std::to_string(number) +
                           ": expected t,x,y,z[,ax,ay,az,angle_deg]");
        }
        rows.push_back(v);
      }
    }
    for (const auto& v : rows) {
      MotionKeyframe k;
      k.time = v[0];
      k.position = {v[1], v[2], v[3]};
      if (v.size() == 8)
        k.orientation =
            from_axis_angle(normalized_or_zero({v[4], v[5], v[6]}), v[7] * M_PI / 180.0);
      if (!m.table.empty() && !(k.time > m.table.back().time))
        r.fail("times must increase from row to row");
      m.table.push_back(k);
    }
    if (m.table.size() < 2) r.fail("a table needs at least two rows");
  } else {
    r.fail("type", "unknown motion '" + type + "'; use translation, rotation, rolling or table");
  }
  return m;
}

MeshSpec parse_mesh(const YamlReader& r, std::size_t index, const std::string& scene_dir) {
  r.allow_only(key_names(mesh_keys()));
  MeshSpec m;
  m.where = where(r);
  m.name = r.text("name", "mesh" + std::to_string(index));
  if (r.has("stl") == r.has("shape")) r.fail("give either stl: FILE or shape: {kind: ...}");
  if (r.has("stl")) {
    const std::filesystem::path stl = r.text("stl");
    m.stl_path =
        stl.is_absolute() ? stl.string() : (std::filesystem::path(scene_dir) / stl).string();
    if (!std::filesystem::exists(m.stl_path)) r.fail("stl", "file not found: " + m.stl_path);
  } else {
    const YamlReader shape = r.child("shape");
    shape.expect_map();
    m.shape = shape.text("kind");
    for (const auto& [key, value] : shape.entries()) {
      if (key == "kind") continue;
      // A scalar that is not a number is a word (a punch's mapping: equal); whether the shape
      // takes a word there is the mesh builder's to say.
      double number = 0.0;
      if (value.is_scalar() && !YAML::convert<double>::decode(value.node(), number)) {
        m.shape_words.emplace_back(key, value.node().Scalar());
      } else {
        m.shape_params.emplace_back(key, value.as_number());
      }
    }
  }
  read_keys(r, mesh_keys(), m);
  if (r.has("rotate")) {
    const YamlReader rot = r.child("rotate");
    rot.allow_only(key_names(rotate_keys()));
    m.rotate_axis = normalized_or_zero(rot.vec3("axis"));
    if (norm(m.rotate_axis) == 0.0) rot.fail("axis", "must not be the zero vector");
    read_keys(rot, rotate_keys(), m);
  }
  if (r.has("motion")) m.motion = parse_motion(r.child("motion"), scene_dir);
  return m;
}

WallSpec parse_wall(const YamlReader& r) {
  WallSpec w;
  w.where = where(r);
  const std::string type = r.text("type");
  if (type == "plane") {
    r.allow_only({"type", "point", "normal", "material"});
    w.type = WallSpec::Type::kPlane;
    w.point = r.vec3("point");
    w.normal = r.vec3("normal");
    const double length = norm(w.normal);
    if (!(length > 0.0)) r.fail("normal", "must not be the zero vector");
    w.normal = w.normal / length;
  } else if (type == "box") {
    r.allow_only({"type", "min", "max", "material"});
    w.type = WallSpec::Type::kBox;
    w.min = r.vec3("min");
    w.max = r.vec3("max");
    for (int a = 0; a < 3; ++a) {
      if (!(w.max[a] > w.min[a])) r.fail("max", "each component must exceed min");
    }
  } else {
    r.fail("type", "unknown wall type '" + type + "'; use plane or box");
  }
  w.material = r.text("material");
  return w;
}

}  // namespace

void apply_yaml_override(YAML::Node root, const std::string& assignment, const std::string& file) {
  apply_override(std::move(root), assignment, file);
}

namespace {

SceneSpec read_scene(const std::string& text, const std::string& file,
                     const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw SceneError(located_message(file, e.mark.line + 1, "", "YAML syntax error: " + e.msg));
  }
  if (!root.IsMap())
    throw SceneError(file + ": a scene is a YAML mapping (simulation:, materials:, ...)");
  for (const std::string& o : overrides) apply_override(root, o, file);

  SceneSpec scene;
  scene.file = file;
  YAML::Emitter emitter;
  emitter << root;
  scene.resolved = emitter.c_str();
  const std::string scene_dir = std::filesystem::path(file).parent_path().string();

  const YamlReader top(root, "", file);
  top.allow_only({"simulation", "domain", "materials", "interactions", "walls", "meshes",
                  "particles", "factories", "output", "mechanism"});
  scene.simulation = parse_simulation(top.child("simulation"));
  if (top.has("domain")) scene.domain = parse_domain(top.child("domain"));

  const YamlReader materials = top.child("materials");
  materials.expect_map();
  for (const auto& [name, m] : materials.entries()) {
    m.allow_only(key_names(material_keys()));
    Material material;
    material.name = name;
    read_keys(m, material_keys(), material);
    if (material.poisson <= -1.0 || material.poisson >= 0.5) {
      m.fail("poisson", "must lie in (-1, 0.5)");
    }
    scene.materials.push_back(material);
  }
  if (scene.materials.empty()) materials.fail("define at least one material");

  const YamlReader interactions = top.child("interactions");
  interactions.expect_sequence();
  for (std::size_t k = 0; k < interactions.size(); ++k) {
    const YamlReader r = interactions.at(k);
    r.allow_only(key_names(interaction_keys()));
    InteractionSpec spec;
    spec.line = r.line();
    const YamlReader names = r.child("materials");
    if (!names.is_sequence() || names.size() != 2) names.fail("expected two material names [a, b]");
    spec.material_a = names.at(0).as_text();
    spec.material_b = names.at(1).as_text();
    read_keys(r, interaction_keys(), spec.values);
    if (spec.values.restitution > 1.0) r.fail("restitution", "must lie in (0, 1]");
    scene.interactions.push_back(spec);
  }

  if (top.has("walls")) {
    const YamlReader walls = top.child("walls");
    walls.expect_sequence();
    for (std::size_t k = 0; k < walls.size(); ++k) scene.walls.push_back(parse_wall(walls.at(k)));
  }

  if (top.has("particles")) {
    const YamlReader particles = top.child("particles");
    particles.expect_sequence();
    for (std::size_t k = 0; k < particles.size(); ++k) {
      const YamlReader r = particles.at(k);
      r.expect_map();
      scene.particles.push_back(parse_particle_source(r, scene_dir));
    }
  }
  if (top.has("meshes")) {
    const YamlReader meshes = top.child("meshes");
    meshes.expect_sequence();
    for (std::size_t k = 0; k < meshes.size(); ++k) {
      scene.meshes.push_back(parse_mesh(meshes.at(k), k, scene_dir));
    }
  }
  check_clog_mesh(scene);
  if (top.has("mechanism")) {
    scene.mechanism = parse_mechanism(top.child("mechanism"), scene_dir, scene.meshes);
  }
  if (top.has("factories")) {
    const YamlReader factories = top.child("factories");
    factories.expect_sequence();
    for (std::size_t k = 0; k < factories.size(); ++k) {
      scene.factories.push_back(parse_factory(factories.at(k), k, scene.simulation.seed));
    }
  }
  if (scene.particles.empty() && scene.factories.empty()) {
    top.fail("particles", "the scene has no particles: give particles: or factories:");
  }

  if (top.has("output")) {
    const YamlReader out = top.child("output");
    out.allow_only(key_names(output_keys()));
    read_keys(out, output_keys(), scene.output);
    if (out.has("section")) {
      const YamlReader sec = out.child("section");
      sec.allow_only(key_names(section_keys()));
      SectionSpec section;
      read_keys(sec, section_keys(), section);
      for (int a = 0; a < 3; ++a) {
        if (!(section.max[a] > section.min[a])) sec.fail("max", "each component must exceed min's");
      }
      scene.output.section = section;
    }
  }
  return scene;
}

}  // namespace

SceneSpec parse_scene(const std::string& text, const std::string& file,
                      const std::vector<std::string>& overrides) {
  try {
    return read_scene(text, file, overrides);
  } catch (const YAML::Exception& e) {
    throw_yaml_error(e, file);
  }
}

SceneSpec load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw SceneError(path + ": cannot open the scene file (check the path)");
  std::stringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path, overrides);
}

}  // namespace clod
