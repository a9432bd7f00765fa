// Central composite designs (Box & Wilson 1951).
//
// Runs, in standard order:
//   F factorial points  the 2^k full factorial, or a 2^(k-p) fraction
//                       (standard generators), at coded +-1;
//   2k axial points     x_j = -alpha, then +alpha, for j = 1..k, others 0;
//   n_c centre points   all factors 0.
// N = F + 2k + n_c. Choices of alpha:
//   rotatable    alpha = F^(1/4)  (= (2^k)^(1/4) for a full factorial core;
//                                  alpha = 2 for k = 4, as in the study's
//                                  Table 7: 16 + 8 + 6 = 30 runs)
//   face-centred alpha = 1
//   any value > 0.
#pragma once

#include <string>
#include <vector>

#include "doe/design.hpp"

namespace clod::doe {

struct Alpha {
  enum class Kind { rotatable, face, value };
  Kind kind = Kind::rotatable;
  double value = 0.0;  // used when kind == value

  static Alpha rotatable() { return Alpha{Kind::rotatable, 0.0}; }
  static Alpha face() { return Alpha{Kind::face, 1.0}; }
  static Alpha of(double v) { return Alpha{Kind::value, v}; }
};

// Parses "rotatable", "face" (or "face-centred"/"face-centered") or a number.
Alpha parse_alpha(const std::string& text);

// The axial distance for a design with `factorial_points` factorial runs.
double alpha_value(const Alpha& alpha, int factorial_points);

// Central composite design with k factors, fraction p of the factorial core.
Design central_composite(int k, const Alpha& alpha, int centre_points, int fraction = 0,
                         const std::vector<std::string>& names = {});

}  // namespace clod::doe
