#pragma once
// Reductions whose result stays in device memory, for the host to read later with the step's one
// synchronisation (core/simulation_step.cpp), so that a launch does not wait for its kernel.
// Kokkos 3.4's OpenMPTarget backend writes a reduction's result on the host side of the target region
// (`*result_ptr = result`): a result in device memory crashes it (segfault in the first pair-force launch on
// an H100, 2026-12-14). On that backend the result is reduced into host memory and then copied to the view.
#include "kokkos_kernels/types.hpp"

namespace sievelab {

// out = the largest value the kernel reduces (Kokkos::Max).
template <class Policy, class Kernel>
void reduce_max_to_device(const char* name, const Policy& policy, const Kernel& k, const DeviceScalar& out) {
#ifdef KOKKOS_ENABLE_OPENMPTARGET
  double h = 0;
  Kokkos::parallel_reduce(name, policy, k, Kokkos::Max<double>(h));
  Kokkos::deep_copy(out, h);
#else
  Kokkos::parallel_reduce(name, policy, k, Kokkos::Max<double, MemSpace>(out));
#endif
}

// out = the kernel's own reduction (its value_type's join and init).
template <class Policy, class Kernel, class OutView>
void reduce_to_device(const char* name, const Policy& policy, const Kernel& k, const OutView& out) {
#ifdef KOKKOS_ENABLE_OPENMPTARGET
  typename OutView::non_const_value_type h;
  Kokkos::parallel_reduce(name, policy, k, h);
  Kokkos::deep_copy(out, Kokkos::View<typename OutView::non_const_value_type, Kokkos::HostSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>>(&h));
#else
  Kokkos::parallel_reduce(name, policy, k, out);
#endif
}

// Kokkos 3.4's CUDA parallel_reduce over a RangePolicy launches at most as many blocks as a block has
// threads (Kokkos_Cuda_Parallel.hpp: "grid.x <= block.y"), 256 × 256 threads, each looping over rows: a
// quarter of an H100's resident threads, and the pair kernel reached 23 % occupancy under ncu
// (bench/results/ncu_pair_kernel_fp64_minblocks4_h100.txt, grid 256, 0.48 waves per SM). Where the host
// only asks whether a kernel's largest value passed a threshold (the overlap limit), the kernel can run as
// a parallel_for over every row instead: a row's value goes into `out` with an atomic max only when it
// passes the threshold (a step that does so is a failing one), and `out` is zeroed before the launch
// (Simulation::compute_forces). The kernel and its forces are the same; only the monitor's value differs
// below the threshold (0 instead of the largest ratio), which the host never reads.
template <class Kernel>
struct MaxAboveAsFor {
  Kernel k;
  double* out;
  double threshold;
  template <class Tag>
  KOKKOS_INLINE_FUNCTION void operator()(Tag tag, const int i) const {
    double m = 0;
    k(tag, i, m);
    if (m > threshold) Kokkos::atomic_fetch_max(out, m);
  }
};

// out = the kernel's largest value (reduce_max_to_device), or, with as_for_above ≥ 0, only a value above
// it (MaxAboveAsFor, `out` zeroed before).
template <class Policy, class Kernel>
void max_to_device(const char* name, const Policy& policy, const Kernel& k, const DeviceScalar& out, double as_for_above) {
  if (as_for_above >= 0)
    Kokkos::parallel_for(name, policy, MaxAboveAsFor<Kernel>{k, out.data(), as_for_above});
  else
    reduce_max_to_device(name, policy, k, out);
}

}  // namespace sievelab
