// Smoke test for a Kokkos install (any backend): fills a View in the default
// execution space with a KOKKOS_LAMBDA, scales it with a tagged functor, and
// reduces it twice (lambda and tagged functor). The sums are checked against
// the closed form  sum_{i<n} i = n(n-1)/2, which is exact in double for the n
// used here (all partial sums are integers below 2^53).
#include <Kokkos_Core.hpp>

#include <cstdio>

namespace sievelab::smoke {

using Vector = Kokkos::View<double*>;  // default execution / memory space

struct ScaleTag {};
struct SumTag {};

// Tagged functor: operator() overloads picked by the policy's work tag.
struct ScaleAndSum {
  Vector values;
  double factor;

  KOKKOS_INLINE_FUNCTION void operator()(ScaleTag, const int i) const {
    values(i) *= factor;
  }
  KOKKOS_INLINE_FUNCTION void operator()(SumTag, const int i,
                                         double& partial) const {
    partial += values(i);
  }
};

int run() {
  constexpr int n = 1 << 20;
  const double expected = 0.5 * static_cast<double>(n) * (n - 1);

  Vector values("values", n);
  Kokkos::parallel_for(
      "fill", Kokkos::RangePolicy<>(0, n),
      KOKKOS_LAMBDA(const int i) { values(i) = static_cast<double>(i); });

  double lambda_sum = 0.0;
  Kokkos::parallel_reduce(
      "sum", Kokkos::RangePolicy<>(0, n),
      KOKKOS_LAMBDA(const int i, double& partial) { partial += values(i); },
      lambda_sum);

  const ScaleAndSum functor{values, 2.0};
  Kokkos::parallel_for("scale", Kokkos::RangePolicy<ScaleTag>(0, n), functor);
  double functor_sum = 0.0;
  Kokkos::parallel_reduce("scaled_sum", Kokkos::RangePolicy<SumTag>(0, n),
                          functor, functor_sum);
  Kokkos::fence();

  std::printf("execution space: %s\n",
              Kokkos::DefaultExecutionSpace::name());
  std::printf("lambda sum:  %.1f (expected %.1f)\n", lambda_sum, expected);
  std::printf("functor sum: %.1f (expected %.1f)\n", functor_sum,
              2.0 * expected);
  const bool ok = lambda_sum == expected && functor_sum == 2.0 * expected;
  std::printf("%s\n", ok ? "OK" : "MISMATCH");
  return ok ? 0 : 1;
}

}  // namespace sievelab::smoke

int main(int argc, char* argv[]) {
  Kokkos::ScopeGuard guard(argc, argv);
  return sievelab::smoke::run();
}
