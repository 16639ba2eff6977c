#pragma once
// Superellipse geometry in the body frame (thesis chapter 7.2.1), device-callable.
// |x/a|^eta + |y/b|^eta = 1, with a along the body x axis and b along the body y axis.
#include <Kokkos_Macros.hpp>
#include <Kokkos_MathematicalFunctions.hpp>

#include "kokkos_kernels/superellipse/fast_math.hpp"
#include "kokkos_kernels/superellipse/vec2.hpp"

namespace sievelab::superellipse {

struct Shape {
  double a;    // semi-axis along body x
  double b;    // semi-axis along body y
  double eta;  // squareness, eta > 1 (convex)
};

// Shape from squareness and aspect ratio alpha = a / b (thesis convention a >= b).
KOKKOS_INLINE_FUNCTION Shape make_shape(double eta, double alpha, double a = 1.0) { return {a, a / alpha, eta}; }

KOKKOS_INLINE_FUNCTION bool is_valid_shape(const Shape& s) {
  return s.eta > 1.0 && s.a > 0.0 && s.b > 0.0 && s.eta < 1.0e6;
}

namespace detail {
KOKKOS_INLINE_FUNCTION double sign_of(double v) { return v < 0.0 ? -1.0 : 1.0; }
KOKKOS_INLINE_FUNCTION double abs_pow(double v, double e) {
  return Kokkos::Experimental::pow(Kokkos::Experimental::fabs(v), e);
}
}  // namespace detail

// Eq. 7.1: f(x, y) = |x/a|^eta + |y/b|^eta - 1 (negative inside, zero on the surface).
KOKKOS_INLINE_FUNCTION double implicit_function(const Shape& s, Vec2 p) {
  return detail::abs_pow(p.x / s.a, s.eta) + detail::abs_pow(p.y / s.b, s.eta) - 1.0;
}

// Eq. 7.5: surface point for the intermediate parameter varphi in [0, 2 pi).
KOKKOS_INLINE_FUNCTION Vec2 parametric_point(const Shape& s, double varphi) {
  const double c = Kokkos::Experimental::cos(varphi);
  const double sn = Kokkos::Experimental::sin(varphi);
  return {s.a * detail::abs_pow(c, 2.0 / s.eta) * detail::sign_of(c),
          s.b * detail::abs_pow(sn, 2.0 / s.eta) * detail::sign_of(sn)};
}

// Eq. 7.6: outward unit normal at the point of parameter varphi (Eq. 7.4 with Eq. 7.5).
KOKKOS_INLINE_FUNCTION Vec2 parametric_normal(const Shape& s, double varphi) {
  const double c = Kokkos::Experimental::cos(varphi);
  const double sn = Kokkos::Experimental::sin(varphi);
  const double e = 2.0 * (s.eta - 1.0) / s.eta;
  const Vec2 g{s.eta / s.a * detail::abs_pow(c, e) * detail::sign_of(c),
               s.eta / s.b * detail::abs_pow(sn, e) * detail::sign_of(sn)};
  return (1.0 / norm(g)) * g;  // 1/K
}

// Which form of Eq. 7.7 below a shape takes: a caller that knows it for a whole loop of contacts passes it as a
// template argument, so that the loop has no branch on the shape (table_contact_batch.hpp); `any` decides per call.
enum class Squareness { any, ellipse, three_halves, three, general };

KOKKOS_INLINE_FUNCTION Squareness squareness_of(const Shape& s) {
  return s.eta == 2.0 ? Squareness::ellipse
                      : (s.eta == 1.5 ? Squareness::three_halves : (s.eta == 3.0 ? Squareness::three : Squareness::general));
}

// Eq. 7.7 then Eq. 7.5: the surface point whose outward normal is the unit vector n (body frame).
// With u = |n_x a / eta|, v = |n_y b / eta| and q = eta / (eta - 1), Eq. 7.7 gives cos(varphi) = u^(q/2) / r,
// sin(varphi) = v^(q/2) / r, r^2 = u^q + v^q, and Eq. 7.5 then x = a cos(varphi)^(2/eta) = a u^(q-1) r^(-2/eta)
// (likewise y). Since q / eta = q - 1, u^(q-1) r^(-2/eta) = (1 + (v/u)^q)^(-1/eta) exactly: with the ratio
// k = min(u, v) / max(u, v) <= 1 and t = k^(q-1), the larger component is (1 + t k)^(-1/eta) and the smaller one
// t times that. No trigonometric call; t is k^2 or sqrt(k) for eta = 1.5 or 3, a power (fast_math.hpp) otherwise;
// the ellipse (eta = 2) needs one square root. Q must be squareness_of(s) or `any`.
template <Squareness Q = Squareness::any>
KOKKOS_FORCEINLINE_FUNCTION Vec2 surface_point_from_normal(const Shape& s, Vec2 n) {
  if constexpr (Q == Squareness::any) {
    switch (squareness_of(s)) {
      case Squareness::ellipse: return surface_point_from_normal<Squareness::ellipse>(s, n);
      case Squareness::three_halves: return surface_point_from_normal<Squareness::three_halves>(s, n);
      case Squareness::three: return surface_point_from_normal<Squareness::three>(s, n);
      default: return surface_point_from_normal<Squareness::general>(s, n);
    }
  } else if constexpr (Q == Squareness::ellipse) {  // (a^2 n_x, b^2 n_y) / |(a n_x, b n_y)|
    const double u = n.x * s.a, v = n.y * s.b;
    const double r = 1.0 / Kokkos::Experimental::sqrt(u * u + v * v);
    return {s.a * u * r, s.b * v * r};
  } else {
    const double u = Kokkos::Experimental::fabs(n.x * s.a), v = Kokkos::Experimental::fabs(n.y * s.b);  // times eta
    const bool x_major = u >= v;
    const double big = x_major ? u : v, small = x_major ? v : u;
    const double k = big > 0.0 ? small / big : 0.0;
    double t;  // k^(q-1)
    if constexpr (Q == Squareness::three_halves)
      t = k * k;
    else if constexpr (Q == Squareness::three)
      t = Kokkos::Experimental::sqrt(k);
    else
      t = pow_nonnegative(k, 1.0 / (s.eta - 1.0));
    const double major = pow_nonnegative(1.0 + t * k, -1.0 / s.eta);
    const double minor = t * major;
    return {s.a * (x_major ? major : minor) * detail::sign_of(n.x),
            s.b * (x_major ? minor : major) * detail::sign_of(n.y)};
  }
}

// Support function h(n) = max over the shape of p.n, reached at the surface point of normal n.
KOKKOS_INLINE_FUNCTION double support_function(const Shape& s, Vec2 n) {
  return dot(n, surface_point_from_normal(s, n));
}

// Radius of curvature at a surface point p (body frame), from Eq. 7.1: rho = |grad f|^3 / (f_xx f_y^2 + f_yy f_x^2)
//   = a^2 b^2 (X^(2eta-2)/a^2 + Y^(2eta-2)/b^2)^(3/2) / ((eta-1) (X Y)^(eta-2)),  X = |x/a|, Y = |y/b|.
// It is 0 at the tips of a shape with eta < 2 and infinite at the flat sides when eta > 2.
KOKKOS_INLINE_FUNCTION double radius_of_curvature(const Shape& s, Vec2 p) {
  const double X = Kokkos::Experimental::fabs(p.x / s.a);
  const double Y = Kokkos::Experimental::fabs(p.y / s.b);
  const double gx = Kokkos::Experimental::pow(X, s.eta - 1.0) / s.a;
  const double gy = Kokkos::Experimental::pow(Y, s.eta - 1.0) / s.b;
  const double g2 = gx * gx + gy * gy;
  return g2 * Kokkos::Experimental::sqrt(g2) /
         ((s.eta - 1.0) * Kokkos::Experimental::pow(X * Y, s.eta - 2.0) / (s.a * s.a * s.b * s.b));
}

// Eq. 7.1 in polar form: distance from the centre to the surface along the body direction angle t.
KOKKOS_INLINE_FUNCTION double polar_radius(const Shape& s, double t) {
  return Kokkos::Experimental::pow(detail::abs_pow(Kokkos::Experimental::cos(t) / s.a, s.eta) +
                                       detail::abs_pow(Kokkos::Experimental::sin(t) / s.b, s.eta),
                                   -1.0 / s.eta);
}

// Radius of the circumscribed circle (Table 7-2 note: R_i, R_j of the Hertz law; Table 7-3: D = 2 R).
// Largest of a, b and, for eta > 2, the corner maximum of x^2 + y^2 on Eq. 7.1 (Lagrange condition
// (X/Y)^(eta-2) = (a/b)^2 with X = |x/a|, Y = |y/b|).
KOKKOS_INLINE_FUNCTION double circumscribed_radius(const Shape& s) {
  double r = s.a > s.b ? s.a : s.b;
  if (s.eta > 2.0) {
    const double k = Kokkos::Experimental::pow(s.a / s.b, 2.0 / (s.eta - 2.0));
    const double Y = Kokkos::Experimental::pow(1.0 + Kokkos::Experimental::pow(k, s.eta), -1.0 / s.eta);
    const double X = k * Y;
    const double rc = Kokkos::Experimental::sqrt(s.a * s.a * X * X + s.b * s.b * Y * Y);
    r = rc > r ? rc : r;
  }
  return r;
}

}  // namespace sievelab::superellipse
