#pragma once
// Vector loops on host backends. `SIEVELAB_SIMD_LOOP(clauses)` marks a loop `omp simd` (GCC, in a file compiled
// with -fopenmp-simd): GCC's cost model finds some of this project's loops too costly to vectorise; measured, they
// are faster. Elsewhere (CUDA, other compilers) it expands to nothing.
#if defined(__GNUC__) && !defined(__clang__) && !defined(__CUDACC__)
#define SIEVELAB_SIMD_LOOP(clauses) _Pragma(SIEVELAB_STRINGIFY(omp simd clauses))
#else
#define SIEVELAB_SIMD_LOOP(clauses)
#endif
#define SIEVELAB_STRINGIFY(x) #x
#define SIEVELAB_RESTRICT __restrict__
