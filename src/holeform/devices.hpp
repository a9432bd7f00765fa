#pragma once
// The devices a hole-forming experiment compares (`devices:` in the experiment file,
// docs/holeform.md): the study's three punches, each with the parameters of its reading
// (geometry/punch_spec), or a user's punch from an STL file. Every device is kept as its mesh
// in the punch frame (root centre at the origin, tip towards −z, soil-contact face towards −x)
// so that the seeder mounts them all alike and its dimensions come from the device itself.
#include <optional>
#include <string>
#include <vector>

#include "geometry/punch_spec.hpp"
#include "geometry/triangle_mesh.hpp"
#include "holeform/seeder.hpp"

namespace clod {

struct HoleformDevice {
  std::string name;                ///< label and output folder (DIR/NAME)
  std::optional<PunchSpec> punch;  ///< a generated punch; empty for an STL device
  std::string stl;                 ///< resolved path of the STL file; empty for a generated one
  double stl_scale = 1.0;          ///< STL coordinates × scale = metres
  std::string study;  ///< the study's device it is compared with (square, cone, bionic) or ""
  TriangleMesh mesh;  ///< in the punch frame (metres), closed and outward-oriented
};

/// A generated device: the study's kind with the experiment's envelope (seeder.punch_length,
/// punch_width, punch_thickness); parameters are set on it afterwards.
HoleformDevice generated_device(const std::string& name, PunchKind kind,
                                const SeederParams& seeder);

/// Makes the device's mesh: generates the punch, or reads the STL file and places it by its
/// bounding box (highest point at z = 0, centred on the axis in x and y). Throws
/// std::invalid_argument (generator), StlError (file) or std::runtime_error naming what makes
/// the mesh unusable (not closed and outward-oriented, with the check's reason).
void make_device_mesh(HoleformDevice& device);

/// The seeder with the device's own punch envelope (length, width, thickness from the mesh's
/// bounding box), so that the root sits where this punch's tip reaches the tip radius and the
/// jaw hangs beside this punch's +x edge.
SeederParams seeder_for_device(const SeederParams& seeder, const HoleformDevice& device);

/// A name usable as a folder: letters, digits, '-', '_', '.', not starting with '.', and not one
/// of the experiment folder's own entries (bed, blank, figures, sensitivity, replicate-K).
bool valid_device_name(const std::string& name);

}  // namespace clod
