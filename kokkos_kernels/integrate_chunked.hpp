#pragma once
// The kick-drift on host backends, vectorised (included by core/simulation_step.cpp only: the file compiled
// with -fopenmp-simd, core/CMakeLists.txt).
#include "kokkos_kernels/integrate.hpp"

namespace sievelab {

// `omp simd` (GCC with -fopenmp-simd, core/CMakeLists.txt): GCC's cost model finds the loop below too
// costly to vectorise (its rows are 3-vectors, interleaved in memory); measured, it is faster.
#if defined(__GNUC__) && !defined(__clang__) && !defined(__CUDACC__)
#define SIEVELAB_SIMD_LOOP _Pragma("omp simd")
#else
#define SIEVELAB_SIMD_LOOP
#endif

// The kick-drift on host backends, over work items of kRowsPerItem rows: the rows' updates in a loop the
// compiler vectorises (KickDriftKernel::row, the same arithmetic: the same numbers bit for bit), then the
// monitor over their displacements. GPUs launch KickDriftKernel a row a thread.
struct KickDriftChunked {
  using value_type = StepMonitor;
  static constexpr int kRowsPerItem = 256;
  KickDriftKernel k;
  int np = 0;

  static int items(int np) { return (np + kRowsPerItem - 1) / kRowsPerItem; }

  template <bool ClosingKick, bool LockRotation>
  void operator()(TagKickDrift<ClosingKick, LockRotation> tag, const int item, StepMonitor& mon) const {
    const int begin = item * kRowsPerItem;
    const int n = np - begin < kRowsPerItem ? np - begin : kRowsPerItem;
    double d2[kRowsPerItem];
    SIEVELAB_SIMD_LOOP
    for (int r = 0; r < n; ++r) d2[r] = k.row(tag, begin + r);
    for (int r = 0; r < n; ++r) k.monitor(begin + r, d2[r], mon);
  }
};

}  // namespace sievelab
