// Deterministic random numbers for run-order randomisation and optimiser
// starts. std::uniform_*_distribution and std::shuffle are implementation
// defined, so the same seed could give different designs with different
// standard libraries; these helpers use only the raw std::mt19937_64 stream,
// whose output the standard fixes.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace clod::doe {

// Uniform double in [0, 1): the top 53 bits of one 64-bit draw times 2^-53.
double uniform01(std::mt19937_64& rng);

// Uniform integer in [0, n) by rejection sampling (no modulo bias); n >= 1.
std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t n);

// Fisher-Yates permutation of 0..n-1: for i = n-1 .. 1 swap p[i] with
// p[uniform_below(i + 1)].
std::vector<int> random_permutation(int n, std::uint64_t seed);

}  // namespace clod::doe
