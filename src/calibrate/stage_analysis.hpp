#pragma once
// The statistics of a calibration, on the responses of the points that succeeded (the doe
// library does the arithmetic; this file decides what to fit and what to do with the result):
//   screening  main effects, significance from the dummy-factor error (the study's Table 5);
//   selection  the significant factors (p < alpha), at least min_factors and at most
//              max_factors of them (documented in docs/calibration.md);
//   surface    the quadratic model, its ANOVA (lack of fit, R^2, adjusted and predicted R^2),
//              backward reduction (Eq. 9) and the settings that predict the target.
// Everything is deterministic: every MPI rank computes the same result from the same records.
#include <optional>
#include <string>
#include <vector>

#include "calibrate/batch.hpp"
#include "calibrate/config.hpp"
#include "calibrate/plan.hpp"
#include "doe/optimize.hpp"
#include "doe/reduction.hpp"
#include "doe/screening.hpp"
#include "doe/terms.hpp"

namespace clod::calibrate {

struct ScreeningResult {
  doe::Screening screening;  ///< effects (real factors, then dummies) and the ANOVA
  std::vector<int> rows;     ///< design rows (0-based) with a response
  bool dummy_error = true;   ///< false: too few runs for the dummy columns; the error is the
                             ///< residual of the main-effects model of the real factors
  std::vector<std::string> notes;
  double p_value(const std::string& factor) const;  ///< 1 when undefined
};

/// Throws ResultError when too few points succeeded for any estimate.
ScreeningResult analyze_screening_stage(const StagePlan& plan,
                                        const std::vector<PointRecord>& records);

struct Selection {
  std::vector<std::string> factors;      ///< for the response surface, in factor order
  std::vector<std::string> significant;  ///< p < alpha
  std::vector<std::string> notes;        ///< what was added, dropped or chosen by the file
};

Selection select_factors(const CalibrationConfig& config, const ScreeningResult& screening);

/// The factors the file names (selection.factors) when the screening could not be analysed,
/// `why` saying what stopped it; none is marked significant.
Selection named_factors_without_screening(const CalibrationConfig& config, const std::string& why);

struct SurfaceResult {
  std::vector<int> rows;  ///< design rows with a response
  doe::ModelOrder order = doe::ModelOrder::quadratic;
  doe::Analysis full;  ///< the full model of `order`
  std::optional<doe::Reduction> reduction;
  doe::TargetOptions target;
  doe::TargetSearch search;
  Eigen::VectorXd chosen;  ///< coded settings of the confirmation run
  double predicted = 0.0;  ///< the final model at `chosen`
  bool reached = false;    ///< a solution within the tolerance exists
  std::vector<std::string> notes;
  const doe::Analysis& final_model() const { return reduction ? reduction->analysis : full; }
};

SurfaceResult analyze_surface_stage(const CalibrationConfig& config, const StagePlan& plan,
                                    const std::vector<PointRecord>& records);

}  // namespace clod::calibrate
