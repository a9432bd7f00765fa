#pragma once
// CLOD_HD marks small functions that a CUDA backend compiles for host and device alike.
// CLOD_HD_INLINE marks the few large ones that the pair and wall loops must inline: called out
// of line, their ContactInput is written to the stack field by field and read back in wider
// loads, and those loads wait for the stores (a failed store-to-load forward at every pair).
#if defined(__CUDACC__)
#define CLOD_HD __host__ __device__ inline
#define CLOD_HD_INLINE __host__ __device__ __forceinline__
#elif defined(__GNUC__)
#define CLOD_HD inline
#define CLOD_HD_INLINE inline __attribute__((always_inline))
#else
#define CLOD_HD inline
#define CLOD_HD_INLINE inline
#endif
