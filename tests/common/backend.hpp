#pragma once
// Which Kokkos backend the tests run on: only Serial sums contact forces in a fixed order, so only there
// are two runs of the same scene equal bit for bit.
#include <Kokkos_Core.hpp>

#include <type_traits>

namespace sievelab::test {

inline bool is_serial() { return std::is_same<Kokkos::DefaultExecutionSpace, Kokkos::Serial>::value; }

// Serial and OpenMP: kernels whose sums keep a fixed order on every host backend (the stable cell sort)
// are reproducible there bit for bit; on a GPU the sort and the atomics order vary from run to run.
inline bool is_host_backend() {
  return Kokkos::SpaceAccessibility<Kokkos::HostSpace, Kokkos::DefaultExecutionSpace::memory_space>::accessible;
}

}  // namespace sievelab::test
