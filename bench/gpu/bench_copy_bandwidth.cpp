// Benchmark: the device's measured copy bandwidth, the roofline the DEM step is compared with (issue 9):
// a Kokkos kernel reading one View of doubles and writing another (read + write bytes per second), and
// Kokkos::deep_copy between two device Views, each the best of several repetitions.
//   bench_copy_bandwidth [MiB per array, default 2048]  -> one JSON object on stdout
#include <Kokkos_Core.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

int main(int argc, char** argv) {
  Kokkos::ScopeGuard guard(argc, argv);
  const double mib = argc > 1 ? std::atof(argv[1]) : 2048.0;
  const std::size_t n = static_cast<std::size_t>(mib * 1024 * 1024 / sizeof(double));
  using V = Kokkos::View<double*>;
  V a("a", n), b("b", n);
  Kokkos::deep_copy(a, 1.0);
  using clock = std::chrono::steady_clock;
  auto best = [&](auto&& body) {
    double t = 1e300;
    for (int rep = 0; rep < 10; ++rep) {
      Kokkos::fence();
      const auto t0 = clock::now();
      body();
      Kokkos::fence();
      t = std::min(t, std::chrono::duration<double>(clock::now() - t0).count());
    }
    return t;
  };
  const double t_kernel = best([&] {
    Kokkos::parallel_for("copy", Kokkos::RangePolicy<>(0, n), KOKKOS_LAMBDA(std::size_t i) { b(i) = a(i); });
  });
  const double t_deep = best([&] { Kokkos::deep_copy(b, a); });
  const double bytes = 2.0 * n * sizeof(double);  // read a, write b
  nlohmann::json j;
  j["backend"] = Kokkos::DefaultExecutionSpace::name();
  j["array_mib"] = mib;
  j["kernel_copy_GB_per_s"] = bytes / t_kernel / 1e9;
  j["deep_copy_GB_per_s"] = bytes / t_deep / 1e9;
  j["note"] = "bytes counted as read + write";
  std::printf("%s\n", j.dump().c_str());
  return 0;
}
