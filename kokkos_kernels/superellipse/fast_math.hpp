#pragma once
// Elementary functions of the contact geometry in the forms that cost least on a CPU and a GPU, to full double
// precision or within a few units in the last place (no low-precision approximations):
//  - atan2 by the Cephes rational approximation of atan on |x| <= tan(pi/8) (S. L. Moshier, Cephes Math Library,
//    atan.c; error below 5e-16 rad, tests/superellipse/test_geometry.cpp), without the library's special-case
//    handling (infinities, signed zeros), which the contact geometry never needs;
//  - x^y for x >= 0 as exp2(y log2 x) (relative error about |y log2 x| units in the last place, below 1e-13 for the
//    arguments of Eq. 7.7).
#include <Kokkos_Macros.hpp>
#include <Kokkos_MathematicalFunctions.hpp>

namespace sievelab::superellipse {

// atan(x) for x in [0, 1].
KOKKOS_INLINE_FUNCTION double atan_unit(double x) {
  constexpr double pi_4 = 0.78539816339744830962;
  double y0 = 0.0;
  if (x > 0.41421356237309504880) {  // tan(pi/8): atan x = pi/4 + atan((x - 1) / (x + 1))
    y0 = pi_4;
    x = (x - 1.0) / (x + 1.0);
  }
  const double z = x * x;
  const double p =
      (((-8.750608600031904122785e-1 * z - 1.615753718733365076637e1) * z - 7.500855792314704667340e1) * z -
       1.228866684490136173410e2) * z - 6.485021904942025371773e1;
  const double q = ((((z + 2.485846490142306297962e1) * z + 1.650270098316988542046e2) * z +
                     4.328810604912902668951e2) * z + 4.853903996359136964868e2) * z + 1.945506571482613964425e2;
  return y0 + x + x * z * p / q;
}

// Angle of (x, y) in (-pi, pi]; 0 for (0, 0).
KOKKOS_INLINE_FUNCTION double fast_atan2(double y, double x) {
  constexpr double pi = 3.14159265358979323846, pi_2 = 1.57079632679489661923;
  const double ax = Kokkos::Experimental::fabs(x), ay = Kokkos::Experimental::fabs(y);
  const bool steep = ay > ax;
  const double big = steep ? ay : ax, small = steep ? ax : ay;
  double a = big > 0.0 ? atan_unit(small / big) : 0.0;
  if (steep) a = pi_2 - a;
  if (x < 0.0) a = pi - a;
  return y < 0.0 ? -a : a;
}

// x^y for x >= 0 (0 for x = 0 and y > 0).
KOKKOS_INLINE_FUNCTION double pow_nonnegative(double x, double y) {
  return x > 0.0 ? Kokkos::Experimental::exp2(y * Kokkos::Experimental::log2(x)) : 0.0;
}

}  // namespace sievelab::superellipse
