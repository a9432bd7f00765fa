#include "holeform/experiment_keys.hpp"

namespace clod {

using keys::by_hand;
using keys::flag;
using keys::number;
using keys::optional_number;
using keys::scaled;
using keys::whole;
constexpr KeyCheck kAny = KeyCheck::kAny;
constexpr KeyCheck kPositive = KeyCheck::kPositive;
constexpr KeyCheck kNonNegative = KeyCheck::kNonNegative;
// Degrees to radians as the experiment reader always converted them (v x (pi / 180)).
constexpr double kDeg = 3.14159265358979323846 / 180.0;

const KeyTable<HoleformExperiment>& experiment_keys() {
  using S = HoleformExperiment;
  static const KeyTable<S> table = {
      by_hand<S>("bed", "-", keys::kRequired, "the bed scene, relative to the experiment file"),
      by_hand<S>("bin", "-", keys::kSection, "resize the bed scene's soil bin"),
      by_hand<S>("devices", "-", "[square, cone, bionic]", "the devices to compare"),
      by_hand<S>("seeder", "-", keys::kSection, "the seeder wheel (seeder)"),
      by_hand<S>("analysis", "-", keys::kSection, "how passes are measured (analysis)"),
      by_hand<S>("output", "-", keys::kSection, "what each pass writes (output)"),
      whole("threads", &S::threads, 0, 4096, "-", "threads per pass; 0 = all cores"),
      whole("replicates", &S::replicates, 1, 1000, "-",
            "beds of as many seeds, each passed by every device (--replicates)"),
  };
  return table;
}

const KeyTable<SeederParams>& seeder_keys() {
  using S = SeederParams;
  static const KeyTable<S> table = {
      number("tip_radius", &S::tip_radius, "m", kPositive, "axle to punch tip"),
      number("insertion_depth", &S::insertion_depth, "m", kPositive,
             "depth of the tip at the bottom"),
      number("forward_speed", &S::forward_speed, "m/s", kPositive, "travel speed"),
      number("slip", &S::slip, "-", kAny, "omega = (1 + slip) v / R_roll"),
      number("bottom_time", &S::bottom_time, "s", kPositive, "the punch is lowest then"),
      scaled("inclination_deg", &S::inclination, kDeg, "deg", kPositive,
             "punch axis to the tangent"),
      whole("punches", &S::punches, -1000, 100, "-", "punches round the wheel"),
      number("lead_time", &S::lead_time, "s", kNonNegative,
             "start before the tip reaches the soil"),
      number("after_exit", &S::after_exit, "s", kNonNegative, "run on after the tip leaves"),
      number("wheel_mass", &S::wheel_mass, "kg", kPositive, "the wheel's mass"),
      number("coupling_interval", &S::coupling_interval, "s", kPositive,
             "time between exchanges with MuJoCo"),
      number("mbd_time_step", &S::mbd_time_step, "s", kPositive, "MuJoCo's step"),
      number("punch_length", &S::punch_length, "m", kPositive, "the generated punches' length"),
      number("punch_width", &S::punch_width, "m", kPositive, "their width"),
      number("punch_thickness", &S::punch_thickness, "m", kPositive, "their thickness"),
      by_hand<S>("jaw", "-", keys::kSection, "the jaw on each punch (seeder.jaw)"),
  };
  return table;
}

const KeyTable<JawParams>& jaw_keys() {
  using S = JawParams;
  static const KeyTable<S> table = {
      keys::choice("model", &S::model, {{"plate", JawModel::plate}, {"half", JawModel::half}},
                   "jaw model", "plate or half", "a plate beside the punch, or its +x half"),
      keys::choice("side", &S::side,
                   {{"trailing", JawSide::trailing},
                    {"leading", JawSide::leading},
                    {"lateral", JawSide::lateral}},
                   "jaw side", "trailing, leading or lateral",
                   "half: the +x (trailing) or -x (leading) half moves, or the +y half of a cut "
                   "across the travel (lateral)"),
      number("split", &S::split, "m", kAny, "half: x of the cut (y if lateral), punch frame"),
      number("hinge_depth", &S::hinge_depth, "m", kNonNegative,
             "half: hinge on the cut this far below the root"),
      number("wall", &S::wall, "m", kNonNegative, "half: sheet thickness; 0 = solid"),
      number("length", &S::length, "m", kPositive, "hinge to heel"),
      number("thickness", &S::thickness, "m", kPositive, "plate thickness"),
      number("heel", &S::heel, "m", kPositive, "how far the heel sticks out"),
      number("clearance", &S::clearance, "m", kNonNegative, "gap between punch and jaw"),
      number("stiffness", &S::stiffness, "N m/rad", kPositive, "torsional spring"),
      number("pretension", &S::pretension, "N m", kNonNegative, "spring torque when closed"),
      number("damping", &S::damping, "N m s/rad", kNonNegative, "hinge damper"),
      scaled("opening_limit_deg", &S::opening_limit, kDeg, "deg", kPositive, "opening stop"),
      number("density", &S::density, "kg/m^3", kPositive, "for its mass and inertia"),
  };
  return table;
}

const KeyTable<HoleformBin>& bin_keys() {
  using S = HoleformBin;
  static const KeyTable<S> table = {
      optional_number("length", &S::length, "m", kPositive, "the bed scene's", "along x"),
      optional_number("width", &S::width, "m", kPositive, "the bed scene's", "along y"),
      optional_number("depth", &S::depth, "m", kPositive, "the bed scene's", "of soil"),
      number("scene_depth", &S::scene_depth, "m", kPositive,
             "the soil depth the bed scene is built for"),
  };
  return table;
}

const KeyTable<HoleformAnalysis>& analysis_keys() {
  using S = HoleformAnalysis;
  static const KeyTable<S> table = {
      number("displacement_threshold", &S::displacement_threshold, "m", kPositive,
             "a particle moved more is disturbed"),
      scaled("jaw_open_angle_deg", &S::jaw_open_angle, kDeg, "deg", kPositive,
             "the jaw counts as open above it"),
  };
  return table;
}

const KeyTable<HoleformOutput>& holeform_output_keys() {
  using S = HoleformOutput;
  static const KeyTable<S> table = {
      number("forces_interval", &S::forces_interval, "s", kPositive,
             "time between forces.csv rows"),
      number("section_interval", &S::section_interval, "s", kPositive,
             "time between section.csv frames"),
      number("section_half_width", &S::section_half_width, "m", kPositive,
             "about the hole's centre plane"),
      flag("vtk", &S::vtk, "first and last state of every pass as VTK"),
      number("vtk_interval", &S::vtk_interval, "s", kNonNegative,
             "VTK frames of each pass for an animation (tools/animate_pass.py); 0 = none"),
  };
  return table;
}

std::vector<KeyGroup> experiment_key_groups() {
  std::vector<KeyDoc> seeder = without_sections(describe(seeder_keys(), "seeder."));
  for (KeyDoc& k : describe(jaw_keys(), "seeder.jaw.")) seeder.push_back(std::move(k));
  std::vector<KeyDoc> experiment = without_sections(describe(experiment_keys()));
  for (KeyDoc& k : describe(bin_keys(), "bin.")) experiment.push_back(std::move(k));
  for (KeyDoc& k : describe(analysis_keys(), "analysis.")) experiment.push_back(std::move(k));
  for (KeyDoc& k : describe(holeform_output_keys(), "output.")) experiment.push_back(std::move(k));
  return {{"holeform.seeder", seeder}, {"holeform.experiment", experiment}};
}

}  // namespace clod
