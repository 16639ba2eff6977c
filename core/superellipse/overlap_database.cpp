#include "core/superellipse/overlap_database.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "kokkos_kernels/superellipse/overlap_parameters.hpp"

namespace sievelab::superellipse {

// Every superellipse is symmetric under a half turn, so with theta -> theta + pi the configuration is the point
// reflection of itself (same h_max, normals and contact point reversed), and with phi -> phi + pi particle j is
// unchanged (same h_max and normals). Only theta, phi in [0, pi) are solved; the other three quarters are copied.
OverlapGrids build_overlap_database(const ShapePair& pair, int n) {
  if (n < 4 || n % 2 != 0)
    throw std::invalid_argument("overlap database: grid size must be even and at least 4, got " + std::to_string(n));
  OverlapGrids g;
  g.n = n;
  const std::size_t size = static_cast<std::size_t>(n) * n;
  for (auto* v : {&g.h_max, &g.n0x, &g.n0y, &g.n1x, &g.n1y, &g.c0x, &g.c0y}) v->resize(size);
  const double step = 2.0 * M_PI / n;
  const int half = n / 2;
  for (int j = 0; j < half; ++j) {
    for (int k = 0; k < half; ++k) {
      const OverlapParameters p = exact_overlap_parameters(pair.i, pair.j, j * step, k * step);
      if (!p.ok())
        throw std::runtime_error(
            "overlap database: common-normal solve failed at theta = " + std::to_string(j * 360.0 / n) +
            " deg, phi = " + std::to_string(k * 360.0 / n) + " deg (eta_i = " + std::to_string(pair.i.eta) +
            ", eta_j = " + std::to_string(pair.j.eta) + ")");
      for (int dj = 0; dj < 2; ++dj) {
        const double sign = dj == 0 ? 1.0 : -1.0;
        for (int dk = 0; dk < 2; ++dk) {
          const std::size_t idx = static_cast<std::size_t>(j + dj * half) * n + (k + dk * half);
          g.h_max[idx] = p.h_max;
          g.n0x[idx] = sign * p.n0.x;
          g.n0y[idx] = sign * p.n0.y;
          g.n1x[idx] = sign * p.n1.x;
          g.n1y[idx] = sign * p.n1.y;
          g.c0x[idx] = sign * p.c0.x;
          g.c0y[idx] = sign * p.c0.y;
        }
      }
    }
  }
  return g;
}

}  // namespace sievelab::superellipse
