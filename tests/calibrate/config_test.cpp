// The calibration file: the study's configuration loads as the study describes it, and every
// mistake is refused before anything runs, naming the file, the line, the key and the fix.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <regex>
#include <string>

#include "calibrate/config.hpp"
#include "calibrate/plan.hpp"
#include "io/scene_error.hpp"
#include "test_files.hpp"

namespace clod::calibrate {
namespace {

using test::Scratch;
using test::study_like_calibration;

// The message of the SceneError that parsing `text` throws ("" if none).
std::string error_of(const std::string& text, const std::string& name = "cal.yaml") {
  Scratch dir("config");
  const std::string file = dir.write(name, text);
  try {
    (void)load_calibration(file);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(CalibrationConfig, StudyFileHasTheStudysFactorsAndDesigns) {
  const CalibrationConfig c =
      load_calibration(std::string(CLOD_SOURCE_DIR) + "/scenes/calibration/study.yaml");
  ASSERT_EQ(c.factors.size(), 7u);
  EXPECT_EQ(c.factors[1].name, "X2");
  EXPECT_EQ(c.factors[1].keys, std::vector<std::string>{"interactions.0.static_friction"});
  EXPECT_DOUBLE_EQ(c.factors[1].low, 0.2);
  EXPECT_DOUBLE_EQ(c.factors[1].high, 0.6);
  // X7 is the soil-soil surface energy only (soil-steel has none, Section 2.6); its mid (and
  // fixed) level is Table 6's 0.20.
  EXPECT_EQ(c.factors[6].keys, std::vector<std::string>{"interactions.0.surface_energy"});
  EXPECT_DOUBLE_EQ(c.factors[6].fixed, 0.2);
  EXPECT_EQ(c.screening.runs, 12);
  EXPECT_EQ(c.surface.design, "ccd");
  EXPECT_EQ(c.surface.alpha, "2");
  EXPECT_EQ(c.surface.centre_points, 6);
  EXPECT_DOUBLE_EQ(c.target.angle, 39.37);
  EXPECT_DOUBLE_EQ(c.scale.mass, 1.0);
  EXPECT_TRUE(c.scale_set.empty());
  EXPECT_TRUE(c.vary_seeds);
}

TEST(CalibrationConfig, DemoFileScalesMassAndRadiusOfTheFactory) {
  const CalibrationConfig c =
      load_calibration(std::string(CLOD_SOURCE_DIR) + "/scenes/calibration/demo.yaml");
  // Twice the radius: the soil-soil surface energy x 4 (bond number kept); soil-steel has none.
  EXPECT_EQ(c.scale_set, (std::vector<std::string>{"interactions.0.surface_energy=0.56",
                                                   "factories.0.radius.nominal=0.002"}));
  // --scale replaces the file's mass fraction.
  const CalibrationConfig d =
      load_calibration(std::string(CLOD_SOURCE_DIR) + "/scenes/calibration/demo.yaml", 0.25);
  EXPECT_EQ(d.scale_set,
            (std::vector<std::string>{"interactions.0.surface_energy=0.56", "factories.0.mass=0.05",
                                      "factories.0.radius.nominal=0.002"}));
}

TEST(CalibrationConfig, ScaledRadiusAppliesSurfaceEnergyLevelsTimesRadiusSquared) {
  Scratch dir("scale-bond");
  const auto plan_overrides = [&](const std::string& scale) {
    const CalibrationConfig c =
        load_calibration(dir.write("cal.yaml", study_like_calibration(scale)));
    return std::make_pair(c.scale_set, screening_plan(c).points.front().overrides);
  };
  // tiny_pile.yaml: 1.5 mm particles, gamma 0.02 on both pairs. Radius x 2 -> gamma x 4.
  const auto [bond_set, bond] = plan_overrides("scale: {radius: 2}\n");
  EXPECT_NE(std::find(bond_set.begin(), bond_set.end(), "interactions.0.surface_energy=0.08"),
            bond_set.end());
  // The first Plackett-Burman run has X7 at a level, 0.05 or 0.35: applied x 4. (The last
  // override of a key is the one that counts.)
  const auto gamma_of = [](const std::vector<std::string>& v) {
    double g = -1.0;
    for (const std::string& o : v) {
      if (o.starts_with("interactions.0.surface_energy=")) g = std::stod(o.substr(o.find('=') + 1));
    }
    return g;
  };
  const double level = gamma_of(bond) / 4.0;
  EXPECT_TRUE(std::fabs(level - 0.05) < 1e-12 || std::fabs(level - 0.35) < 1e-12) << level;
  const auto [none_set, none] = plan_overrides("scale: {radius: 2, cohesion: none}\n");
  EXPECT_NEAR(gamma_of(none), level, 1e-12);
  for (const std::string& o : none_set) EXPECT_EQ(o.find("surface_energy"), std::string::npos);
  EXPECT_NE(error_of(study_like_calibration("scale: {radius: 2, cohesion: weight}\n"))
                .find("scale.cohesion: 'weight': use bond"),
            std::string::npos);
}

TEST(CalibrationConfig, UnknownKeyIsNamedWithASuggestion) {
  const std::string e = error_of(replaced(study_like_calibration(), "screening:", "screenin:"));
  EXPECT_NE(e.find("cal.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("screenin: unknown key; did you mean 'screening'?"), std::string::npos) << e;
  const std::string f =
      error_of(replaced(study_like_calibration(), "low: 0.2, high: 0.6}", "low: 0.2, hihg: 0.6}"));
  EXPECT_NE(f.find("factors[0].hihg: unknown key; did you mean 'high'?"), std::string::npos) << f;
}

TEST(CalibrationConfig, FactorKeyThatTheSceneLacksIsRefused) {
  const std::string e = error_of(replaced(
      study_like_calibration(), "interactions.0.static_friction", "interactions.0.static_frictio"));
  // File and line of the key, the factor's key entry, the scene, what it has, and the fix.
  EXPECT_TRUE(std::regex_search(e, std::regex("cal\\.yaml:4: factors\\[1\\]\\.keys\\[0\\]: ")))
      << e;
  EXPECT_NE(e.find("'interactions.0.static_frictio' is not an entry of the scene"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("tiny_pile.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("interactions.0 has no 'static_frictio' (its keys: materials, restitution, "
                   "static_friction"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("write the --set path of an entry the scene has"), std::string::npos) << e;
  // A list index beyond the scene's list.
  const std::string g = error_of(replaced(study_like_calibration(), "interactions.1.restitution",
                                          "interactions.5.restitution"));
  EXPECT_NE(g.find("interactions has 2 entries (0 to 1), not 5"), std::string::npos) << g;
}

TEST(CalibrationConfig, LowNotBelowHighIsRefused) {
  const std::string e = error_of(
      replaced(study_like_calibration(), "low: 0.05, high: 0.35}", "low: 0.35, high: 0.35}"));
  EXPECT_NE(e.find("cal.yaml:5: factors[2].high: must exceed low (0.35)"), std::string::npos) << e;
  EXPECT_NE(e.find("give the level at coded -1 as low"), std::string::npos) << e;
}

TEST(CalibrationConfig, ValueTheSceneRefusesIsNamed) {
  // A restitution of 1.2 is outside (0, 1]: found now, not when the run fails.
  const std::string e =
      error_of(replaced(study_like_calibration(), "low: 0.3, high: 0.7}", "low: 0.3, high: 1.2}"));
  EXPECT_NE(e.find("factors[3].high: the scene refuses 1.2 for X4"), std::string::npos) << e;
  EXPECT_NE(e.find("restitution: must lie in (0, 1]"), std::string::npos) << e;
}

TEST(CalibrationConfig, ScreeningWithoutDummyColumnsIsRefused) {
  const std::string e = error_of(replaced(study_like_calibration(), "runs: 12", "runs: 8"));
  EXPECT_NE(e.find("screening.runs: 8 runs hold 7 columns: 7 factors leave no dummy column"),
            std::string::npos)
      << e;
  const std::string f = error_of(replaced(study_like_calibration(), "runs: 12", "runs: 10"));
  EXPECT_NE(f.find("Plackett-Burman designs have 8, 12, 16, 20 or 24 runs"), std::string::npos)
      << f;
}

TEST(CalibrationConfig, OtherMistakesAreNamed) {
  EXPECT_NE(error_of(replaced(study_like_calibration(), "scene: ", "scene: missing/"))
                .find("scene: file not found"),
            std::string::npos);
  EXPECT_NE(error_of(study_like_calibration("selection: {factors: [X2, X9]}\n"))
                .find("selection.factors: 'X9' is not one of the factors"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(study_like_calibration(), "design: ccd", "design: taguchi"))
                .find("response_surface.design: 'taguchi': use ccd"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(study_like_calibration(), "{name: X6,", "{name: X5,"))
                .find("'X5' names two factors"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(study_like_calibration(), "keys: [interactions.1.rolling_friction]",
                              "keys: [interactions.0.rolling_friction]"))
                .find("'interactions.0.rolling_friction' is set by two factors"),
            std::string::npos);
  EXPECT_NE(error_of(study_like_calibration("scale: {mass: 1.5}\n"))
                .find("scale.mass: is the fraction of the scene's mass to pour, in (0, 1]"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(study_like_calibration(), "target: {angle: 39.37}", ""))
                .find("target: required key is missing"),
            std::string::npos);
}

}  // namespace
}  // namespace clod::calibrate
