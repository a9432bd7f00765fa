#pragma once
// Synthetic piles of known shape for the repose-angle tests: spheres of a dense random bed or
// of a lattice, kept where they lie wholly under a given surface h(x, y) above a plate at
// z = 0 (the pile is carved out of the bed). Deterministic for a given seed.
#include <functional>
#include <vector>

#include "analysis/repose_angle.hpp"

namespace clod::test {

/// Height of the pile surface above the plate at (x, y) [m]; <= 0 outside the pile.
using Surface = std::function<double(double x, double y)>;

struct PackingSpec {
  double radius = 1e-3;        ///< nominal radius [m]
  double volume_spread = 0.0;  ///< particle volumes uniform in (1 +- spread) of the nominal
  double cx = 0.0, cy = 0.0;   ///< centre of the box the spheres are drawn in
  double half_extent = 0.05;   ///< box half-width in x and y [m]
  double max_height = 0.05;    ///< box height [m]
  unsigned seed = 1;
};

/// A dense random bed (52 % solid, overlaps below 3 % of the radius) filling the box, carved:
/// the spheres wholly under the surface. The bed is made once per (radius, spread, box, seed)
/// and reused, centred on (cx, cy).
std::vector<PileSphere> random_packing(const Surface& surface, const PackingSpec& spec);

/// Face-centred cubic lattice of touching spheres, turned by rotation_deg about z, under the
/// surface (74 % solid in the bulk; the surface is a staircase of lattice sites).
std::vector<PileSphere> lattice_packing(const Surface& surface, const PackingSpec& spec,
                                        double rotation_deg);

constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// Cone of the given angle with its apex height, axis at (cx, cy).
Surface cone(double angle_deg, double height, double cx = 0.0, double cy = 0.0);
/// Square pyramid with faces normal to +-x and +-y at the given face angle.
Surface pyramid(double face_angle_deg, double height);
/// Two half-cones sharing the apex: angle_plus_x for x >= 0, angle_minus_x for x < 0.
Surface asymmetric_cone(double angle_plus_x_deg, double angle_minus_x_deg, double height);
/// A cone whose top is cut flat at plateau_height.
Surface truncated_cone(double angle_deg, double height, double plateau_height);
/// A cone with a rounded apex (a parabolic cap over the top round_height) and a concave foot
/// that runs out exponentially below foot_height onto the plate.
Surface rounded_cone(double angle_deg, double height, double round_height, double foot_height);
/// A cone with smooth random bumps of the given amplitude (a sum of plane waves).
Surface bumpy_cone(double angle_deg, double height, double amplitude, unsigned seed);

}  // namespace clod::test
