// Plackett-Burman screening designs (Plackett & Burman 1946).
//
// For N = 8, 12, 16, 20, 24 runs the design is built from the standard
// generator row g (length N - 1):
//   row r (r = 0 .. N-2), column j:  x[r][j] = g[(j - r) mod (N - 1)]
// i.e. each row is the previous one shifted cyclically one place to the
// right, and row N-1 is all -1. The first k columns are used for k factors
// (k <= N - 1); unused columns can be kept as dummy ("virtual") factors to
// estimate the error. Every column is balanced (N/2 runs at each level) and
// any two columns are orthogonal (sum_r x[r][i] x[r][j] = 0).
//
// Generators (+ = +1, - = -1):
//   N = 8:  + + + - + - -
//   N = 12: + + - + + + - - - + -
//   N = 16: + + + + - + - + + - - + - - -
//   N = 20: + + - - + + + + - + - + - - - - + + -
//   N = 24: + + + + + - + - + + - - + + - - + - + - - - -
// With N = 12 and 11 columns this is exactly the run order of the reference
// study's Table 4 (Design-Expert 12's standard order).
#pragma once

#include <string>
#include <vector>

#include "doe/design.hpp"

namespace clod::doe {

// Run sizes for which a generator is available.
const std::vector<int>& plackett_burman_sizes();

// The generator row for N runs (N - 1 entries of +-1). Throws for other N.
std::vector<int> plackett_burman_generator(int runs);

// A Plackett-Burman design for `factors` columns. runs = 0 chooses the
// smallest available N with N - 1 >= factors. `names` may be empty (X1..Xk).
Design plackett_burman(int factors, int runs = 0, const std::vector<std::string>& names = {});

}  // namespace clod::doe
