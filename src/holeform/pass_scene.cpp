#include "holeform/pass_scene.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <variant>

#include "io/scene_error.hpp"
#include "io/scene_spec.hpp"

namespace clod {

namespace {

YAML::Node seq(const Vec3& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  n.SetStyle(YAML::EmitterStyle::Flow);
  n.push_back(v.x);
  n.push_back(v.y);
  n.push_back(v.z);
  return n;
}

}  // namespace

BedInfo describe_bed(const std::string& bed_scene, const std::string& bed_csv) {
  const SceneSpec scene = load_scene(bed_scene);
  BedInfo b;
  b.scene_file = bed_scene;
  b.csv = std::filesystem::absolute(bed_csv).lexically_normal().string();
  bool found = false;
  for (const WallSpec& w : scene.walls) {
    if (w.type == WallSpec::Type::kBox) {
      b.bin_min = w.min;
      b.bin_max = w.max;
      b.tool_material = w.material;
      found = true;
      break;
    }
  }
  if (!found) {
    throw SceneError(bed_scene +
                     ": walls: the bed scene needs a box wall (the soil bin) for hole forming");
  }
  return b;
}

std::string pass_scene_yaml(const HoleformExperiment& x, const BedInfo& bed,
                            const HoleformDevice& device, const SeederParams& p,
                            const SeederLayout& layout, const std::string& mjcf_file,
                            const std::string& scene_dir) {
  const YAML::Node source = YAML::LoadFile(bed.scene_file);
  YAML::Node root;
  YAML::Node sim;
  const YAML::Node bed_sim = source["simulation"];
  // The checks' limits too: a bed that needed a larger initial_overlap starts each pass with the
  // same overlaps. Not relax_overlaps: a pass starts from the settled bed.
  for (const char* key :
       {"time_step", "rayleigh_fraction", "allow_large_time_step", "gravity", "seed", "skin",
        "sort_every", "initial_overlap", "max_step_motion", "max_energy_gain"}) {
    if (bed_sim[key]) sim[key] = bed_sim[key];
  }
  sim["end_time"] = layout.end_time - layout.start_time;
  root["simulation"] = sim;
  if (source["domain"]) root["domain"] = source["domain"];
  root["materials"] = source["materials"];
  root["interactions"] = source["interactions"];
  root["walls"] = source["walls"];

  YAML::Node meshes(YAML::NodeType::Sequence);
  YAML::Node bodies;
  for (int k = 0; k < p.punches; ++k) {
    const std::string suffix = std::to_string(k);
    const MountPlacement pm = punch_mount(p, layout, k);
    YAML::Node punch;
    punch["name"] = "punch" + suffix;
    if (p.jaw.model == JawModel::half) {
      punch["stl"] = kPassFixedHalfStl;  // the half that does not move: split_duckbill
    } else if (device.punch) {
      // Every parameter, defaults included, so the pass scene records the reading it ran.
      punch["shape"]["kind"] = std::string("punch-") + punch_kind_name(device.punch->kind);
      for (const auto& [key, value] : punch_parameters(*device.punch)) {
        if (const double* v = std::get_if<double>(&value))
          punch["shape"][key] = *v;
        else
          punch["shape"][key] = std::get<std::string>(value);
      }
    } else {
      punch["stl"] = kPassPunchStl;
    }
    punch["material"] = bed.tool_material;
    punch["rotate"]["axis"] = seq({0, 1, 0});
    punch["rotate"]["angle_deg"] = pm.angle_deg;
    punch["translate"] = seq(pm.translation);
    punch["reference_point"] = seq(layout.hub_at_start);  // torques about the axle
    meshes.push_back(punch);
    bodies[("punch" + suffix).c_str()] = "wheel";

    const MountPlacement jm = jaw_mount(p, layout, k);
    YAML::Node jaw;
    jaw["name"] = "jaw" + suffix;
    if (p.jaw.model == JawModel::half) {
      jaw["stl"] = kPassJawHalfStl;
    } else {
      jaw["shape"]["kind"] = "jaw";
      jaw["shape"]["length"] = p.jaw.length;
      jaw["shape"]["width"] = p.punch_thickness;
      jaw["shape"]["thickness"] = p.jaw.thickness;
      jaw["shape"]["heel"] = p.jaw.heel;
    }
    jaw["material"] = bed.tool_material;
    jaw["rotate"]["axis"] = seq({0, 1, 0});
    jaw["rotate"]["angle_deg"] = jm.angle_deg;
    jaw["translate"] = seq(jm.translation);
    jaw["reference_point"] = seq(jm.translation);  // torques about the hinge
    meshes.push_back(jaw);
    bodies[("jaw" + suffix).c_str()] = "jaw" + suffix;
  }
  root["meshes"] = meshes;

  YAML::Node mechanism;
  mechanism["mjcf"] = mjcf_file;
  mechanism["coupling_interval"] = p.coupling_interval;
  mechanism["bodies"] = bodies;
  YAML::Node travel, spin;
  travel["joint"] = "travel";
  travel["rate"] = p.forward_speed;
  spin["joint"] = "spin";
  spin["rate"] = layout.omega;
  mechanism["drives"].push_back(travel);
  mechanism["drives"].push_back(spin);
  root["mechanism"] = mechanism;

  YAML::Node particles;
  // Relative to the folder the scene is written in, so that a run folder can be moved whole.
  particles["csv"] = scene_dir.empty()
                         ? bed.csv
                         : std::filesystem::relative(std::filesystem::absolute(bed.csv),
                                                     std::filesystem::absolute(scene_dir))
                               .generic_string();
  root["particles"].push_back(particles);

  YAML::Node out;
  out["interval"] = 0.0;  // particles.csv: the bed before and after
  out["particles_csv"] = true;
  out["vtk"] = x.output.vtk;
  if (x.output.vtk && x.output.vtk_interval > 0.0) out["vtk_interval"] = x.output.vtk_interval;
  out["forces_interval"] = x.output.forces_interval;
  const double hw = x.output.section_half_width;
  out["section"]["min"] = seq({bed.bin_min.x, layout.hole_centre.y - hw, bed.bin_min.z - 0.01});
  out["section"]["max"] = seq({bed.bin_max.x, layout.hole_centre.y + hw, bed.bin_max.z});
  out["section"]["interval"] = x.output.section_interval;
  root["output"] = out;

  YAML::Emitter e;
  e << root;
  return std::string("# Pass of the ") + device.name + " hole seeder over the bed of " +
         bed.scene_file + ", written by clod holeform from " + x.file +
         ".\n# t = 0 here is t = " + std::to_string(layout.start_time) +
         " s on the study's clock.\n" + e.c_str() + "\n";
}

std::string blank_scene_yaml(const std::string& pass_yaml) {
  YAML::Node root = YAML::Load(pass_yaml);
  root.remove("meshes");
  root.remove("mechanism");
  YAML::Node out = root["output"];
  out.remove("section");
  out.remove("forces_interval");
  out.remove("vtk_interval");
  out["vtk"] = false;
  out["forces_csv"] = false;
  YAML::Emitter e;
  e << root;
  return std::string(
             "# Blank pass, written by clod holeform: the bed of a pass, run as long without the "
             "seeder,\n# so that the bed's own creep can be told from the tool's disturbance.\n") +
         e.c_str() + "\n";
}

}  // namespace clod
