#pragma once
// Evaluation of a built Fourier table (thesis 7.2.3), device-callable: bilinear interpolation (Eq. 7.14) of the
// grids that the truncated inverse series (Eq. 7.13) gives at the 1-degree nodes, then the contact geometry.
// The grids are plain pointers, so the same view works on host vectors or on Kokkos Views (device memory).
#include <Kokkos_Macros.hpp>
#include <Kokkos_MathematicalFunctions.hpp>

#include "kokkos_kernels/superellipse/common_normal.hpp"
#include "kokkos_kernels/superellipse/overlap_parameters.hpp"

namespace sievelab::superellipse {

// Eq. 7.14 on one full n x n grid X[theta_index * n + phi_index] (any angles, radians): the cell and its fractions.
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

KOKKOS_INLINE_FUNCTION double interpolate_table(const double* X, int n, double theta, double phi) {
  return bilinear(X, n, 1, table_cell(n, theta, phi));
}

// The table in memory: the node values of Eq. 7.13 on the 1-degree grid, stored once per symmetry class.
// Every superellipse is symmetric under a half turn and under the mirror in its own x axis, so in the frame of i
//   theta -> theta + pi (the point reflection of the pair):  same h_max, vectors (n0, n1, c0) reversed;
//   phi -> phi + pi (j turned half round, the same body):    same h_max and vectors;
//   (theta, phi) -> (-theta, -phi) (the mirror in i's x axis): same h_max, vectors (x, y) -> (x, -y).
// The grid rows theta in [0, pi/2] and columns phi in [0, pi) hold everything (an eighth of the 360 x 360 nodes:
// 0.66 MB per table instead of 7.3 MB, which stays in a CPU's L2 cache). Node (row r, column q) holds
// [(r * cols + q) * kTableComponents + c], c = 0..4 for h_max, n0x, n0y, n1x, n1y; the onset contact point
// (c0x, c0y, for table_contact_linearised) has its own array of 2 values per node.
constexpr int kTableComponents = 5;
KOKKOS_INLINE_FUNCTION int table_rows(int n) { return n / 4 + 2; }  // theta in [0, pi/2] and one row beyond
KOKKOS_INLINE_FUNCTION int table_cols(int n) { return n / 2; }      // phi in [0, pi)

struct FourierTableView {
  int n;                // nodes per full turn of each angle (360 for 1-degree steps), even
  const double* nodes;  // table_rows(n) * table_cols(n) * kTableComponents values
  const double* onset;  // table_rows(n) * table_cols(n) * 2 values, or null
  double length_scale;  // multiplies h_max and c0: (particle size) / (size the table was built for)
};

// The cell of (theta, phi) after the symmetries: rows j, j + 1, columns k, k1, fractions of Eq. 7.14, and the
// signs (sx, sy) that take a stored vector to the one at (theta, phi). The maps are isometries of the grid, so
// interpolating in the reduced cell equals interpolating in the full one.
struct SymmetricCell {
  int j, k, k1;
  double dt, df, sx, sy;
};

KOKKOS_FORCEINLINE_FUNCTION SymmetricCell symmetric_cell(int n, double theta, double phi) {
  constexpr double inv_pi = 0.31830988618379067154;
  const int half = n / 2;
  // Angles in half turns (no division): theta = pi (turns + u), u in [0, 1).
  double u = theta * inv_pi, v = phi * inv_pi;
  const double turns = Kokkos::Experimental::floor(u);
  u -= turns;
  SymmetricCell c;
  c.sy = (static_cast<long>(turns) & 1L) != 0 ? -1.0 : 1.0;  // theta -> theta + pi: vectors reversed
  c.sx = c.sy;
  if (u > 0.5) {  // mirror and half turn: (pi - theta, -phi), vectors (x, y) -> (-x, y)
    u = 1.0 - u;
    v = -v;
    c.sx = -c.sx;
  }
  v -= Kokkos::Experimental::floor(v);  // phi -> phi + pi: the same
  const double t = u * half, f = v * half;
  c.j = static_cast<int>(t);
  c.k = static_cast<int>(f);
  if (c.k >= half) c.k = half - 1;  // f == half after rounding
  c.k1 = c.k + 1 == half ? 0 : c.k + 1;
  c.dt = t - c.j;
  c.df = f - c.k;
  return c;
}

// Eq. 7.14 for the values X[node * stride] of the reduced grid (cols columns).
KOKKOS_FORCEINLINE_FUNCTION double bilinear(const double* X, int cols, int stride, const SymmetricCell& c) {
  const double* r0 = X + c.j * cols * stride;
  const double* r1 = r0 + cols * stride;
  return (1.0 - c.dt) * ((1.0 - c.df) * r0[c.k * stride] + c.df * r0[c.k1 * stride]) +
         c.dt * ((1.0 - c.df) * r1[c.k * stride] + c.df * r1[c.k1 * stride]);
}

// WithOnsetPoint: also c0 (where the table has it); the table contact does not use it.
template <bool WithOnsetPoint = true>
KOKKOS_FORCEINLINE_FUNCTION OverlapParameters table_overlap_parameters(const FourierTableView& tv, double theta,
                                                                       double phi) {
  const SymmetricCell c = symmetric_cell(tv.n, theta, phi);
  const int m = kTableComponents, cols = table_cols(tv.n);
  OverlapParameters r;
  r.status = ContactStatus::converged;
  r.h_max = tv.length_scale * bilinear(tv.nodes, cols, m, c);
  r.n0 = {c.sx * bilinear(tv.nodes + 1, cols, m, c), c.sy * bilinear(tv.nodes + 2, cols, m, c)};
  r.n1 = {c.sx * bilinear(tv.nodes + 3, cols, m, c), c.sy * bilinear(tv.nodes + 4, cols, m, c)};
  r.c0 = {0.0, 0.0};
  if (WithOnsetPoint && tv.onset)
    r.c0 = {c.sx * tv.length_scale * bilinear(tv.onset, cols, 2, c),
            c.sy * tv.length_scale * bilinear(tv.onset + 1, cols, 2, c)};
  return r;
}

// Contact geometry of bodies i and j from the table of the ordered shape pair (shape of i, shape of j).
// The normal is interpolated linearly in delta_h between n0 and n1 (n1 beyond 5 %, thesis 7.2.3; n0 at and below
// delta_h = 0); P_i and P_j then follow from Eq. 7.7 and d_n = (P_i - P_j).n, for every pair (delta_h of either
// sign), so d_n is continuous in the centre distance. The thesis does not say what it does below delta_h = 0; a
// zero force there (the previous rule here) drops every contact whose true overlap is smaller than the table's
// h_max error (mean 0.0005-0.004 D, the size of a settled overlap), which made table beds count 0.1-1 contacts
// per particle fewer than the exact solver (bench/results/superellipse_contact_count_bias.json). (P_i - P_j).n is
// never below the exact d_n (the exact normal minimises it), so with n0 a separated pair can only be found
// touching by the normal's second-order error. Pairs farther apart than kTableApartMargin h_max beyond the
// table's onset skip Eq. 7.7 (d_n is then the gap along n0, negative): the h_max error of the identical-shape
// tables of the validated range is at most 14 % of h_max (0.046 D for eta = 1.5, alpha = 3, where h_max >= D / 3;
// bench/results/superellipse_table_accuracy.json), so such a pair cannot touch (mixture tables were not measured
// for their worst case). normal_angle is left 0 (the DEM keeps the normal itself).
// Qi, Qj: the forms of Eq. 7.7 for the shapes of i and j (shape.hpp), when the caller knows them.
constexpr double kTableApartMargin = 0.2;
template <Squareness Qi = Squareness::any, Squareness Qj = Squareness::any>
KOKKOS_FORCEINLINE_FUNCTION ContactGeometry table_contact(const FourierTableView& tv, const OrientedBody& i,
                                                          const OrientedBody& j) {
  const Vec2 L = j.position - i.position;
  const Vec2 Lb = rotate_back(L, i.c, i.s);
  const double dist = norm(L);
  const double theta = fast_atan2(Lb.y, Lb.x);
  const OverlapParameters op = table_overlap_parameters<false>(tv, theta, j.angle - i.angle);
  const double gap = op.h_max - dist;  // delta_h h_max
  const double gap_n1 = kReferenceOverlapRatio * op.h_max;  // where n1 is reached
  const double w = gap <= 0.0 ? 0.0 : (gap < gap_n1 ? gap / gap_n1 : 1.0);
  Vec2 nb = op.n0 + w * (op.n1 - op.n0);  // n0 itself for gap <= 0
  nb = (1.0 / norm(nb)) * nb;
  const Vec2 n = rotate(nb, i.c, i.s);
  // (the fields one by one, and one if-else without an early return: a vector loop over contacts needs both)
  ContactGeometry g;
  g.status = ContactStatus::converged;
  g.evaluations = 1;
  g.normal_angle = 0.0;
  g.normal.x = n.x;
  g.normal.y = n.y;
  if (gap < -kTableApartMargin * op.h_max) {  // apart beyond any table error: the gap along n0 estimates d_n
    g.depth = gap * dot(nb, (1.0 / dist) * Lb);
    g.point.x = i.position.x + (0.5 * op.h_max / dist) * L.x;
    g.point.y = i.position.y + (0.5 * op.h_max / dist) * L.y;
  } else {
    const Vec2 pi = i.position + rotate(surface_point_from_normal<Qi>(i.shape, nb), i.c, i.s);
    const Vec2 pj =
        j.position + rotate(surface_point_from_normal<Qj>(j.shape, rotate_back(-n, j.c, j.s)), j.c, j.s);
    g.depth = dot(pi - pj, n);
    g.point.x = 0.5 * (pi.x + pj.x);
    g.point.y = 0.5 * (pi.y + pj.y);
  }
  return g;
}

KOKKOS_INLINE_FUNCTION ContactGeometry table_contact(const FourierTableView& tv, const Body& i, const Body& j) {
  ContactGeometry g = table_contact(tv, oriented(i), oriented(j));
  g.normal_angle = Kokkos::Experimental::atan2(g.normal.y, g.normal.x);
  return g;
}

// Binary mixtures (thesis Figure 7-15: three tables, A-A, B-B and A-B): the A-B table is built in the frame of
// the A particle. When i carries shape B, the table is evaluated with the roles exchanged and the normal reversed,
// so the result still has its normal from i to j.
KOKKOS_INLINE_FUNCTION ContactGeometry table_contact_either_order(const FourierTableView& tv, const OrientedBody& i,
                                                                  const OrientedBody& j, bool i_has_second_shape) {
  if (!i_has_second_shape) return table_contact(tv, i, j);
  ContactGeometry g = table_contact(tv, j, i);
  g.normal = -g.normal;
  return g;
}

KOKKOS_INLINE_FUNCTION ContactGeometry table_contact_either_order(const FourierTableView& tv, const Body& i,
                                                                  const Body& j, bool i_has_second_shape) {
  ContactGeometry g = table_contact_either_order(tv, oriented(i), oriented(j), i_has_second_shape);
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
