#pragma once
// The simulation box: periodic axes and the minimum-image convention.
#include "kokkos_kernels/types.hpp"

namespace sievelab {

struct Box {
  double lo[3] = {0, 0, 0};
  double hi[3] = {0, 0, 0};
  int periodic[3] = {0, 0, 0};

  KOKKOS_INLINE_FUNCTION double length(int a) const { return hi[a] - lo[a]; }

  // Shortest vector between two points on periodic axes (the box is at least two cut-offs long there).
  // Coordinates are wrapped at every neighbour rebuild and move less than skin/2 between rebuilds, so a
  // difference is within 1.5 box lengths and one conditional shift suffices (no floor() in the pair loop).
  KOKKOS_INLINE_FUNCTION Vec3 min_image(Vec3 d) const {
    double c[3] = {d.x, d.y, d.z};
    for (int a = 0; a < 3; ++a) {
      if (periodic[a]) {
        const double l = hi[a] - lo[a];
        if (c[a] > 0.5 * l) c[a] -= l;
        else if (c[a] < -0.5 * l) c[a] += l;
      }
    }
    return {c[0], c[1], c[2]};
  }

  // The same for any difference (host-side analyses of arbitrary coordinates).
  KOKKOS_INLINE_FUNCTION Vec3 min_image_any(Vec3 d) const {
    double c[3] = {d.x, d.y, d.z};
    for (int a = 0; a < 3; ++a) {
      if (periodic[a]) {
        const double l = hi[a] - lo[a];
        c[a] -= l * Kokkos::Experimental::floor(c[a] / l + 0.5);
      }
    }
    return {c[0], c[1], c[2]};
  }

  // Wraps a coordinate into [lo, hi) on periodic axes.
  KOKKOS_INLINE_FUNCTION double wrap(int a, double c) const {
    if (!periodic[a]) return c;
    const double l = hi[a] - lo[a];
    double r = c - l * Kokkos::Experimental::floor((c - lo[a]) / l);
    if (r >= hi[a]) r -= l;
    return r;
  }
};

}  // namespace sievelab
