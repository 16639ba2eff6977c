#pragma once
// Elementary functions of the contact geometry in the forms that cost least on a CPU and a GPU, to full double
// precision or within a few units in the last place (no low-precision approximations):
//  - atan2 by the Cephes rational approximation of atan on |x| <= tan(pi/8) (S. L. Moshier, Cephes Math Library,
//    atan.c; error below 5e-16 rad, tests/superellipse/test_geometry.cpp), without the library's special-case
//    handling (infinities, signed zeros), which the contact geometry never needs;
//  - x^y for x >= 0 as exp(y ln x), with ln and exp written out here as straight-line code (no library call, no
//    table, no branch), so that a loop over contacts vectorises (table_contact_batch.hpp) and the compiler can
//    interleave the two surface points of a contact: the reductions and minimax polynomials of FreeBSD's
//    msun e_log.c and e_exp.c (Sun's fdlibm), each within one unit in the last place; x^y then has a relative error of
//    about (1 + |y ln x|) units in the last place (below 1e-13 for the arguments of Eq. 7.7).
#include <Kokkos_Macros.hpp>
#include <Kokkos_MathematicalFunctions.hpp>

#include <cstdint>
#include <cstring>

namespace sievelab::superellipse {

// atan(x) for x in [0, 1].
KOKKOS_FORCEINLINE_FUNCTION double atan_unit(double x) {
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
KOKKOS_FORCEINLINE_FUNCTION double fast_atan2(double y, double x) {
  constexpr double pi = 3.14159265358979323846, pi_2 = 1.57079632679489661923;
  const double ax = Kokkos::Experimental::fabs(x), ay = Kokkos::Experimental::fabs(y);
  const bool steep = ay > ax;
  const double big = steep ? ay : ax, small = steep ? ax : ay;
  double a = big > 0.0 ? atan_unit(small / big) : 0.0;
  if (steep) a = pi_2 - a;
  if (x < 0.0) a = pi - a;
  return y < 0.0 ? -a : a;
}

namespace detail {
KOKKOS_INLINE_FUNCTION std::uint64_t bits_of(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
KOKKOS_INLINE_FUNCTION double double_of(std::uint64_t b) {
  double x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}
constexpr double ln2_hi = 6.93147180369123816490e-01, ln2_lo = 1.90821492927058770002e-10;
constexpr double smallest_normal = 2.2250738585072014e-308;
}  // namespace detail

// ln x for a positive normal x (e_log.c): x = 2^k m with m in [sqrt(1/2), sqrt(2)), f = m - 1, s = f / (2 + f),
// ln m = f - f^2/2 + s (f^2/2 + R(s^2)), R the degree-7 minimax polynomial Lg1..Lg7.
KOKKOS_FORCEINLINE_FUNCTION double fast_log(double x) {
  constexpr std::uint64_t sqrt_half_bits = 0x3fe6a09e667f3bcdULL;  // sqrt(1/2)
  constexpr std::uint64_t one_bits = 0x3ff0000000000000ULL;
  // m is x's significand moved into [sqrt(1/2), sqrt(2)); k the matching exponent
  const std::uint64_t b = detail::bits_of(x) + (one_bits - sqrt_half_bits);
  const double k = static_cast<double>(static_cast<std::int64_t>(b >> 52) - 1023);
  const double f = detail::double_of((b & 0x000fffffffffffffULL) + sqrt_half_bits) - 1.0;
  const double s = f / (2.0 + f), z = s * s, w = z * z;
  const double t1 = w * (3.999999999940941908e-01 + w * (2.222219843214978396e-01 + w * 1.531383769920937332e-01));
  const double t2 = z * (6.666666666666735130e-01 +
                         w * (2.857142874366239149e-01 + w * (1.818357216161805012e-01 + w * 1.479819860511658591e-01)));
  const double hfsq = 0.5 * f * f;
  return k * detail::ln2_hi - ((hfsq - (s * (hfsq + t1 + t2) + k * detail::ln2_lo)) - f);
}

// e^z for z <= 709 (e_exp.c), 0 below -708 (where e^z leaves the normal range): z = k ln 2 + r, |r| <= ln(2) / 2,
// e^r = 1 + 2r / (R(r^2) - r) from the degree-5 minimax polynomial P1..P5, then times 2^k.
KOKKOS_FORCEINLINE_FUNCTION double fast_exp(double z) {
  constexpr double inv_ln2 = 1.44269504088896338700e+00, round_shift = 6755399441055744.0;  // 1.5 * 2^52
  const double kd = (z * inv_ln2 + round_shift) - round_shift;  // nearest integer (round-to-nearest mode)
  const double hi = z - kd * detail::ln2_hi, lo = kd * detail::ln2_lo, r = hi - lo, rr = r * r;
  const double c =
      r - rr * (1.66666666666666019037e-01 +
                rr * (-2.77777777770155933842e-03 +
                      rr * (6.61375632143793436117e-05 + rr * (-1.65339022054652515390e-06 + rr * 4.13813679705723846039e-08))));
  const double er = 1.0 - ((lo - (r * c) / (2.0 - c)) - hi);
  const std::int64_t k = static_cast<std::int64_t>(kd);
  const double scale = detail::double_of(static_cast<std::uint64_t>(k + 1023) << 52);  // 2^k, garbage below -1022
  return z < -708.0 ? 0.0 : er * scale;
}

// x^y for x >= 0 and y ln x <= 709 (Eq. 7.7 has y ln x <= 0: x <= 1 with y > 0, or x >= 1 with y < 0); 0 for
// x = 0 and for x below the smallest normal double (Eq. 7.7's x^y is then below 1e-34 for shapes with eta <= 10).
KOKKOS_FORCEINLINE_FUNCTION double pow_nonnegative(double x, double y) {
  const double z = y * fast_log(x >= detail::smallest_normal ? x : 1.0);
  return x >= detail::smallest_normal ? fast_exp(z) : 0.0;
}

}  // namespace sievelab::superellipse
