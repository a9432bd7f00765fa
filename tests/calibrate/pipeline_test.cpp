// The calibration loop on a known response: the "angle" of a run is the study's Eq. 9 (in the
// coding of its Table 6) plus a deterministic noise of +-0.1 deg, so the screening must find
// X2, X3, X5 and X7 and nothing else, the response surface must recover Eq. 9's terms and
// coefficients, and the confirmed settings must reach the target. Also: resumption, retries,
// failed points, a changed calibration, new measurement options.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "calibrate/config.hpp"
#include "calibrate/mpi_context.hpp"
#include "calibrate/pipeline.hpp"
#include "fake_runner.hpp"
#include "io/scene_error.hpp"
#include "test_files.hpp"

namespace clod::calibrate {
namespace {

using test::FakeRunner;
using test::Scratch;

// Eq. 9: Y = 41.86 - 0.93 X2 + 0.84 X3 + 1.49 X5 + 3.65 X7 - 0.78 X5^2, X coded as Table 6.
double eq9(const FakeRunner::Values& v) {
  const double x2 = (v.at("X2") - 0.4) / 0.1, x3 = (v.at("X3") - 0.2) / 0.075;
  const double x5 = (v.at("X5") - 0.4) / 0.1, x7 = (v.at("X7") - 0.2) / 0.075;
  return 41.86 - 0.93 * x2 + 0.84 * x3 + 1.49 * x5 + 3.65 * x7 - 0.78 * x5 * x5;
}

struct Fixture {
  explicit Fixture(FakeRunner::Response response = eq9, const std::string& extra = "")
      : runner(std::move(response)) {
    file = dir.write("cal.yaml", test::study_like_calibration(extra));
  }
  Scratch dir{"pipeline"};
  std::string file;
  FakeRunner runner;
  MpiContext mpi;

  CalibrationState run(const std::string& file_name = "", bool retry_failed = false) {
    const CalibrationConfig c = load_calibration(file_name.empty() ? file : file_name);
    PipelineOptions o;
    o.out = dir / "out";
    o.jobs = 3;
    o.figures = false;
    o.retry_failed = retry_failed;
    std::ostringstream log;
    return run_calibration(c, o, runner, mpi, log);
  }
  nlohmann::json json() const {
    return nlohmann::json::parse(test::read_text(dir / "out" / "calibration.json"));
  }
};

double coefficient(const doe::Analysis& a, const std::string& term) {
  const auto names = doe::term_names(a.fit.spec);
  for (std::size_t t = 0; t < names.size(); ++t) {
    if (names[t] == term) return a.fit.ls.coefficients[static_cast<Eigen::Index>(t) + 1];
  }
  ADD_FAILURE() << "no term " << term;
  return 0.0;
}

TEST(CalibrationPipeline, FindsTheSignificantFactorsRecoversTheModelAndHitsTheTarget) {
  Fixture f;
  const CalibrationState s = f.run();
  ASSERT_TRUE(s.stopped.empty()) << s.stopped;
  // Screening: 12 runs, dummy error, exactly the factors Eq. 9 depends on.
  EXPECT_EQ(f.runner.simulations("screening", 1), 1);
  ASSERT_TRUE(s.screening_result);
  EXPECT_TRUE(s.screening_result->dummy_error);
  EXPECT_EQ(s.selection->significant, (std::vector<std::string>{"X2", "X3", "X5", "X7"}));
  EXPECT_EQ(s.selection->factors, s.selection->significant);
  // Response surface: Table 7's design (30 runs), levels of Table 6.
  ASSERT_TRUE(s.surface_plan);
  EXPECT_EQ(s.surface_plan->points.size(), 30u);
  EXPECT_NEAR(s.surface_plan->levels[0].step, 0.1, 1e-12);    // X2
  EXPECT_NEAR(s.surface_plan->levels[3].step, 0.075, 1e-12);  // X7
  ASSERT_TRUE(s.surface_result && s.surface_result->reduction);
  const doe::Analysis& m = s.surface_result->final_model();
  EXPECT_EQ(doe::term_names(m.fit.spec),
            (std::vector<std::string>{"X2", "X3", "X5", "X7", "X5^2"}));
  EXPECT_NEAR(m.fit.ls.coefficients[0], 41.86, 0.06);
  EXPECT_NEAR(coefficient(m, "X2"), -0.93, 0.03);
  EXPECT_NEAR(coefficient(m, "X3"), 0.84, 0.03);
  EXPECT_NEAR(coefficient(m, "X5"), 1.49, 0.03);
  EXPECT_NEAR(coefficient(m, "X7"), 3.65, 0.03);
  EXPECT_NEAR(coefficient(m, "X5^2"), -0.78, 0.03);
  EXPECT_GT(m.r2, 0.99);
  ASSERT_TRUE(m.lack_of_fit);  // six centre points with different seeds: pure error
  // Target: several solutions, nearest the centre first; the true response there is 39.37.
  EXPECT_TRUE(s.surface_result->reached);
  EXPECT_GE(s.surface_result->search.solutions.size(), 2u);
  ASSERT_TRUE(s.confirmation && s.confirmation->ok);
  FakeRunner::Values chosen(s.confirmation->values.begin(), s.confirmation->values.end());
  EXPECT_NEAR(eq9(chosen), 39.37, 0.1);
  EXPECT_NEAR(s.confirmation->angle, 39.37, 0.2);
  // Non-significant factors stay at their mid levels in the surface and the confirmation.
  EXPECT_DOUBLE_EQ(chosen.at("X1"), 0.4);
  EXPECT_DOUBLE_EQ(chosen.at("X6"), 0.15);
  EXPECT_EQ(f.runner.simulations(), 12 + 30 + 1);
  // The records.
  const auto j = f.json();
  EXPECT_EQ(j["screening"]["points"].size(), 12u);
  EXPECT_EQ(j["rsm"]["points"].size(), 30u);
  EXPECT_EQ(j["rsm"]["model"]["terms"].size(), 5u);
  EXPECT_NEAR(j["confirmation"]["angle"].get<double>(), 39.37, 0.2);
  const std::string report = test::read_text(f.dir / "out" / "report.md");
  for (const char* part : {"## Factors", "## Screening (Plackett–Burman, 12 runs)", "### Effects",
                           "Dummy columns for the error: X8, X9, X10, X11",
                           "## Response surface (central-composite, 30 runs)", "Lack of Fit",
                           "Predicted R²", "In actual units:", "### Reduced model",
                           "### Settings for angle = 39.37 deg", "## Confirmation"}) {
    EXPECT_NE(report.find(part), std::string::npos) << part;
  }
  EXPECT_NE(test::read_text(f.dir / "out" / "report.html").find("<table>"), std::string::npos);
}

TEST(CalibrationPipeline, SecondInvocationRunsNothingAndADeletedPointRunsAlone) {
  Fixture f;
  const CalibrationState first = f.run();
  f.runner.reset_counts();
  const CalibrationState second = f.run();
  EXPECT_EQ(f.runner.simulations(), 0);
  EXPECT_EQ(f.runner.measurements(), 0);
  EXPECT_EQ(second.screening_counts.skipped, 12);
  EXPECT_EQ(second.confirmation->angle, first.confirmation->angle);

  std::filesystem::remove_all(f.dir / "out" / "screening" / "point-05");
  std::filesystem::remove(f.dir / "out" / "rsm" / "point-17" / "point.json");
  f.runner.reset_counts();
  const CalibrationState third = f.run();
  EXPECT_EQ(f.runner.simulations(), 2);
  EXPECT_EQ(f.runner.simulations("screening", 5), 1);
  EXPECT_EQ(f.runner.simulations("rsm", 17), 1);
  // Same seeds, same responses: the same calibration.
  EXPECT_EQ(third.confirmation->angle, first.confirmation->angle);
}

TEST(CalibrationPipeline, ChangedCalibrationIsRefusedNamingTheChange) {
  Fixture f;
  (void)f.run();
  std::string text = test::study_like_calibration();
  text.replace(text.find("low: 0.2, high: 0.6}"), 20, "low: 0.2, high: 0.7}");
  const std::string changed = f.dir.write("changed.yaml", text);
  try {
    (void)f.run(changed);
    FAIL() << "a changed calibration was accepted";
  } catch (const RefusedError& e) {  // exit 3: the folder's runs are kept
    const std::string what = e.what();
    EXPECT_NE(what.find("changed.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("factors.X1.high: 0.6 -> 0.7"), std::string::npos) << what;
    EXPECT_NE(what.find("use another --out, or delete"), std::string::npos) << what;
  }
  // A change that does not touch the runs (the target) is accepted: only the confirmation runs.
  text = test::study_like_calibration();
  text.replace(text.find("angle: 39.37"), 12, "angle: 41.0");
  f.runner.reset_counts();
  const CalibrationState s = f.run(f.dir.write("target.yaml", text));
  EXPECT_EQ(f.runner.simulations(), 1);
  EXPECT_EQ(f.runner.simulations("confirmation", 1), 1);
  EXPECT_NEAR(s.confirmation->angle, 41.0, 0.2);
}

TEST(CalibrationPipeline, NewMeasurementOptionsMeasureAgainWithoutRunning) {
  Fixture f;
  (void)f.run();
  f.runner.reset_counts();
  const std::string text = test::study_like_calibration("measure: {directions: 8}\n");
  (void)f.run(f.dir.write("eight.yaml", text));
  EXPECT_EQ(f.runner.simulations(), 0);
  EXPECT_EQ(f.runner.measurements(), 12 + 30 + 1);
  EXPECT_EQ(f.runner.directions_seen(), 8);
}

TEST(CalibrationPipeline, FailedPointIsRetriedOnceWithAnotherSeed) {
  Fixture f;
  f.runner.fail("screening", 3, 1, "run");  // the retry succeeds
  f.runner.fail("rsm", 7, 2, "clogged");    // fails twice
  f.runner.fail("rsm", 12, 2, "measure");   // no measurable pile, twice
  const CalibrationState s = f.run();
  ASSERT_TRUE(s.stopped.empty()) << s.stopped;
  EXPECT_EQ(f.runner.simulations("screening", 3), 2);
  EXPECT_TRUE(s.screening[2].ok);
  ASSERT_EQ(s.screening[2].attempts.size(), 2u);
  EXPECT_EQ(s.screening[2].attempts[1]["seed"].get<std::uint64_t>(), s.screening[2].seed + 100000);
  EXPECT_EQ(f.runner.simulations("rsm", 7), 2);
  EXPECT_FALSE(s.surface[6].ok);
  EXPECT_NE(s.surface[6].failure.find("the funnel clogged"), std::string::npos);
  EXPECT_FALSE(s.surface[11].ok);
  EXPECT_NE(s.surface[11].failure.find("no measurable pile"), std::string::npos);
  // The others go on; the model uses the 28 that succeeded and says so.
  EXPECT_EQ(s.surface_result->rows.size(), 28u);
  EXPECT_EQ(s.selection->factors, (std::vector<std::string>{"X2", "X3", "X5", "X7"}));
  const std::string report = test::read_text(f.dir / "out" / "report.md");
  EXPECT_NE(report.find("response-surface point(s) 7, 12 failed; the model is fitted to the "
                        "other 28 runs"),
            std::string::npos);
  EXPECT_NE(report.find("ok (second attempt)"), std::string::npos);
  EXPECT_TRUE(s.confirmation->ok);
  // Failed points are not retried by a later invocation, unless asked.
  f.runner.reset_counts();
  (void)f.run();
  EXPECT_EQ(f.runner.simulations(), 0);
  (void)f.run("", true);
  EXPECT_EQ(f.runner.simulations(), 4);
}

TEST(CalibrationPipeline, FailedScreeningPointUsesTheResidualAsError) {
  Fixture f;
  f.runner.fail("screening", 4, 2, "run");
  const CalibrationState s = f.run();
  ASSERT_TRUE(s.stopped.empty()) << s.stopped;
  EXPECT_FALSE(s.screening_result->dummy_error);
  EXPECT_EQ(s.screening_result->rows.size(), 11u);
  EXPECT_EQ(s.screening_result->screening.analysis.residual.df, 3);
  EXPECT_EQ(s.selection->significant, (std::vector<std::string>{"X2", "X3", "X5", "X7"}));
  const std::string report = test::read_text(f.dir / "out" / "report.md");
  EXPECT_NE(report.find("screening point(s) 4 failed; the analysis uses the other 11 runs"),
            std::string::npos);
}

TEST(CalibrationPipeline, SelectionRulesAddOrDropFactors) {
  // Only X7 matters (at alpha 0.001 none of the noise-only columns passes for significant):
  // fewer significant than min_factors adds the largest remaining effect.
  Fixture f([](const FakeRunner::Values& v) { return 30.0 + 40.0 * v.at("X7"); });
  std::string text = test::study_like_calibration();
  text.replace(text.find("alpha: 0.05"), 11, "alpha: 0.001");
  f.file = f.dir.write("cal.yaml", text);
  const CalibrationState s = f.run();
  EXPECT_EQ(s.selection->significant, (std::vector<std::string>{"X7"}));
  EXPECT_EQ(s.selection->factors.size(), 2u);
  EXPECT_NE(s.selection->notes.front().find("selection.min_factors"), std::string::npos);
  // Every factor matters, max_factors 3: the three most significant.
  Fixture g(
      [](const FakeRunner::Values& v) {
        return 20.0 + 30 * v.at("X1") + 25 * v.at("X2") + 20 * v.at("X3") + 15 * v.at("X4") +
               10 * v.at("X5") + 8 * v.at("X6") + 40 * v.at("X7");
      },
      "selection: {max_factors: 3}\n");
  const CalibrationState t = g.run();
  EXPECT_EQ(t.selection->significant.size(), 7u);
  EXPECT_EQ(t.selection->factors, (std::vector<std::string>{"X1", "X2", "X7"}));
  EXPECT_EQ(t.surface_plan->points.size(), 8u + 6u + 6u);
}

TEST(CalibrationPipeline, TooFewScreeningPointsStopWithAReport) {
  Fixture f;
  for (int n = 1; n <= 6; ++n) f.runner.fail("screening", n, 2, "run");
  const CalibrationState s = f.run();
  EXPECT_NE(s.stopped.find("only 6 of 12 screening points succeeded"), std::string::npos)
      << s.stopped;
  EXPECT_FALSE(s.surface_plan);
  EXPECT_NE(
      test::read_text(f.dir / "out" / "report.md").find("The calibration stopped before its end"),
      std::string::npos);
}

TEST(CalibrationPipeline, NamedFactorsGoOnWhenTheScreeningCannotBeAnalysed) {
  // selection.factors says which factors the response surface takes, so a screening with too
  // few points to analyse is reported, and the loop goes on to its end with those factors.
  Fixture f(eq9, "selection: {factors: [X2, X3, X5, X7]}\n");
  for (int n = 1; n <= 6; ++n) f.runner.fail("screening", n, 2, "run");
  const CalibrationState s = f.run();
  EXPECT_TRUE(s.stopped.empty()) << s.stopped;
  EXPECT_FALSE(s.screening_result);
  ASSERT_TRUE(s.selection);
  EXPECT_EQ(s.selection->factors, (std::vector<std::string>{"X2", "X3", "X5", "X7"}));
  EXPECT_TRUE(s.selection->significant.empty());
  ASSERT_TRUE(s.confirmation && s.confirmation->ok);
  EXPECT_NEAR(s.confirmation->angle, 39.37, 0.2);
  const std::string report = test::read_text(f.dir / "out" / "report.md");
  EXPECT_NE(report.find("Significance: not analysed"), std::string::npos);
  EXPECT_NE(report.find("the screening could not be analysed (only 6 of 12 screening points "
                        "succeeded"),
            std::string::npos);
  // Without named factors the same screening stops the calibration (the test above).
}

}  // namespace
}  // namespace clod::calibrate
