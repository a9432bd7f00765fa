#include "solver/pair_gather.hpp"

#include <immintrin.h>

#include <bit>

#include "contact/contact_batch.hpp"

namespace clod {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "the gathers index a Vec3 array as doubles");
static_assert(sizeof(PairHistory::Spring) == 4 * sizeof(double),
              "the gathers index the springs as doubles, four a pair");

bool pair_gather_available() {
#if defined(__x86_64__) && defined(__GNUC__)
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
         __builtin_cpu_supports("avx512dq");
#else
  return false;
#endif
}

#if defined(__x86_64__) && defined(__GNUC__)

namespace {

#define CLOD_AVX512 __attribute__((target("avx512f,avx512vl,avx512dq")))

// Component c of eight Vec3s (or other records of `stride` doubles) at the indices idx.
CLOD_AVX512 inline __m512d gather_field(__mmask8 mask, __m256i idx, const double* base) {
  return _mm512_mask_i32gather_pd(_mm512_setzero_pd(), mask, idx, base, 8);
}

// d on a periodic axis of length L: d - L above L/2, d + L below -L/2 (Domain::minimum_image).
CLOD_AVX512 inline __m512d minimum_image(__m512d d, double length) {
  if (length == 0.0) return d;
  const __m512d half = _mm512_set1_pd(0.5 * length);
  const __m512d minus_half = _mm512_set1_pd(-(0.5 * length));
  const __m512d l = _mm512_set1_pd(length);
  const __mmask8 above = _mm512_cmp_pd_mask(d, half, _CMP_GT_OQ);
  const __mmask8 below = _mm512_cmp_pd_mask(d, minus_half, _CMP_LT_OQ);
  d = _mm512_mask_sub_pd(d, above, d, l);
  return _mm512_mask_add_pd(d, below & static_cast<__mmask8>(~above), d, l);
}

// The lanes of `keep`, packed, stored from lane `at` of field f (eight lanes written).
CLOD_AVX512 inline void put(const PairGatherOutput& out, std::size_t f, std::size_t at,
                            __mmask8 keep, __m512d v) {
  _mm512_storeu_pd(out.fields + f * out.stride + at, _mm512_maskz_compress_pd(keep, v));
}

}  // namespace

CLOD_AVX512 PairGatherProgress gather_pairs_vector(const PairGatherInput& in, std::size_t begin,
                                                   std::size_t end, const PairGatherOutput& out,
                                                   std::size_t lanes, std::size_t lane_limit,
                                                   std::vector<std::size_t>& to_clear) {
  const double* pos = &in.position[0].x;
  const double* vel = &in.velocity[0].x;
  const double* spin = &in.spin[0].x;
  const __m512d reach_extra = _mm512_set1_pd(in.reach_extra);
  const __m512i lane_index = _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256i spring_index = _mm256_setr_epi32(0, 4, 8, 12, 16, 20, 24, 28);
  std::size_t k = begin;
  while (k < end && lanes < lane_limit) {
    const std::size_t count = end - k < 8 ? end - k : 8;
    const auto valid = static_cast<__mmask8>((1u << count) - 1u);
    // The partners 16 pairs ahead, as the scalar gather asks for them: read through an index,
    // which the hardware prefetcher cannot follow.
    for (std::size_t a = k + 16; a < k + 16 + count && a < end; ++a) {
      const std::uint32_t ahead = in.partner[a];
      __builtin_prefetch(&in.position[ahead]);
      __builtin_prefetch(&in.velocity[ahead]);
      __builtin_prefetch(&in.spin[ahead]);
      __builtin_prefetch(&in.radius[ahead]);
      __builtin_prefetch(&in.mass[ahead]);
    }
    // The springs are read by gathers, which the hardware's stream prefetcher does not follow:
    // four groups ahead, two springs a line.
    if (k + 40 <= end) {
      for (int line = 0; line < 4; ++line) __builtin_prefetch(&in.spring[k + 32 + 2 * line]);
    }
    const __m256i j = _mm256_maskz_loadu_epi32(valid, in.partner + k);
    const __m256i i = _mm256_maskz_loadu_epi32(valid, in.row_of + (k - in.first_pair));
    const __m256i i3 = _mm256_add_epi32(_mm256_slli_epi32(i, 1), i);
    const __m256i j3 = _mm256_add_epi32(_mm256_slli_epi32(j, 1), j);
    const __m512d dx =
        minimum_image(_mm512_sub_pd(gather_field(valid, i3, pos), gather_field(valid, j3, pos)),
                      in.periodic_length[0]);
    const __m512d dy = minimum_image(
        _mm512_sub_pd(gather_field(valid, i3, pos + 1), gather_field(valid, j3, pos + 1)),
        in.periodic_length[1]);
    const __m512d dz = minimum_image(
        _mm512_sub_pd(gather_field(valid, i3, pos + 2), gather_field(valid, j3, pos + 2)),
        in.periodic_length[2]);
    const __m512d dist2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)),
                                        _mm512_mul_pd(dz, dz));
    const __m512d ri = gather_field(valid, i, in.radius);
    const __m512d rj = gather_field(valid, j, in.radius);
    const __m512d reach = _mm512_add_pd(_mm512_add_pd(ri, rj), reach_extra);
    // In reach unless dist2 >= reach^2, as the scalar test (a NaN separation stays in).
    const __mmask8 keep =
        _mm512_mask_cmp_pd_mask(valid, dist2, _mm512_mul_pd(reach, reach), _CMP_NGE_UQ);
    // Out of reach: only a pair that acted has a history and a share to clear.
    for (unsigned gone = valid & static_cast<unsigned>(~keep) & 0xffu; gone != 0;
         gone &= gone - 1) {
      const std::size_t pair = k + static_cast<std::size_t>(std::countr_zero(gone));
      if (in.bonded[pair] != 0) to_clear.push_back(pair);
    }
    if (keep != 0) {
      put(out, kBatchDx, lanes, keep, dx);
      put(out, kBatchDy, lanes, keep, dy);
      put(out, kBatchDz, lanes, keep, dz);
      put(out, kBatchDist2, lanes, keep, dist2);
      put(out, kBatchRi, lanes, keep, ri);
      put(out, kBatchRj, lanes, keep, rj);
      put(out, kBatchMi, lanes, keep, gather_field(keep, i, in.mass));
      put(out, kBatchMj, lanes, keep, gather_field(keep, j, in.mass));
      for (int c = 0; c < 3; ++c) {
        const __m512d dv =
            _mm512_sub_pd(gather_field(keep, i3, vel + c), gather_field(keep, j3, vel + c));
        put(out, kBatchDvx + static_cast<std::size_t>(c), lanes, keep, dv);
        put(out, kBatchWix + static_cast<std::size_t>(c), lanes, keep,
            gather_field(keep, i3, spin + c));
        put(out, kBatchWjx + static_cast<std::size_t>(c), lanes, keep,
            gather_field(keep, j3, spin + c));
      }
      // The eight pairs' springs are consecutive records of four doubles.
      const double* spring = &in.spring[k].tangential.x;
      put(out, kBatchXix, lanes, keep, gather_field(keep, spring_index, spring));
      put(out, kBatchXiy, lanes, keep, gather_field(keep, spring_index, spring + 1));
      put(out, kBatchXiz, lanes, keep, gather_field(keep, spring_index, spring + 2));
      put(out, kBatchRoot, lanes, keep, gather_field(keep, spring_index, spring + 3));
      const __m512i pairs =
          _mm512_add_epi64(_mm512_set1_epi64(static_cast<long long>(k)), lane_index);
      _mm512_storeu_si512(out.pair + lanes, _mm512_maskz_compress_epi64(keep, pairs));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(out.row + lanes),
                          _mm256_maskz_compress_epi32(keep, i));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(out.partner + lanes),
                          _mm256_maskz_compress_epi32(keep, j));
      lanes += static_cast<std::size_t>(std::popcount(static_cast<unsigned>(keep)));
    }
    k += count;
  }
  return {k, lanes};
}

#undef CLOD_AVX512

#else

PairGatherProgress gather_pairs_vector(const PairGatherInput&, std::size_t begin, std::size_t,
                                       const PairGatherOutput&, std::size_t lanes, std::size_t,
                                       std::vector<std::size_t>&) {
  return {begin, lanes};  // never called: pair_gather_available() is false
}

#endif

}  // namespace clod
