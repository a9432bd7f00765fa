#pragma once
// The scene of one pass of the seeder over a bed, written from the bed's own scene (its
// materials, interactions, walls and domain, so every device meets the same soil) plus the
// punches, the jaws and the mechanism. The pass scene's t = 0 is the layout's start_time on
// the study's clock.
#include <string>

#include "holeform/experiment.hpp"
#include "holeform/seeder.hpp"
#include "math/vec3.hpp"

namespace clod {

struct BedInfo {
  std::string scene_file;  ///< the bed scene
  std::string csv;         ///< absolute path of the settled bed (particles.csv)
  Vec3 bin_min, bin_max;   ///< the soil bin (the bed scene's box wall)
  std::string tool_material;
  double surface = 0.0;  ///< bed surface height (m)
};

/// Reads the bed scene for the bin and the tool material. Throws SceneError naming the scene
/// if it has no box wall.
BedInfo describe_bed(const std::string& bed_scene, const std::string& bed_csv);

/// The file name, in the pass folder, of an STL device's punch as the pass scene reads it (the
/// device's mesh in the punch frame, written by clod holeform beside pass.yaml).
inline constexpr const char* kPassPunchStl = "punch.stl";
/// With seeder.jaw.model: half, the punch's two halves (split_duckbill), written the same way:
/// the fixed half in the punch frame, the jaw in its own frame (hinge at the origin).
inline constexpr const char* kPassFixedHalfStl = "punch-fixed.stl";
inline constexpr const char* kPassJawHalfStl = "jaw.stl";

/// YAML text of the pass scene for one device, on the seeder `seeder` (the experiment's, with
/// the device's envelope: seeder_for_device) laid out as `layout`; `mjcf_file` is written beside
/// it. A generated punch is written as a shape with every parameter of its reading; an STL
/// device as `stl: punch.stl` (kPassPunchStl). The bed's particles file is written relative to
/// `scene_dir`, the folder the scene goes in (absolute if that is empty), so that the experiment
/// folder can be moved.
std::string pass_scene_yaml(const HoleformExperiment& x, const BedInfo& bed,
                            const HoleformDevice& device, const SeederParams& seeder,
                            const SeederLayout& layout, const std::string& mjcf_file,
                            const std::string& scene_dir = {});

/// The blank pass of a pass scene: the same bed, walls, time step and duration without the
/// seeder (no meshes, no mechanism), writing the bed before and after only. A bed that is not
/// at rest creeps during a pass; the blank's end state is where the soil would be without the
/// tool, the reference the disturbance is measured from.
std::string blank_scene_yaml(const std::string& pass_yaml);

}  // namespace clod
