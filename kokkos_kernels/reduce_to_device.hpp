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

}  // namespace sievelab
