#include "core/sweep/lhs.hpp"

#include <cmath>
#include <random>
#include <utility>

namespace sievelab::sweep {
namespace {

// 53 random bits as a double in [0, 1).
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Uniform in [0, n) without modulo bias (rejection of the incomplete last block).
std::uint64_t below(std::mt19937_64& rng, std::uint64_t n) {
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t r;
  do r = rng();
  while (r >= limit);
  return r % n;
}

}  // namespace

std::vector<std::vector<double>> latin_hypercube(int n, int d, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> out(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(d)));
  std::vector<int> strata(static_cast<std::size_t>(n));
  for (int k = 0; k < d; ++k) {
    for (int i = 0; i < n; ++i) strata[i] = i;
    for (int i = n - 1; i > 0; --i)  // Fisher–Yates
      std::swap(strata[i], strata[below(rng, static_cast<std::uint64_t>(i) + 1)]);
    for (int i = 0; i < n; ++i) {
      const double u = (strata[i] + unit(rng)) / n;
      // (s + u)/n may round up to (s + 1)/n, the next stratum's edge; keep it inside its own
      out[i][k] = std::min(u, std::nextafter((strata[i] + 1.0) / n, 0.0));
    }
  }
  return out;
}

double scale_unit(double u, double lo, double hi, bool log_scale) {
  if (log_scale) return std::exp(std::log(lo) + u * (std::log(hi) - std::log(lo)));
  return lo + u * (hi - lo);
}

}  // namespace sievelab::sweep
