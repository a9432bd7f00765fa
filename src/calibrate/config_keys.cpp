#include "calibrate/config_keys.hpp"

#include "doe/design.hpp"

namespace clod::calibrate {

using keys::by_hand;
using keys::choice;
using keys::derived;
using keys::flag;
using keys::number;
using keys::required;
using keys::text;
using keys::whole;
constexpr KeyCheck kAny = KeyCheck::kAny;
constexpr KeyCheck kPositive = KeyCheck::kPositive;
constexpr KeyCheck kNonNegative = KeyCheck::kNonNegative;

const KeyTable<CalibrationConfig>& calibration_keys() {
  using S = CalibrationConfig;
  static const KeyTable<S> table = {
      by_hand<S>("scene", "-", keys::kRequired, "the base scene, relative to this file"),
      by_hand<S>("set", "-", "none", "KEY.PATH=VALUE overrides of every run"),
      by_hand<S>("scale", "-", keys::kSection, "smaller, cheaper runs"),
      choice("seeds", &S::vary_seeds, {{"vary", true}, {"same", false}}, "",
             "vary (each run its own seed, so replicates differ) or same", "each run's seed"),
      flag("retry", &S::retry, "a failed point is run once more"),
      by_hand<S>("factors", "-", keys::kSection, "the factors (required)"),
      by_hand<S>("screening", "-", keys::kSection, "the screening design"),
      by_hand<S>("selection", "-", keys::kSection, "which factors go on"),
      by_hand<S>("response_surface", "-", keys::kSection, "the response-surface design"),
      by_hand<S>("target", "-", keys::kSection, "the angle to reach (required)"),
      by_hand<S>("measure", "-", keys::kSection, "the angle-of-repose measurement"),
  };
  return table;
}

const KeyTable<ScaleConfig>& scale_keys() {
  using S = ScaleConfig;
  static const KeyTable<S> table = {
      number("mass", &S::mass, "-", kPositive, "fraction of every factory's mass"),
      number("radius", &S::radius, "-", kPositive, "factor on every factory's radius"),
      choice("cohesion", &S::keep_bond_number, {{"bond", true}, {"none", false}}, "",
             "bond (surface energy x radius^2, the pull-off force keeps its ratio to the weight) "
             "or none (surface energies as given)",
             "how surface energies follow the radius"),
  };
  return table;
}

const KeyTable<Factor>& factor_keys() {
  using S = Factor;
  static const KeyTable<S> table = {
      required(text("name", &S::name, "design column name")),
      derived(text("description", &S::description, "in the report"), "the name"),
      by_hand<S>("keys", "-", "required unless key", "scene entries as --set paths"),
      by_hand<S>("key", "-", "required unless keys", "one scene entry"),
      required(number("low", &S::low, "-", kAny, "the value at coded -1")),
      required(number("high", &S::high, "-", kAny, "the value at coded +1")),
      derived(number("fixed", &S::fixed, "-", kAny, "the value outside the response surface"),
              "mid level"),
  };
  return table;
}

const KeyTable<ScreeningConfig>& screening_keys() {
  using S = ScreeningConfig;
  static const KeyTable<S> table = {
      choice("design", &S::design,
             {{"plackett-burman", std::string("plackett-burman")},
              {"pb", std::string("plackett-burman")}},
             "", "plackett-burman (pb), the only screening design", "the screening design"),
      whole("runs", &S::runs, 1, 1000, "-", "Plackett-Burman size"),
      number("alpha", &S::alpha, "-", kPositive, "significance level"),
  };
  return table;
}

const KeyTable<SelectionConfig>& selection_keys() {
  using S = SelectionConfig;
  static const KeyTable<S> table = {
      whole("min_factors", &S::min_factors, -1000, 1000, "-", "at least this many go on"),
      whole("max_factors", &S::max_factors, -1000, 1000, "-", "at most this many go on"),
      by_hand<S>("factors", "-", "none", "these, whatever the screening says"),
  };
  return table;
}

namespace {

std::string show_centre_points(const SurfaceConfig& s) {
  return "ccd " + std::to_string(s.centre_points) + ", bbd Box and Behnken's";
}

}  // namespace

const KeyTable<SurfaceConfig>& surface_keys() {
  using S = SurfaceConfig;
  static const KeyTable<S> table = {
      choice("design", &S::design,
             {{"ccd", std::string("ccd")},
              {"central-composite", std::string("ccd")},
              {"bbd", std::string("bbd")},
              {"box-behnken", std::string("bbd")}},
             "", "ccd (central composite) or bbd (Box-Behnken)", "the design"),
      {"alpha", "-", "CCD axial distance: a number, rotatable or face",
       [](const YamlReader& r, S& s) { s.alpha = r.text("alpha"); },
       [](const S& s) { return s.alpha; }, ""},
      {"centre_points", "-", "centre points (also center_points)", {}, show_centre_points, ""},
      whole("fraction", &S::fraction, -1000, 1000, "-", "CCD: a 2^(k - p) factorial core"),
      flag("reduce", &S::reduce, "backward elimination of the model"),
      number("reduce_alpha", &S::reduce_alpha, "-", kPositive, "its alpha"),
  };
  return table;
}

const KeyTable<TargetConfig>& target_keys() {
  using S = TargetConfig;
  static const KeyTable<S> table = {
      required(number("angle", &S::angle, "deg", kPositive, "the measured angle of repose")),
      number("tolerance", &S::tolerance, "deg", kPositive, "a solution predicts within this"),
      whole("solutions", &S::solutions, -1000, 1000, "-", "how many solutions to list"),
      keys::seed("seed", &S::seed, "of the search's random starts"),
  };
  return table;
}

namespace {

void read_fit_range(const YamlReader& r, ReposeOptions& m) {
  const YamlReader fr = r.child("fit_range");
  if (!fr.is_sequence() || fr.size() != 2)
    fr.fail("expected [low, high] fractions, e.g. [0.2, 0.8]");
  m.fit_low = fr.at(0).as_number();
  m.fit_high = fr.at(1).as_number();
  if (!(m.fit_low >= 0.0 && m.fit_high <= 1.0 && m.fit_high - m.fit_low >= 0.1)) {
    fr.fail("needs 0 <= low, high <= 1 and high - low >= 0.1");
  }
}

std::string show_fit_range(const ReposeOptions& m) {
  return "[" + keys::format_number(m.fit_low) + ", " + keys::format_number(m.fit_high) + "]";
}

}  // namespace

const KeyTable<ReposeOptions>& measure_keys() {
  using S = ReposeOptions;
  static const KeyTable<S> table = {
      whole("directions", &S::directions, -1000, kMaxDirections, "-", "measurement directions"),
      {"fit_range", "-", "flank fit between these fractions of the height", read_fit_range,
       show_fit_range, ""},
      number("first_azimuth", &S::first_azimuth_deg, "deg", kAny, "azimuth of direction 1"),
      number("bin_width", &S::bin_width, "m", kNonNegative, "radial bin; 0 = mean diameter"),
      number("strip_half_width", &S::strip_half_width, "m", kNonNegative,
             "half-width of a cut; 0 = 1.5 mean diameters"),
      number("apex_fraction", &S::apex_fraction, "-", kPositive,
             "the axis from the particles in this top fraction"),
      number("min_pile_fraction", &S::min_pile_fraction, "-", kNonNegative,
             "a smaller share of the run's particles in the pile fails the point"),
  };
  return table;
}

std::vector<KeyGroup> calibration_key_groups() {
  std::vector<KeyDoc> all = without_sections(describe(calibration_keys()));
  auto add = [&all](std::vector<KeyDoc> part) {
    for (KeyDoc& k : part) all.push_back(std::move(k));
  };
  add(describe(scale_keys(), "scale."));
  add(describe(factor_keys(), "factors[]."));
  add(describe(screening_keys(), "screening."));
  add(describe(selection_keys(), "selection."));
  add(describe(surface_keys(), "response_surface."));
  add(describe(target_keys(), "target."));
  add(describe(measure_keys(), "measure."));
  return {{"calibration", all}};
}

}  // namespace clod::calibrate
