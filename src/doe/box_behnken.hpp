// Box-Behnken designs (Box & Behnken 1960) for 3 to 7 factors.
//
// The design is a union of blocks: for each block (a set of factors) all
// 2^m combinations of +-1 on those factors with the others at 0, followed by
// centre points. The standard block structure:
//   k = 3, 4, 5   every pair of factors (3, 6, 10 pairs of 4 runs)
//   k = 6         triples {1,2,4} {2,3,5} {3,4,6} {1,4,5} {2,5,6} {1,3,6}
//   k = 7         triples {4,5,6} {1,6,7} {2,5,7} {1,2,4} {3,4,7} {1,3,5}
//                 {2,3,6} (a balanced incomplete block design: every pair
//                 once), 8 runs each
// With Box and Behnken's centre points (3 for k = 3, 4; 6 for k = 5, 6, 7)
// the run counts are 15, 27, 46, 54 and 62.
#pragma once

#include <string>
#include <vector>

#include "doe/design.hpp"

namespace clod::doe {

// Box and Behnken's number of centre points for k factors.
int box_behnken_default_centre_points(int k);

// The blocks (0-based factor indices) of the k-factor design.
std::vector<std::vector<int>> box_behnken_blocks(int k);

// Box-Behnken design; centre_points < 0 uses the default.
Design box_behnken(int k, int centre_points = -1, const std::vector<std::string>& names = {});

}  // namespace clod::doe
