#pragma once
// Bulk density of a settled bed, as a ring knife measures it in the field (the study's 1.37
// g/cm^3, Section 2.3): the mass of soil in a sample volume divided by that volume. The sample is
// a horizontal slab [floor, floor + depth] over a rectangle kept away from the side walls; each
// sphere whose centre lies over the rectangle contributes the part of its mass inside the slab
// (exact sphere-slab intersection), so the uneven surface and the floor's half-spheres do not
// bias it. Plain data, no files: `clod density` and `clod holeform` call it.
#include <optional>
#include <vector>

#include "math/vec3.hpp"

namespace clod {

struct DensitySphere {
  Vec3 centre;
  double radius = 0.0;   ///< m
  double density = 0.0;  ///< particle (solid) density, kg/m^3
};

struct BulkDensityOptions {
  /// Horizontal margin from the bed's extent to the sample (m); default 5 mean diameters, or a
  /// fifth of the bed's narrower side if that is less.
  std::optional<double> margin;
  /// Floor of the slab (m); default the lowest sphere bottom.
  std::optional<double> floor;
  /// Sample depth as a fraction of the bed's surface height above the floor (the surface is the
  /// median of the column tops, columns two mean diameters wide), so that the slab stays below
  /// the surface everywhere but a hole.
  double depth_fraction = 0.8;
};

struct BulkDensity {
  double bulk_density = 0.0;        ///< kg/m^3: mass in the slab / slab volume
  double solid_fraction = 0.0;      ///< solid volume in the slab / slab volume
  double particle_density = 0.0;    ///< mass-weighted mean of the spheres' density, kg/m^3
  double surface_height = 0.0;      ///< median column top above the floor (m)
  double floor = 0.0, depth = 0.0;  ///< the slab (m)
  Vec3 sample_min, sample_max;      ///< the slab's box (m)
  std::size_t spheres = 0;          ///< spheres over the sample rectangle
};

/// Throws std::invalid_argument when the bed is empty or too small for the margin.
BulkDensity measure_bulk_density(const std::vector<DensitySphere>& spheres,
                                 const BulkDensityOptions& options = {});

/// Fraction of a sphere's volume below the plane z = height (0 to 1).
double sphere_fraction_below(double centre_z, double radius, double height);

}  // namespace clod
