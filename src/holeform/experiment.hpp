#pragma once
// A hole-forming experiment file (scenes/holeform/*.yaml, docs/holeform.md): the bed scene,
// the devices to compare, the seeder and its jaw, what to write and how to measure.
#include <optional>
#include <string>
#include <vector>

#include "holeform/devices.hpp"
#include "holeform/seeder.hpp"

namespace clod {

struct HoleformAnalysis {
  double displacement_threshold = 0.003;         ///< m: a particle moved more is "disturbed"
  double jaw_open_angle = 0.017453292519943295;  ///< rad (1 deg): the jaw counts as open above it
};

struct HoleformOutput {
  double forces_interval = 0.002;     ///< s between forces.csv rows
  double section_interval = 0.01;     ///< s between section.csv frames
  double section_half_width = 0.005;  ///< m, about the hole's centre plane y = y_hole
  bool vtk = true;                    ///< first and last state of every pass as VTK
  double vtk_interval = 0.0;          ///< s between VTK frames for an animation; 0 = none
};

/// The soil bin, when the experiment resizes the bed scene's (docs/holeform.md): the bed scene's
/// box wall and its factories' regions are stretched to it and the factories' amounts scaled
/// by the volume, so each layer keeps its density and its share of the depth.
struct HoleformBin {
  std::optional<double> length;  ///< m, along x (travel); unset: the bed scene's
  std::optional<double> width;   ///< m, along y; unset: the bed scene's
  std::optional<double> depth;   ///< m of soil; unset: the bed scene's (scene_depth)
  double scene_depth = 0.050;    ///< m: the soil depth the bed scene is built for
  bool resizes() const { return length || width || depth; }
};

struct HoleformExperiment {
  std::string file;       ///< the experiment file
  std::string bed_scene;  ///< resolved path of the scene that builds the bed
  HoleformBin bin;
  /// As listed in devices:, or (without it) the study's square, cone and bionic in their default
  /// readings; load_holeform_experiment fills it.
  std::vector<HoleformDevice> devices;
  SeederParams seeder;
  HoleformAnalysis analysis;
  HoleformOutput output;
  int threads = 0;     ///< per pass; 0 = all cores
  int replicates = 1;  ///< beds (seeds) each device passes; metrics as mean ± sd
};

/// Reads and checks an experiment file; throws SceneError naming file:line and key.
HoleformExperiment load_holeform_experiment(const std::string& path,
                                            const std::vector<std::string>& overrides = {});

/// The device called `name`; throws SceneError (prefixed by `where`) listing the experiment's.
const HoleformDevice& find_device(const HoleformExperiment& x, const std::string& name,
                                  const std::string& where);

}  // namespace clod
