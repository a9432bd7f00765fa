#pragma once
// CLOD_HD marks small functions that a CUDA backend compiles for host and device alike.
#if defined(__CUDACC__)
#define CLOD_HD __host__ __device__ inline
#else
#define CLOD_HD inline
#endif
