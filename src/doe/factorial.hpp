// Two-level full factorial 2^k and fractional factorial 2^(k-p) designs.
//
// Standard (Yates) order: in run i (0-based) factor j is at
//   x[i][j] = +1 if bit j of i is set, else -1,
// so the first factor alternates fastest.
//
// A 2^(k-p) fraction takes a full factorial in the first k - p ("base")
// factors and sets each of the p added factors to a product of base columns,
// written as a generator such as "E=ABCD" (factor letters A, B, ..., H, J, K,
// L, ... skipping I). Multiplying each generator through by its left-hand
// side gives a word of the defining relation (I = ABCDE); all products of
// these words form the defining relation, and the resolution is the length of
// its shortest word. Standard generators are those of the usual tables
// (Box, Hunter & Hunter; Montgomery, "Design and Analysis of Experiments",
// Table 8.14) and give the maximum resolution for 3 <= k <= 11.
#pragma once

#include <string>
#include <vector>

#include "doe/design.hpp"

namespace clod::doe {

// Letter of factor i (0-based): A..H, J, K, ... (I is skipped).
std::string factor_letter(int i);

// Full 2^k factorial in standard order.
Design full_factorial(int k, const std::vector<std::string>& names = {});

// Standard generators of a 2^(k-p) design ("E=ABCD", ...). p = 0 gives none.
// Throws if no standard fraction of that size is tabulated.
std::vector<std::string> standard_generators(int k, int p);

// 2^(k-p) design with the standard generators.
Design fractional_factorial(int k, int p, const std::vector<std::string>& names = {});

// 2^(k-p) design with explicit generators (p = generators.size()); the
// generated factors are the last p factors, in the order given.
Design fractional_factorial_with(int k, const std::vector<std::string>& generators,
                                 const std::vector<std::string>& names = {});

// Words of the full defining relation (2^p - 1 words, as letter strings,
// sorted by length then alphabetically).
std::vector<std::string> defining_relation(int k, const std::vector<std::string>& generators);

// Resolution of the fraction: length of the shortest defining word
// (k + 1, "full", when there are no generators).
int resolution(int k, const std::vector<std::string>& generators);

}  // namespace clod::doe
