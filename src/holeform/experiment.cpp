#include "holeform/experiment.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/scene_error.hpp"
#include "io/yaml_reader.hpp"

namespace clod {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

void read_jaw(const YamlReader& r, JawParams& j) {
  r.allow_only({"length", "thickness", "heel", "clearance", "stiffness", "pretension", "damping",
                "opening_limit_deg", "density"});
  j.length = r.positive("length", j.length);
  j.thickness = r.positive("thickness", j.thickness);
  j.heel = r.positive("heel", j.heel);
  j.clearance = r.non_negative("clearance", j.clearance);
  j.stiffness = r.positive("stiffness", j.stiffness);
  j.pretension = r.non_negative("pretension", j.pretension);
  j.damping = r.non_negative("damping", j.damping);
  j.opening_limit = r.positive("opening_limit_deg", j.opening_limit / kDeg) * kDeg;
  j.density = r.positive("density", j.density);
  if (j.opening_limit >= 90.0 * kDeg) r.fail("opening_limit_deg", "must be below 90");
}

void read_seeder(const YamlReader& r, SeederParams& s) {
  r.allow_only({"tip_radius", "insertion_depth", "forward_speed", "slip", "bottom_time",
                "inclination_deg", "punches", "lead_time", "after_exit", "wheel_mass",
                "coupling_interval", "mbd_time_step", "punch_length", "punch_width",
                "punch_thickness", "jaw"});
  s.tip_radius = r.positive("tip_radius", s.tip_radius);
  s.insertion_depth = r.positive("insertion_depth", s.insertion_depth);
  s.forward_speed = r.positive("forward_speed", s.forward_speed);
  s.slip = r.number("slip", s.slip);
  s.bottom_time = r.positive("bottom_time", s.bottom_time);
  s.inclination = r.positive("inclination_deg", s.inclination / kDeg) * kDeg;
  s.punches = static_cast<int>(r.integer("punches", s.punches, -1000, 100));
  if (s.punches < 1) r.fail("punches", "must be >= 1");
  s.lead_time = r.non_negative("lead_time", s.lead_time);
  s.after_exit = r.non_negative("after_exit", s.after_exit);
  s.wheel_mass = r.positive("wheel_mass", s.wheel_mass);
  s.coupling_interval = r.positive("coupling_interval", s.coupling_interval);
  s.mbd_time_step = r.positive("mbd_time_step", s.mbd_time_step);
  s.punch_length = r.positive("punch_length", s.punch_length);
  s.punch_width = r.positive("punch_width", s.punch_width);
  s.punch_thickness = r.positive("punch_thickness", s.punch_thickness);
  if (s.insertion_depth >= s.punch_length) {
    r.fail("insertion_depth", "must be less than punch_length (the root stays out of the soil)");
  }
  if (r.has("jaw")) read_jaw(r.child("jaw"), s.jaw);
}

}  // namespace

std::string punch_shape_of(const std::string& device, const std::string& where) {
  if (device == "square" || device == "cone" || device == "bionic") return "punch-" + device;
  throw SceneError(where + ": unknown device '" + device + "'; use square, cone or bionic");
}

HoleformExperiment load_holeform_experiment(const std::string& path,
                                            const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw SceneError(path + ": cannot open the experiment file (check the path)");
  std::stringstream text;
  text << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::ParserException& e) {
    throw SceneError(located_message(path, e.mark.line + 1, "", "YAML syntax error: " + e.msg));
  }
  if (!root.IsMap()) throw SceneError(path + ": an experiment is a YAML mapping (bed:, seeder:)");
  for (const std::string& o : overrides) apply_yaml_override(root, o, path);

  HoleformExperiment x;
  x.file = path;
  const YamlReader top(root, "", path);
  top.allow_only({"bed", "devices", "seeder", "analysis", "output", "threads"});
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  x.bed_scene = (dir / top.text("bed")).lexically_normal().string();
  if (!std::filesystem::exists(x.bed_scene)) {
    top.fail("bed", "no scene file " + x.bed_scene + " (relative to the experiment file)");
  }
  if (top.has("devices")) {
    const YamlReader d = top.child("devices");
    d.expect_sequence();
    x.devices.clear();
    for (std::size_t k = 0; k < d.size(); ++k) {
      const std::string name = d.node()[k].as<std::string>();
      punch_shape_of(name, path + ":" + std::to_string(d.line()) + ": devices");
      x.devices.push_back(name);
    }
  }
  if (top.has("seeder")) read_seeder(top.child("seeder"), x.seeder);
  if (top.has("analysis")) {
    const YamlReader a = top.child("analysis");
    a.allow_only({"displacement_threshold", "jaw_open_angle_deg"});
    x.analysis.displacement_threshold =
        a.positive("displacement_threshold", x.analysis.displacement_threshold);
    x.analysis.jaw_open_angle =
        a.positive("jaw_open_angle_deg", x.analysis.jaw_open_angle / kDeg) * kDeg;
  }
  if (top.has("output")) {
    const YamlReader o = top.child("output");
    o.allow_only({"forces_interval", "section_interval", "section_half_width", "vtk"});
    x.output.forces_interval = o.positive("forces_interval", x.output.forces_interval);
    x.output.section_interval = o.positive("section_interval", x.output.section_interval);
    x.output.section_half_width = o.positive("section_half_width", x.output.section_half_width);
    x.output.vtk = o.boolean("vtk", x.output.vtk);
  }
  x.threads = static_cast<int>(top.integer("threads", 0, 0, 4096));
  return x;
}

}  // namespace clod
