#pragma once
// Evaluation of a built Fourier table (thesis 7.2.3), device-callable: bilinear interpolation (Eq. 7.14) of the
// grids that the truncated inverse series (Eq. 7.13) gives at the 1-degree nodes, then the contact geometry.
// The grids are plain pointers, so the same view works on host vectors or on Kokkos Views (device memory).
#include <Kokkos_Macros.hpp>
#include <Kokkos_MathematicalFunctions.hpp>

#include "kokkos_kernels/superellipse/common_normal.hpp"
#include "kokkos_kernels/superellipse/overlap_parameters.hpp"

namespace sievelab::superellipse {

// Node values interleaved per node, [(theta_index * n + phi_index) * 7 + c] with c = 0..6 for h_max, n0x, n0y,
// n1x, n1y, c0x, c0y, so that one lookup reads 4 neighbouring nodes instead of 28 scattered values.
constexpr int kTableComponents = 7;

struct FourierTableView {
  int n;                // nodes per angle (360 for 1-degree steps); row index theta, column index phi
  const double* nodes;  // n * n * kTableComponents values
  double length_scale;  // multiplies h_max: (particle size) / (size the table was built for)
};

// Cell of (theta, phi) in radians (any range): lower node indices and the fractions of Eq. 7.14.
struct TableCell {
  int j, k, j1, k1;
  double dt, df;
};

KOKKOS_INLINE_FUNCTION TableCell table_cell(int n, double theta, double phi) {
  const double to_index = n / detail::two_pi;
  double t = theta * to_index, f = phi * to_index;
  t -= n * Kokkos::Experimental::floor(t / n);
  f -= n * Kokkos::Experimental::floor(f / n);
  int j = static_cast<int>(t), k = static_cast<int>(f);
  if (j >= n) j = n - 1;  // t == n after rounding
  if (k >= n) k = n - 1;
  return {j, k, j + 1 == n ? 0 : j + 1, k + 1 == n ? 0 : k + 1, t - j, f - k};
}

// Eq. 7.14: [1 - dt, dt] [[X_jk, X_jk+1], [X_j+1k, X_j+1k+1]] [1 - df, df]^T for values X[node * stride].
KOKKOS_INLINE_FUNCTION double bilinear(const double* X, int n, int stride, const TableCell& c) {
  return (1.0 - c.dt) * ((1.0 - c.df) * X[(c.j * n + c.k) * stride] + c.df * X[(c.j * n + c.k1) * stride]) +
         c.dt * ((1.0 - c.df) * X[(c.j1 * n + c.k) * stride] + c.df * X[(c.j1 * n + c.k1) * stride]);
}

// Eq. 7.14 on a single grid X[theta_index * n + phi_index], angles in radians.
KOKKOS_INLINE_FUNCTION double interpolate_table(const double* X, int n, double theta, double phi) {
  return bilinear(X, n, 1, table_cell(n, theta, phi));
}

KOKKOS_INLINE_FUNCTION OverlapParameters table_overlap_parameters(const FourierTableView& tv, double theta,
                                                                  double phi) {
  const TableCell c = table_cell(tv.n, theta, phi);
  const int m = kTableComponents;
  OverlapParameters r;
  r.status = ContactStatus::converged;
  r.h_max = tv.length_scale * bilinear(tv.nodes, tv.n, m, c);
  r.n0 = {bilinear(tv.nodes + 1, tv.n, m, c), bilinear(tv.nodes + 2, tv.n, m, c)};
  r.n1 = {bilinear(tv.nodes + 3, tv.n, m, c), bilinear(tv.nodes + 4, tv.n, m, c)};
  r.c0 = {tv.length_scale * bilinear(tv.nodes + 5, tv.n, m, c), tv.length_scale * bilinear(tv.nodes + 6, tv.n, m, c)};
  return r;
}

// Contact geometry of bodies i and j from the table of the ordered shape pair (shape of i, shape of j).
// The normal is interpolated linearly in delta_h between n0 and n1 (n1 beyond 5 %, thesis 7.2.3); P_i and P_j then
// follow from Eq. 7.7 and d_n = (P_i - P_j).n. Apart (delta_h <= 0), depth is the estimated gap
// -(L - h_max) n0.u, which is negative.
KOKKOS_INLINE_FUNCTION ContactGeometry table_contact(const FourierTableView& tv, const Body& i, const Body& j) {
  const double ci = Kokkos::Experimental::cos(i.angle), si = Kokkos::Experimental::sin(i.angle);
  const Vec2 L = j.position - i.position;
  const Vec2 Lb = rotate_back(L, ci, si);
  const double dist = norm(L);
  const double theta = Kokkos::Experimental::atan2(Lb.y, Lb.x);
  const OverlapParameters op = table_overlap_parameters(tv, theta, j.angle - i.angle);
  const double dh = (op.h_max - dist) / op.h_max;
  ContactGeometry g;
  g.status = ContactStatus::converged;
  g.evaluations = 1;
  Vec2 nb;
  if (dh <= 0.0) {
    nb = (1.0 / norm(op.n0)) * op.n0;
    g.normal = rotate(nb, ci, si);
    g.depth = (op.h_max - dist) * dot(nb, (1.0 / dist) * Lb);
    g.point = i.position + ((1.0 / dist) * op.h_max * 0.5) * L;
    g.normal_angle = Kokkos::Experimental::atan2(g.normal.y, g.normal.x);
    return g;
  }
  const double w = dh < kReferenceOverlapRatio ? dh / kReferenceOverlapRatio : 1.0;
  nb = op.n0 + w * (op.n1 - op.n0);
  nb = (1.0 / norm(nb)) * nb;
  const Vec2 n = rotate(nb, ci, si);
  const double cj = Kokkos::Experimental::cos(j.angle), sj = Kokkos::Experimental::sin(j.angle);
  const Vec2 pi = i.position + rotate(surface_point_from_normal(i.shape, nb), ci, si);
  const Vec2 pj = j.position + rotate(surface_point_from_normal(j.shape, rotate_back(-n, cj, sj)), cj, sj);
  g.normal = n;
  g.depth = dot(pi - pj, n);
  g.point = 0.5 * (pi + pj);
  g.normal_angle = Kokkos::Experimental::atan2(n.y, n.x);
  return g;
}

// Binary mixtures (thesis Figure 7-15: three tables, A-A, B-B and A-B): the A-B table is built in the frame of
// the A particle. When i carries shape B, the table is evaluated with the roles exchanged and the normal reversed,
// so the result still has its normal from i to j.
KOKKOS_INLINE_FUNCTION ContactGeometry table_contact_either_order(const FourierTableView& tv, const Body& i,
                                                                  const Body& j, bool i_has_second_shape) {
  if (!i_has_second_shape) return table_contact(tv, i, j);
  ContactGeometry g = table_contact(tv, j, i);
  g.normal = -g.normal;
  g.normal_angle = Kokkos::Experimental::atan2(g.normal.y, g.normal.x);
  return g;
}

// Linearised table contact (beyond the thesis: no Eq. 7.7, so no powers). Since d_n(L) = min_beta [H - L n.u] has
// d d_n / dL = -n*(L).u and n* moves linearly in delta_h (thesis 7.2.3), the trapezoidal rule gives
// d_n = (h_max - L) (n0.u + n.u) / 2, exact to second order in delta_h. The contact point moves from the tabulated
// onset point c0 by half of j's approach: c = c0 - (h_max - L) u / 2 (body frame of i).
KOKKOS_INLINE_FUNCTION ContactGeometry table_contact_linearised(const FourierTableView& tv, const Body& i,
                                                                const Body& j) {
  const double ci = Kokkos::Experimental::cos(i.angle), si = Kokkos::Experimental::sin(i.angle);
  const Vec2 L = j.position - i.position;
  const Vec2 Lb = rotate_back(L, ci, si);
  const double dist = norm(L);
  const Vec2 u = (1.0 / dist) * Lb;
  const OverlapParameters op = table_overlap_parameters(tv, Kokkos::Experimental::atan2(Lb.y, Lb.x), j.angle - i.angle);
  const double gap = op.h_max - dist;  // > 0 when overlapping
  const double dh = gap / op.h_max;
  const double w = dh <= 0.0 ? 0.0 : (dh < kReferenceOverlapRatio ? dh / kReferenceOverlapRatio : 1.0);
  const Vec2 n0 = (1.0 / norm(op.n0)) * op.n0;
  Vec2 nb = op.n0 + w * (op.n1 - op.n0);
  nb = (1.0 / norm(nb)) * nb;
  ContactGeometry g;
  g.status = ContactStatus::converged;
  g.evaluations = 1;
  g.normal = rotate(nb, ci, si);
  g.depth = gap * 0.5 * (dot(n0, u) + dot(nb, u));
  g.point = i.position + rotate(op.c0 - (0.5 * gap) * u, ci, si);
  g.normal_angle = Kokkos::Experimental::atan2(g.normal.y, g.normal.x);
  return g;
}

}  // namespace sievelab::superellipse
