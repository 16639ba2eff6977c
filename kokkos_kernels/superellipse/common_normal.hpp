#pragma once
// Exact common-normal (CN) contact of two superellipses (Eq. 7.9), device-callable.
//
// For a trial unit normal n (angle beta, from i towards j) let P_i be the point of i whose outward normal is n
// and P_j the point of j whose outward normal is -n (Eq. 7.7, so the first three lines of Eq. 7.9 hold by
// construction). With s(beta) = (P_i - P_j).n = h_i(n) + h_j(-n) - n.(x_j - x_i), the fourth line of Eq. 7.9,
// (P_i - P_j) x n = 0, is s'(beta) = (P_i - P_j).t = 0 (t = dn/dbeta): the CN points are the stationary points of
// the overlap along n, and s'' = rho_i + rho_j - s (radii of curvature at P_i, P_j). The solver returns the
// global minimum of s: the penetration depth d_n = |P_i - P_j| of the thesis when the particles overlap
// (the smallest of the CN solutions), and minus the gap when they are apart.
//
// Method: cold, s is sampled at `samples` angles, every sampled local minimum is bracketed and refined by Newton on
// s' with bisection safeguards (golden section on s where s' does not change sign), and the lowest wins. Warm, a
// local bracket around the previous normal is refined the same way, falling back to the cold search when none is
// found; it follows the local CN solution, which can differ from the global one when two minima compete (2 of
// 4000 pairs in bench/results/superellipse_speed_accuracy.json). A failed solve is reported in `status`, never as
// a number.
#include <Kokkos_Macros.hpp>
#include <Kokkos_MathematicalFunctions.hpp>

#include "kokkos_kernels/superellipse/shape.hpp"
#include "kokkos_kernels/superellipse/vec2.hpp"

namespace sievelab::superellipse {

enum class ContactStatus : int {
  converged = 0,
  not_converged = 1,  // no bracket or iteration limit: the result must not be used
  invalid_input = 2,  // non-finite state or a shape with eta <= 1 or a, b <= 0
};

// A rigid superellipse in the plane: centre position and orientation of its body x axis.
struct Body {
  Shape shape;
  Vec2 position;
  double angle;
};

// A body with the cosine and sine of its orientation (the DEM computes them once per particle and step).
struct OrientedBody {
  Shape shape;
  Vec2 position;
  double angle, c, s;
  OrientedBody() = default;
  // Five values, so that a braced Body {shape, position, angle} never converts to this silently.
  KOKKOS_INLINE_FUNCTION OrientedBody(const Shape& sh, Vec2 x, double a, double cos_a, double sin_a)
      : shape(sh), position(x), angle(a), c(cos_a), s(sin_a) {}
};

KOKKOS_INLINE_FUNCTION OrientedBody oriented(const Body& b) {
  return {b.shape, b.position, b.angle, Kokkos::Experimental::cos(b.angle), Kokkos::Experimental::sin(b.angle)};
}

struct ContactGeometry {
  ContactStatus status;
  double depth;         // d_n: > 0 when overlapping, -gap when separated
  Vec2 normal;          // unit normal from i towards j (world frame)
  Vec2 point;           // contact point (P_i + P_j) / 2
  double normal_angle;  // angle of `normal`: pass it back as the warm start of the next step (the exact solver and
                        // the Body overloads set it; the DEM's OrientedBody table lookup leaves it 0)
  int evaluations;      // support-point evaluations spent (cost diagnostics)
  KOKKOS_INLINE_FUNCTION bool ok() const { return status == ContactStatus::converged; }
};

struct CommonNormalOptions {
  int samples = 32;                // angles sampled by the cold (bracketing) search
  int max_iterations = 80;         // per bracket refinement
  int warm_newton_steps = 4;       // local brackets tried around a warm start before the cold search
  double angle_tolerance = 1e-12;  // on the normal angle (rad)
};

namespace detail {

constexpr double two_pi = 6.283185307179586476925286766559;

// Pair data that do not depend on the trial normal.
struct PreparedPair {
  Shape si, sj;
  Vec2 xi, xj;
  double ci, sni, cj, snj;
  double size;  // a_i + b_i + a_j + b_j: length scale of the tolerances on s'
};

struct OverlapSample {
  double s;               // overlap along n
  double ds;              // d s / d beta
  Vec2 pi, pj;            // world-frame surface points P_i, P_j
  Vec2 body_pi, body_pj;  // the same in each body frame (for the curvature)
};

KOKKOS_INLINE_FUNCTION PreparedPair prepare(const OrientedBody& i, const OrientedBody& j) {
  return {i.shape, j.shape, i.position, j.position, i.c, i.s, j.c, j.s,
          i.shape.a + i.shape.b + j.shape.a + j.shape.b};
}

KOKKOS_INLINE_FUNCTION OverlapSample overlap_along(const PreparedPair& p, double beta) {
  const Vec2 n = unit_from_angle(beta);
  const Vec2 t{-n.y, n.x};
  OverlapSample o;
  o.body_pi = surface_point_from_normal(p.si, rotate_back(n, p.ci, p.sni));
  o.body_pj = surface_point_from_normal(p.sj, rotate_back(-n, p.cj, p.snj));
  o.pi = p.xi + rotate(o.body_pi, p.ci, p.sni);
  o.pj = p.xj + rotate(o.body_pj, p.cj, p.snj);
  const Vec2 d = o.pi - o.pj;
  o.s = dot(d, n);
  o.ds = dot(d, t);
  return o;
}

KOKKOS_INLINE_FUNCTION double overlap_curvature(const PreparedPair& p, const OverlapSample& o) {
  return radius_of_curvature(p.si, o.body_pi) + radius_of_curvature(p.sj, o.body_pj) - o.s;
}

KOKKOS_INLINE_FUNCTION bool finite(double v) { return v == v && v - v == 0.0; }

KOKKOS_INLINE_FUNCTION ContactGeometry make_result(const OverlapSample& o, double beta, int evaluations) {
  ContactGeometry g;
  g.status = ContactStatus::converged;
  g.depth = o.s;
  g.normal = unit_from_angle(beta);
  g.point = 0.5 * (o.pi + o.pj);
  g.normal_angle = beta;
  g.evaluations = evaluations;
  return g;
}

KOKKOS_INLINE_FUNCTION ContactGeometry failed(ContactStatus status, int evaluations) {
  ContactGeometry g;
  g.status = status;
  g.depth = 0.0;
  g.normal = {0.0, 0.0};
  g.point = {0.0, 0.0};
  g.normal_angle = 0.0;
  g.evaluations = evaluations;
  return g;
}

// Newton on s'(beta) = 0 inside [lo, hi] where s'(lo) < 0 < s'(hi), safeguarded as in "rtsafe": bisection whenever
// the Newton step would leave the bracket, s'' is not positive and finite, or the step is not at most half the one
// before (slow convergence at a root of high multiplicity, e.g. tip on tip with eta near 1). A tiny Newton step can
// come from a huge s'' (flat sides, eta > 2) far from the root, so it ends the search only if s' changes sign
// across it.
KOKKOS_INLINE_FUNCTION bool refine_in_bracket(const PreparedPair& p, double lo, double hi,
                                              const CommonNormalOptions& opt, double& beta, OverlapSample& o,
                                              int& evaluations) {
  double dx_old = hi - lo, dx = dx_old;
  double x = 0.5 * (lo + hi);
  o = overlap_along(p, x);
  ++evaluations;
  for (int it = 0; it < opt.max_iterations; ++it) {
    if (!finite(o.ds)) return false;
    const double d2 = overlap_curvature(p, o);
    if (o.ds == 0.0) {
      if (!(d2 < 0.0)) {
        beta = x;
        return true;
      }
      // Exactly on a local maximum of s (symmetric tip-on-tip contact): step off it and go on.
      x += 1e-3 * (hi - lo);
      o = overlap_along(p, x);
      ++evaluations;
      continue;
    }
    if (o.ds < 0.0)
      lo = x;
    else
      hi = x;
    const bool newton_ok = finite(d2) && d2 > 0.0 && ((x - hi) * d2 - o.ds) * ((x - lo) * d2 - o.ds) < 0.0 &&
                           Kokkos::Experimental::fabs(2.0 * o.ds) <= Kokkos::Experimental::fabs(dx_old * d2);
    dx_old = dx;
    bool newton = false;
    if (newton_ok) {
      dx = o.ds / d2;
      if (Kokkos::Experimental::fabs(dx) < opt.angle_tolerance) {
        if (Kokkos::Experimental::fabs(o.ds) <= 1e-12 * p.size) {  // s' itself is negligible: converged at x
          beta = x;
          return true;
        }
        const double xn = x - dx;
        const double dlo = overlap_along(p, xn - 4.0 * opt.angle_tolerance).ds;
        const double dhi = overlap_along(p, xn + 4.0 * opt.angle_tolerance).ds;
        evaluations += 2;
        if (dlo <= 0.0 && dhi >= 0.0) {
          beta = xn;
          o = overlap_along(p, beta);
          ++evaluations;
          return true;
        }
      } else {
        x -= dx;
        newton = true;
      }
    }
    if (!newton) {
      dx = 0.5 * (hi - lo);
      x = lo + dx;
      if (dx < opt.angle_tolerance) {
        beta = x;
        o = overlap_along(p, beta);
        ++evaluations;
        return true;
      }
    }
    o = overlap_along(p, x);
    ++evaluations;
  }
  return false;
}

// Warm start: bracket the minimum of s locally around the previous normal (half-width 0.02 rad, widened four
// times by a factor 4) and refine there; false when no local bracket exists (then the cold search runs).
// This follows the CN solution continuously from step to step, as DEM codes do.
KOKKOS_INLINE_FUNCTION bool refine_near(const PreparedPair& p, double beta0, const CommonNormalOptions& opt,
                                        double& beta, OverlapSample& o, int& evaluations) {
  double w = 0.02;
  for (int k = 0; k < opt.warm_newton_steps && w < 1.5; ++k, w *= 4.0) {
    const double dlo = overlap_along(p, beta0 - w).ds, dhi = overlap_along(p, beta0 + w).ds;
    evaluations += 2;
    if (!finite(dlo) || !finite(dhi)) return false;
    if (dlo < 0.0 && dhi > 0.0) return refine_in_bracket(p, beta0 - w, beta0 + w, opt, beta, o, evaluations);
  }
  return false;
}

// Golden-section search for a minimum of s in [lo, hi] (derivative-free bracketing fallback, used when s' does not
// change sign across a sampled bracket). It stops at width 1e-8, where s is flat to rounding; a final Newton polish
// in a signed sub-bracket restores full accuracy when one exists.
KOKKOS_INLINE_FUNCTION bool golden_in_bracket(const PreparedPair& p, double lo, double hi,
                                              const CommonNormalOptions& opt, double& beta, OverlapSample& o,
                                              int& evaluations) {
  const double g = 0.38196601125010515;  // (3 - sqrt 5) / 2
  double x1 = lo + g * (hi - lo), x2 = hi - g * (hi - lo);
  double f1 = overlap_along(p, x1).s, f2 = overlap_along(p, x2).s;
  evaluations += 2;
  for (int it = 0; it < 4 * opt.max_iterations && hi - lo > 1e-8; ++it) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = lo + g * (hi - lo);
      f1 = overlap_along(p, x1).s;
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = hi - g * (hi - lo);
      f2 = overlap_along(p, x2).s;
    }
    ++evaluations;
    if (!finite(f1) || !finite(f2)) return false;
  }
  if (hi - lo > 1e-8) return false;
  const OverlapSample a = overlap_along(p, lo), b = overlap_along(p, hi);
  evaluations += 2;
  if (a.ds < 0.0 && b.ds > 0.0) return refine_in_bracket(p, lo, hi, opt, beta, o, evaluations);
  beta = 0.5 * (lo + hi);
  o = overlap_along(p, beta);
  ++evaluations;
  return true;
}

// A minimum of s inside [lo, hi], whose interior sample is not above the ends.
KOKKOS_INLINE_FUNCTION bool minimum_in_bracket(const PreparedPair& p, double lo, double hi,
                                               const CommonNormalOptions& opt, double& beta, OverlapSample& o,
                                               int& evaluations) {
  const double dlo = overlap_along(p, lo).ds, dhi = overlap_along(p, hi).ds;
  evaluations += 2;
  if (dlo < 0.0 && dhi > 0.0) return refine_in_bracket(p, lo, hi, opt, beta, o, evaluations);
  return golden_in_bracket(p, lo, hi, opt, beta, o, evaluations);
}

KOKKOS_INLINE_FUNCTION double wrap_angle(double a) {
  return a - two_pi * Kokkos::Experimental::floor(a / two_pi + 0.5);
}

}  // namespace detail

// Cold search: sample, bracket every sampled local minimum, refine, keep the lowest.
KOKKOS_INLINE_FUNCTION ContactGeometry solve_common_normal_cold(const detail::PreparedPair& p,
                                                                const CommonNormalOptions& opt, int evaluations) {
  const Vec2 L = p.xj - p.xi;
  const double base = (L.x == 0.0 && L.y == 0.0) ? 0.0 : Kokkos::Experimental::atan2(L.y, L.x);
  const int n = opt.samples < 8 ? 8 : (opt.samples > 64 ? 64 : opt.samples);
  const double h = detail::two_pi / n;
  double sk[64];
  for (int k = 0; k < n; ++k) {
    sk[k] = detail::overlap_along(p, base + h * k).s;
    if (!detail::finite(sk[k])) return detail::failed(ContactStatus::not_converged, evaluations + k + 1);
  }
  evaluations += n;
  bool found = false;
  double best_beta = 0.0;
  detail::OverlapSample best{};
  for (int k = 0; k < n; ++k) {
    const double prev = sk[(k + n - 1) % n];
    const double next = sk[(k + 1) % n];
    if (!(sk[k] <= prev && sk[k] < next)) continue;
    double beta = 0.0;
    detail::OverlapSample o;
    if (!detail::minimum_in_bracket(p, base + h * (k - 1), base + h * (k + 1), opt, beta, o, evaluations)) continue;
    if (!found || o.s < best.s) {
      found = true;
      best = o;
      best_beta = beta;
    }
  }
  if (!found) return detail::failed(ContactStatus::not_converged, evaluations);
  return detail::make_result(best, detail::wrap_angle(best_beta), evaluations);
}

// Exact CN contact of bodies i and j. `warm_angle` is the normal angle of the previous step (or any finite
// guess); pass `has_warm = false` for a cold solve.
KOKKOS_INLINE_FUNCTION ContactGeometry solve_common_normal(const OrientedBody& i, const OrientedBody& j,
                                                           bool has_warm = false, double warm_angle = 0.0,
                                                           const CommonNormalOptions& opt = CommonNormalOptions{}) {
  if (!is_valid_shape(i.shape) || !is_valid_shape(j.shape) || !detail::finite(i.position.x) ||
      !detail::finite(i.position.y) || !detail::finite(j.position.x) || !detail::finite(j.position.y) ||
      !detail::finite(i.angle) || !detail::finite(j.angle) || (has_warm && !detail::finite(warm_angle)))
    return detail::failed(ContactStatus::invalid_input, 0);
  const detail::PreparedPair p = detail::prepare(i, j);
  int evaluations = 0;
  if (has_warm) {
    double beta = 0.0;
    detail::OverlapSample o;
    if (detail::refine_near(p, warm_angle, opt, beta, o, evaluations))
      return detail::make_result(o, detail::wrap_angle(beta), evaluations);
  }
  return solve_common_normal_cold(p, opt, evaluations);
}

KOKKOS_INLINE_FUNCTION ContactGeometry solve_common_normal(const Body& i, const Body& j, bool has_warm = false,
                                                           double warm_angle = 0.0,
                                                           const CommonNormalOptions& opt = CommonNormalOptions{}) {
  return solve_common_normal(oriented(i), oriented(j), has_warm, warm_angle, opt);
}

// Onset of contact in the body frame of i (thesis Figure 7-2b): j has orientation phi and its centre lies along
// u = (cos theta, sin theta). Returns h_max (the centre distance at first touch) and the onset normal n0.
struct OnsetResult {
  ContactStatus status;
  double h_max;
  Vec2 normal;  // n0, body frame of i
  int evaluations;
  KOKKOS_INLINE_FUNCTION bool ok() const { return status == ContactStatus::converged; }
};

// Newton on the centre distance: d(L) = min_beta [H(beta) - L n.u] is concave and decreasing in L with
// d'(L) = -n*.u, so L <- L + d(L) / (n*.u) converges monotonically from the upper bound H(theta).
// Warm-started CN solves are used along the way and the converged distance is confirmed by a cold solve.
KOKKOS_INLINE_FUNCTION OnsetResult onset_contact(const Shape& si, const Shape& sj, double theta, double phi,
                                                 const CommonNormalOptions& opt = CommonNormalOptions{}) {
  OnsetResult r{ContactStatus::invalid_input, 0.0, {0.0, 0.0}, 0};
  if (!is_valid_shape(si) || !is_valid_shape(sj) || !detail::finite(theta) || !detail::finite(phi)) return r;
  const Vec2 u = unit_from_angle(theta);
  const double cphi = Kokkos::Experimental::cos(phi), sphi = Kokkos::Experimental::sin(phi);
  double L = support_function(si, u) + support_function(sj, rotate_back(-u, cphi, sphi));
  bool warm = false;
  double warm_angle = theta;
  const double tol = 1e-13 * L;
  for (int it = 0; it < 60; ++it) {
    const Body bi{si, {0.0, 0.0}, 0.0};
    const Body bj{sj, L * u, phi};
    const ContactGeometry g = solve_common_normal(bi, bj, warm, warm_angle, opt);
    r.evaluations += g.evaluations;
    if (!g.ok()) {
      r.status = g.status;
      return r;
    }
    const double nu = dot(g.normal, u);
    if (!(nu > 0.0)) {
      r.status = ContactStatus::not_converged;
      return r;
    }
    const double step = g.depth / nu;
    if (Kokkos::Experimental::fabs(step) <= tol) {
      if (warm) {  // confirm with a cold (global) solve at this distance
        warm = false;
        continue;
      }
      r.status = ContactStatus::converged;
      r.h_max = L + step;
      r.normal = g.normal;
      return r;
    }
    L += step;
    warm = true;
    warm_angle = g.normal_angle;
  }
  r.status = ContactStatus::not_converged;
  return r;
}

}  // namespace sievelab::superellipse
