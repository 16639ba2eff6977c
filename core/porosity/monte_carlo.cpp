#include "core/porosity/monte_carlo.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/errors.hpp"

namespace sievelab::porosity {

MonteCarloEstimate monte_carlo_solid_fraction(const SphereSet& spheres, const Box& region, std::uint64_t points,
                                              std::uint64_t seed) {
  if (!region.valid()) throw InputError("Monte Carlo estimate: the box must have hi > lo on every axis");
  if (points == 0 || spheres.size() == 0) throw InputError("Monte Carlo estimate: needs points and spheres");
  const SphereSet all = with_periodic_images(spheres);
  // Cell grid over the region, cells as large as the largest diameter: a point's spheres are in its cell's
  // 3x3x3 neighbourhood. Spheres wholly outside the region are dropped.
  const double cell = 2 * *std::max_element(all.radius.begin(), all.radius.end());
  std::array<long, 3> n{};
  for (int a = 0; a < 3; ++a) n[a] = std::max(1L, static_cast<long>(std::ceil((region.hi[a] - region.lo[a]) / cell)));
  std::vector<std::vector<std::size_t>> cells(static_cast<std::size_t>(n[0] * n[1] * n[2]));
  const auto index = [&](const Vec3& p, int a) {
    return std::clamp(static_cast<long>(std::floor((p[a] - region.lo[a]) / cell)), 0L, n[a] - 1);
  };
  for (std::size_t i = 0; i < all.size(); ++i) {
    bool outside = false;
    for (int a = 0; a < 3; ++a)
      outside |= all.centre[i][a] + all.radius[i] < region.lo[a] || all.centre[i][a] - all.radius[i] > region.hi[a];
    if (outside) continue;
    cells[static_cast<std::size_t>((index(all.centre[i], 2) * n[1] + index(all.centre[i], 1)) * n[0] +
                                   index(all.centre[i], 0))]
        .push_back(i);
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uint64_t inside = 0;
  for (std::uint64_t k = 0; k < points; ++k) {
    Vec3 p;
    for (int a = 0; a < 3; ++a) p[a] = region.lo[a] + u(rng) * (region.hi[a] - region.lo[a]);
    const long cx = index(p, 0), cy = index(p, 1), cz = index(p, 2);
    bool hit = false;
    for (long z = std::max(0L, cz - 1); z <= std::min(n[2] - 1, cz + 1) && !hit; ++z)
      for (long y = std::max(0L, cy - 1); y <= std::min(n[1] - 1, cy + 1) && !hit; ++y)
        for (long x = std::max(0L, cx - 1); x <= std::min(n[0] - 1, cx + 1) && !hit; ++x)
          for (std::size_t i : cells[static_cast<std::size_t>((z * n[1] + y) * n[0] + x)]) {
            const double dx = p[0] - all.centre[i][0], dy = p[1] - all.centre[i][1], dz = p[2] - all.centre[i][2];
            if (dx * dx + dy * dy + dz * dz < all.radius[i] * all.radius[i]) {
              hit = true;
              break;
            }
          }
    inside += hit;
  }
  MonteCarloEstimate e;
  e.points = points;
  e.solid_fraction = static_cast<double>(inside) / static_cast<double>(points);
  e.standard_error = std::sqrt(e.solid_fraction * (1 - e.solid_fraction) / static_cast<double>(points));
  return e;
}

}  // namespace sievelab::porosity
