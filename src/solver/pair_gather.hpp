#pragma once
// The pair loop's gather in vector registers: eight listed pairs at a time, across rows, into the
// batch's lanes (src/solver/pair_batch.hpp). The scalar gather copies a pair's inputs one at a
// time, and on a bed larger than the cache it waits for each partner's lines in turn (the loads
// of radius[j], mass[j] and the spring, docs/performance.md). Here the partners' data of eight
// pairs is asked for by one gather instruction per field, so that their misses overlap, and the
// pairs in reach are packed into consecutive lanes with a compress: no branch per pair, and no
// stores for the pairs out of reach.
//
// It writes the lanes the scalar gather writes, with the same doubles (the same subtractions and
// the same sum for |d|^2, without fused multiply-adds), in list order. The law and the filing
// after it do not know which gather filled the batch, so the results are bit for bit those of
// the scalar gather (`PairGather.*` and `PairBatch.*` tests).
//
// Plain functions on plain data. Compiled for AVX-512 (F, VL, DQ) whatever the build's target,
// and used only where the CPU has it (pair_gather_available()); elsewhere the scalar gather runs.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "math/vec3.hpp"
#include "neighbor/pair_history.hpp"

namespace clod {

/// What the vector gather reads: the particles' arrays, the list's partners and history, and for
/// each pair of the range its row (the first particle, i).
struct PairGatherInput {
  const Vec3* position = nullptr;
  const Vec3* velocity = nullptr;
  const Vec3* spin = nullptr;
  const double* radius = nullptr;
  const double* mass = nullptr;
  const std::uint32_t* partner = nullptr;  ///< per pair of the list
  const PairHistory::Spring* spring = nullptr;
  const std::uint8_t* bonded = nullptr;  ///< per pair: its history holds a contact
  /// Row of pair k at row_of[k - first_pair], for the pairs of the range gathered.
  const std::uint32_t* row_of = nullptr;
  std::size_t first_pair = 0;
  /// Added to r_i + r_j for the reach (the cohesive gap bound, or 0 without cohesion).
  double reach_extra = 0.0;
  /// Per axis: its length where periodic (minimum image), 0 where not.
  double periodic_length[3] = {0.0, 0.0, 0.0};
};

/// Where the gather writes: field f of lane l at fields[f * stride + l] (ContactBatchField), and
/// each lane's pair, row and partner. Room for `lane_limit + 7` lanes.
struct PairGatherOutput {
  double* fields = nullptr;
  std::size_t stride = 0;
  std::size_t* pair = nullptr;
  std::uint32_t* row = nullptr;
  std::uint32_t* partner = nullptr;
};

/// How far a call went: the first pair not gathered, and the lanes filled so far.
struct PairGatherProgress {
  std::size_t next_pair = 0;
  std::size_t lanes = 0;
};

/// Whether this CPU runs the vector gather.
bool pair_gather_available();

/// Gathers the pairs in reach among [begin, end), eight at a time, into lanes from `lanes` on,
/// until the lanes reach `lane_limit` or the range ends. Pairs out of reach whose history holds a
/// contact are appended to `to_clear` (the caller empties their history and shares). Needs
/// pair_gather_available().
PairGatherProgress gather_pairs_vector(const PairGatherInput& in, std::size_t begin,
                                       std::size_t end, const PairGatherOutput& out,
                                       std::size_t lanes, std::size_t lane_limit,
                                       std::vector<std::size_t>& to_clear);

}  // namespace clod
