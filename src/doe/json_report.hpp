// JSON form of an analysis. This layout is an interface that scripts use;
// keep it stable:
//   {
//     "terms": [{"term": "X2", "ss": .., "df": .., "ms": .., "f": .., "p": ..}, ...],
//     "model": {"ss", "df", "f", "p"},
//     "residual": {"ss", "df"},
//     "lack_of_fit": {"ss", "df", "f", "p"} or null (no replicated runs),
//     "pure_error": {"ss", "df"} or null,
//     "r2": .., "r2_adjusted": .., "r2_predicted": .. (null when undefined),
//     "coefficients": {"1": intercept, "X2": .., ...}   (coded units),
//     "solutions": [{"coded": {factor: value}, "actual": {factor: value},
//                    "predicted": ..}, ...]             (only with a target)
//   }
// "f" and "p" are omitted where they are not defined (no error df).
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "doe/anova.hpp"
#include "doe/levels.hpp"
#include "doe/optimize.hpp"

namespace clod::doe {

// levels: in the model's factor order (used for the solutions' actual
// values). solutions == nullptr: no "solutions" key.
nlohmann::ordered_json analysis_json(const Analysis& a, const std::vector<FactorLevels>& levels,
                                     const std::vector<TargetSolution>* solutions = nullptr);

}  // namespace clod::doe
