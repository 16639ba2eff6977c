#pragma once
// Sphere sets with known solid fractions for the porosity tests.
#include <cmath>
#include <random>

#include "core/porosity/spheres.hpp"

namespace sievelab::test {

// n^3 touching spheres of radius a/2 on a simple cubic lattice of spacing a, box [lo, lo + n a]^3:
// solid fraction pi/6.
inline porosity::SphereSet simple_cubic(int n, double a, const porosity::Vec3& lo) {
  porosity::SphereSet s;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        s.centre.push_back({lo[0] + (i + 0.5) * a, lo[1] + (j + 0.5) * a, lo[2] + (k + 0.5) * a});
        s.radius.push_back(0.5 * a);
      }
  s.box = {lo, {lo[0] + n * a, lo[1] + n * a, lo[2] + n * a}};
  s.has_box = true;
  return s;
}

// Random sequential addition of non-overlapping spheres with radii uniform in [rmin, rmax] into a cube of
// side L, periodic on every axis (minimum-image overlap test), until `tries` attempts are spent.
inline porosity::SphereSet random_packing(double L, double rmin, double rmax, int tries, unsigned seed) {
  porosity::SphereSet s;
  s.box = {{0, 0, 0}, {L, L, L}};
  s.has_box = true;
  s.periodic = {true, true, true};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  for (int t = 0; t < tries; ++t) {
    const porosity::Vec3 c{u(rng) * L, u(rng) * L, u(rng) * L};
    const double r = rmin + (rmax - rmin) * u(rng);
    bool ok = true;
    for (std::size_t i = 0; i < s.size() && ok; ++i) {
      double d2 = 0;
      for (int a = 0; a < 3; ++a) {
        double d = c[a] - s.centre[i][a];
        d -= L * std::round(d / L);
        d2 += d * d;
      }
      ok = d2 >= (r + s.radius[i]) * (r + s.radius[i]);
    }
    if (!ok) continue;
    s.centre.push_back(c);
    s.radius.push_back(r);
  }
  return s;
}

}  // namespace sievelab::test
