// Report tables built from analysis results (rendered with text_table.hpp).
#pragma once

#include <string>
#include <vector>

#include "doe/anova.hpp"
#include "doe/design.hpp"
#include "doe/levels.hpp"
#include "doe/optimize.hpp"
#include "doe/reduction.hpp"
#include "doe/screening.hpp"
#include "doe/text_table.hpp"

namespace clod::doe {

// Source | Sum of Squares | df | Mean Square | F-value | p-value | Significance
// rows: Model, each term, Residual, Lack of Fit, Pure Error, Cor Total.
TextTable anova_table(const Analysis& a);

// Statistic | Value: Std. Dev., Mean, C.V. %, R², Adjusted R², Predicted R², PRESS.
TextTable fit_statistics_table(const Analysis& a);

// Term | Coefficient (coded) | Std. Error | t | p-value.
TextTable coefficient_table(const Analysis& a);

// Factor | Coefficient | Effect | Sum of Squares | % Contribution | Role.
TextTable effects_table(const Screening& s);

// Order | Removed term | p-value when removed.
TextTable removed_terms_table(const Reduction& r);

// run, coded factor columns, and `<name>_actual` columns when levels are
// given (levels empty: coded columns only).
TextTable design_table(const Design& d, const std::vector<FactorLevels>& levels);

// Rank | <factor> (coded) ... | <factor>_actual ... | Predicted | Distance.
TextTable solutions_table(const std::vector<TargetSolution>& solutions,
                          const std::vector<FactorLevels>& levels);

}  // namespace clod::doe
