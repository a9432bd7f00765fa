#pragma once
// Angle of repose of a settled pile of spheres on a horizontal plate, measured the way the
// reference study does with its inclinometer (Section 2.5) and EDEM's protractor (Section 2.7):
// in several azimuthal directions around the pile, each flank's slope, then their mean and
// spread. Plain data in, plain data out; no files (see docs/repose.md for the method).
//
// Method, in order:
//  1. The pile is the largest group of particles linked by contact (gap <= link_gap): particles
//     that bounced away, lie alone on the plate or fly are not part of it and are ignored.
//  2. Plate height: given, or the lowest particle bottom of the pile. Pile height H: the highest
//     particle top above the plate.
//  3. Axis (x0, y0): given, or the x-y centroid of the pile particles whose top lies in the upper
//     apex_fraction of H. The upper part follows the apex even when the flanks differ, where the
//     centroid of the whole pile moves towards the flatter side.
//  4. For each of N directions (azimuth first_azimuth + k 360/N): a vertical cut through the axis,
//     i.e. the particles whose centre lies ahead of the axis and within strip_half_width of the
//     ray. A cut of constant width (not an angular sector, whose width grows with the radius)
//     is what a protractor laid on the flank sees, gives every radial bin about the same number
//     of particles (so the highest one is equally close to the surface everywhere), and does
//     not flatten a planar face as a sector does (by the cosine of its half-angle).
//  5. Surface profile h(r): r is a particle's horizontal distance from the axis, which maps the
//     particles beside the cut plane exactly onto the profile of a conical pile; in radial bins
//     of bin_width, the highest particle top, placed at that particle's own r (no quantisation
//     to the bin centre).
//  6. Straight line h = a + b r fitted to the flank: the points between fit_low H and fit_high H
//     (20 % and 80 % by default). Above 80 % the apex is rounded by the falling stream and by the
//     particle size; below 20 % the toe bends into the plate and collects rolled-out particles;
//     both would flatten the line. The first line is a Theil-Sen fit (median of pairwise
//     slopes), robust to the odd deep hole; then, in rounds of least squares, the window is
//     re-chosen on the fitted line's radii (a selection on r does not bias the slope, one on the
//     noisy h does) and points further than max(3 robust sigma, half a diameter) from the line
//     are dropped, until the chosen points no longer change.
//  7. Angle = atan(-b) per direction; mean, spread = population standard deviation (divides by
//     N, as the study's 39.34 +- 1.71 deg over Table 2's twelve readings), min and max.
//
// Precision: on a random packing of 1 mm spheres shaped as a 55 mm-radius cone (the study's
// 200 g pile) one direction scatters by 0.3-0.7 deg about the true angle, the mean of 4 by
// 0.15-0.3 deg and of 36 by 0.07-0.2 deg: the roughness of a discrete surface, not a bias.
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <vector>

#include "core/error.hpp"
#include "math/vec3.hpp"

namespace clod {

/// No pile to measure (too few particles, a flat layer, a direction without a flank) or
/// options out of range. The message says which and what was found.
/// An InputError (exit 2): the file given is not a pile that can be measured.
class ReposeError : public InputError {
 public:
  using InputError::InputError;
};

struct PileSphere {
  Vec3 centre;
  double radius = 0.0;
};

/// Most azimuthal directions a measurement takes (0.1 degree apart).
inline constexpr int kMaxDirections = 3600;

struct ReposeOptions {
  int directions = 4;              ///< 4 <= N <= kMaxDirections, evenly spaced (the study: 4)
  double first_azimuth_deg = 0.0;  ///< azimuth of direction 1, from +x towards +y
  double fit_low = 0.2;            ///< flank fit from this fraction of the pile height ...
  double fit_high = 0.8;           ///< ... up to this one
  double bin_width = 0.0;          ///< radial bin [m]; 0 = the mean particle diameter
  double strip_half_width = 0.0;   ///< half-width of the cut [m]; 0 = 1.5 mean diameters
  double link_gap = 0.0;           ///< pile membership gap [m]; 0 = half the mean diameter
  double apex_fraction = 0.25;     ///< axis from the particles in this top fraction of H
  std::optional<double> plate_z;   ///< plate height [m]; empty = lowest particle bottom
  std::optional<Vec3> axis;        ///< axis position (x, y used) [m]; empty = from the apex
  std::size_t min_particles = 50;  ///< fewer in the pile: no pile
  /// Smaller share of all the particles given in the pile (the largest touching group): not the
  /// pile of the whole pour, e.g. soil held up in the funnel. 0 = no check.
  double min_pile_fraction = 0.9;
  double min_height_diameters = 3.0;  ///< lower pile (in mean diameters): a flat layer
  std::size_t min_fit_points = 4;     ///< fewer flank points in a direction: no flank
};

/// One point of a direction's surface profile: the highest particle top of a radial bin.
struct ProfilePoint {
  double r = 0.0;     ///< horizontal distance of the particle from the axis [m]
  double h = 0.0;     ///< particle top above the plate [m]
  bool used = false;  ///< part of the final flank fit
};

struct DirectionResult {
  double azimuth_deg = 0.0;
  double angle_deg = 0.0;     ///< atan(-slope)
  double angle_se_deg = 0.0;  ///< standard error of the angle from the fit's residuals
  double slope = 0.0;         ///< dh/dr of the fitted line (negative on a descending flank)
  double intercept = 0.0;     ///< fitted h at r = 0 [m]
  double r_min = 0.0;         ///< radial range of the fitted points [m]
  double r_max = 0.0;
  double rms = 0.0;     ///< rms residual of the fitted points [m]
  double extent = 0.0;  ///< outermost particle edge of the cut from the axis [m]
  std::size_t points_used = 0;
  std::vector<ProfilePoint> profile;  ///< all bins, increasing r
};

struct AngleSummary {
  double mean = 0.0;
  double spread = 0.0;  ///< population standard deviation
  double min = 0.0;
  double max = 0.0;
};

struct ReposeResult {
  std::vector<DirectionResult> directions;
  AngleSummary summary;           ///< over directions[].angle_deg, degrees
  double pile_height = 0.0;       ///< highest particle top above the plate [m]
  double pile_radius = 0.0;       ///< mean of directions[].extent [m]
  double plate_z = 0.0;           ///< [m]
  Vec3 axis;                      ///< x, y of the axis; z = plate_z
  double mean_diameter = 0.0;     ///< of the pile particles [m]
  double bin_width = 0.0;         ///< as used [m]
  double strip_half_width = 0.0;  ///< as used [m]
  std::vector<std::size_t> pile;  ///< indices (into the input) of the pile particles
};

/// Mean, population standard deviation, min and max. Throws ReposeError on an empty list.
AngleSummary summarize_angles(const std::vector<double>& angles_deg);

/// Indices of the largest group of spheres linked by gaps <= link_gap (union-find on a cell
/// grid), in increasing order.
std::vector<std::size_t> largest_connected_group(const std::vector<PileSphere>& spheres,
                                                 double link_gap);

/// The measurement described at the top of this file. Throws ReposeError when there is no
/// pile, when a direction has no sloping flank, or when an option is out of range.
ReposeResult measure_repose_angle(const std::vector<PileSphere>& spheres,
                                  const ReposeOptions& options = {});

}  // namespace clod
