#pragma once
// Which Kokkos backend the tests run on: only Serial sums contact forces in a fixed order, so only there
// are two runs of the same scene equal bit for bit.
#include <Kokkos_Core.hpp>

#include <type_traits>

namespace sievelab::test {

inline bool is_serial() { return std::is_same<Kokkos::DefaultExecutionSpace, Kokkos::Serial>::value; }

}  // namespace sievelab::test
