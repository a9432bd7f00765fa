#pragma once
// Measures of a hole-forming pass over a layered soil bed (the study's Section 3.2), from plain
// data: the bed before and after (matched by particle id), time series of forces and of the
// jaw angle. No files. docs/holeform.md explains every definition and its default.
//
// Frame: the seeder travels along +x; z is up; the bed surface is horizontal.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "math/vec3.hpp"

namespace clod {

struct BedParticle {
  std::int64_t id = 0;
  Vec3 position, velocity;
  double radius = 0.0;
  int tag = 0;  ///< layer: 0 lower, 1 middle, 2 upper (the bed scenes' factory tags)
};

/// The first time a series rises above `threshold` and the first time after that it falls
/// back below it (linear interpolation between samples); empty if it never does.
struct Crossing {
  std::optional<double> up, down;
};
Crossing find_crossings(const std::vector<double>& time, const std::vector<double>& value,
                        double threshold);

struct PeakValue {
  double value = 0.0, time = 0.0;
};
/// Largest value of a series and when it occurs (the first time, if it repeats).
PeakValue find_peak(const std::vector<double>& time, const std::vector<double>& value);

/// Bed surface height: the median over the occupied cells of a grid (cell = 2 mean diameters)
/// of the highest particle top in each cell.
double bed_surface_height(const std::vector<BedParticle>& bed);

struct ZoneExtent {
  double length = 0.0, width_or_depth = 0.0, area = 0.0;      ///< m, m, m^2
  double min_a = 0.0, max_a = 0.0, min_b = 0.0, max_b = 0.0;  ///< extent in the view's axes
};

struct DisturbanceMetrics {
  double threshold = 0.0;             ///< displacement above which a particle counts (m)
  std::size_t displaced = 0;          ///< particles moved more than the threshold
  ZoneExtent top;                     ///< x-y view: length along x, width along y
  ZoneExtent side;                    ///< x-z view: length along x, depth below the surface
  std::vector<std::int64_t> ids;      ///< the displaced particles
  std::size_t upper_into_lower = 0;   ///< upper-layer particles that ended in the lower layer
  std::size_t middle_into_lower = 0;  ///< middle-layer particles that ended in the lower layer
  double lower_layer_top = 0.0;       ///< the interface height used for that (m)
};

/// Compares before and after (same ids). Areas are the occupied cells of a grid of one mean
/// diameter in the view's plane (the study's clipped views), extents from those cells.
DisturbanceMetrics measure_disturbance(const std::vector<BedParticle>& before,
                                       const std::vector<BedParticle>& after, double threshold);

/// How much a bed moves on its own: the median and 90th percentile of the displacement from
/// `before` to `after` (m) and the fraction of particles moved more than `threshold`.
struct BedCreep {
  double median = 0.0, p90 = 0.0, fraction_over = 0.0;
};
BedCreep measure_creep(const std::vector<BedParticle>& before,
                       const std::vector<BedParticle>& after, double threshold);

struct SurfaceMetrics {
  double surface = 0.0;  ///< original surface height (m)
  // The hole: cells whose surface lies more than one mean diameter below the original, in
  // the connected patch around the hole centre.
  double hole_length = 0.0, hole_width = 0.0, hole_depth = 0.0;
  double hole_min_x = 0.0, hole_max_x = 0.0;
  double hole_min_y = 0.0, hole_max_y = 0.0;
  // The ridge behind the hole (towards -x, where the sweeping tip throws the soil): highest
  // rise above the original surface and the length along x over which the surface stands
  // more than half a mean diameter above it, within the hole's width.
  double ridge_height = 0.0, ridge_length = 0.0;
};

/// Surface after the pass against the original surface; hole_centre = where the punch went in.
/// Particles of `after` wholly above the original surface and moving faster than rest_speed
/// are not part of the surface: soil stuck to the tool or in flight when the run ends would
/// otherwise count as a ridge (soil still settling in the bed does count).
SurfaceMetrics measure_surface(const std::vector<BedParticle>& before,
                               const std::vector<BedParticle>& after, const Vec3& hole_centre,
                               double rest_speed = 0.05);

/// Largest particle speed among `particles` (m/s).
double max_speed(const std::vector<BedParticle>& particles);

/// The soil's speeds split at the original surface: the particles in the bed (their bottom at or
/// below `surface`) and those wholly above it, stuck to the tool or in flight, whose speed is the
/// tool's or a throw's rather than the soil's flow.
struct SpeedSplit {
  double in_bed = 0.0;          ///< max speed in the bed (m/s)
  double above_surface = 0.0;   ///< max speed of the particles wholly above the surface (m/s)
  std::size_t above_count = 0;  ///< how many of those
};
SpeedSplit speeds_by_surface(const std::vector<BedParticle>& particles, double surface);

/// What the particles of a bed fill: from the lowest particle bottom to the highest top, and
/// the same sideways (the bin's inside, as far as the bed reaches).
struct BedExtent {
  Vec3 min, max;
};
BedExtent bed_extent(const std::vector<BedParticle>& bed);

/// A box [min, max] that a zone spans (x, y, and its lowest z; its top is the surface).
struct ZoneBox {
  double min_x = 0.0, max_x = 0.0, min_y = 0.0, max_y = 0.0, min_z = 0.0;
};

/// The bin's boundaries that a zone comes within `margin` of: "floor", "end wall -x",
/// "end wall +x", "side wall -y", "side wall +y" (the bin confines what happens there, so a
/// measure of that zone is the bin's as much as the device's).
std::vector<std::string> boundaries_reached(const ZoneBox& zone, const BedExtent& bed,
                                            double margin);

/// The disturbed zone (from its top and side views) and the hole as boxes.
ZoneBox disturbed_box(const DisturbanceMetrics& d);
ZoneBox hole_box(const SurfaceMetrics& s);

}  // namespace clod
