#pragma once
// The bed scene resized to the experiment's bin (`bin: {length, width, depth}`,
// docs/holeform.md), so that the bin's size is a key of the experiment rather than numbers
// spread over a bed scene's walls and factories.
#include <string>

#include "holeform/experiment.hpp"

namespace clod {

/// The YAML text of `bed_scene` with its soil bin resized to `bin`: the box wall's x and y
/// extents become length and width (from its min corner), and its height and every factory's
/// box region are stretched by the same factors about the box's min corner (the depth factor
/// being depth / scene_depth); each factory's count, mass or rate is multiplied by the volume
/// factor, so every layer keeps its packing and its share of the depth. Throws SceneError
/// naming the bed scene and `experiment_file` for a bed this cannot resize: no single box wall,
/// a domain, meshes, particles, or a factory region other than a box.
std::string resized_bed_scene(const std::string& bed_scene, const HoleformBin& bin,
                              const std::string& experiment_file);

}  // namespace clod
