#pragma once
// Kernels of the 2D superellipse DEM (thesis 7.2.2 and Table 7-2): pair forces through the sphere code's half
// Verlet list, wall forces through the support function, and the orientation drift. Positions, velocities,
// forces and torques live in the sphere code's (particle, 3) views with z = 0 (torque and angular velocity
// along z), so the sphere binning, sort, list build, history remap and velocity-Verlet kernels are used as they
// are (kokkos_kernels/neighbor_list.hpp, integrate.hpp).
//
// Pair history (the sphere list's (particle, slot, 3) view): components 0 and 1 hold the last contact normal
// n_ij (the exact solver's warm start), component 2 holds xi_t * sigma(n_ij), where xi_t is the tangential
// displacement of Table 7-2 along t = z x n and sigma(n) = +1 or -1 is odd under n -> -n. remap_history negates
// all three when a pair is found under its other partner (i <-> j): n_ji = -n_ij is right for the normal, and
// xi_t itself is symmetric (v_ji . t_ji = v_ij . t_ij), which the sigma factor restores.
#include <Kokkos_Core.hpp>
#include <Kokkos_ScatterView.hpp>

#include "kokkos_kernels/superellipse/contact_force.hpp"
#include "kokkos_kernels/superellipse/fourier_table_lookup.hpp"
#include "kokkos_kernels/neighbor_list.hpp"
#include "kokkos_kernels/types.hpp"

namespace sievelab::superellipse {

// Contact model of a run, as a tag type of the pair kernel (LAMMPS KOKKOS style).
struct TagExact {};
// The thesis's table lookup (normal from the table, then P_i, P_j from Eq. 7.7 and d_n = (P_i - P_j).n).
// table_contact_linearised (no Eq. 7.7) is not offered: its forces differ from the exact ones by 20-35 % at
// delta_h = 1-4 % (against 3-15 % for table_contact), too much for a packing.
struct TagTable {};
// The same lookup, computed beforehand for every pair in vector loops (core/superellipse/table_contact_batch.hpp,
// host backends) and read here by list entry.
struct TagTableStored {};

constexpr int kMaxShapes = 2;  // one shape, or a binary mixture A (index 0) and B (index 1)
constexpr int kPairTypes = 3;  // A-A, A-B, B-B: pair type = shape index of i + shape index of j

using ScatterVec2D = Kokkos::Experimental::ScatterView<double* [3], VecView::array_layout, DeviceType>;

// Shapes and, per pair type, whether its contacts use the table (the validated-range policy may send a pair type
// to the exact solver even in a table run) and the table's nodes in device memory. The A-B table is built in
// the frame of the A particle.
struct PairModels {
  Shape shapes[kMaxShapes];
  double radius[kMaxShapes];  // circumscribed radius (Table 7-2 R_i)
  int use_table[kPairTypes];
  FourierTableView tables[kPairTypes];
  PairConstants constants[kPairTypes];       // Table 7-2 constants of each pair type
  PairConstants wall_constants[kMaxShapes];  // and of each shape against a wall (R_wall infinite)
};

KOKKOS_INLINE_FUNCTION double odd_sign(Vec2 n) { return (n.x > 0.0 || (n.x == 0.0 && n.y > 0.0)) ? 1.0 : -1.0; }

KOKKOS_INLINE_FUNCTION ContactGeometry pair_geometry(TagExact, const PairModels&, int, int, const OrientedBody& bi,
                                                     const OrientedBody& bj, bool has_warm, double warm_angle) {
  return solve_common_normal(bi, bj, has_warm, warm_angle);
}

KOKKOS_INLINE_FUNCTION ContactGeometry pair_geometry(TagTable, const PairModels& m, int ti, int tj,
                                                     const OrientedBody& bi, const OrientedBody& bj, bool has_warm,
                                                     double warm_angle) {
  const int type = ti + tj;
  if (!m.use_table[type]) return solve_common_normal(bi, bj, has_warm, warm_angle);
  if (type == 1) return table_contact_either_order(m.tables[1], bi, bj, ti == 1);
  return table_contact(m.tables[type], bi, bj);
}

// Table contact geometries by list entry (TagTableStored), for the pairs whose circumscribed circles overlap, and
// that test itself for every entry: the pair kernel takes it from here rather than repeating it, since the
// compiler may contract |x_j - x_i|^2 into fused multiply-adds differently in the two places, and a pair at the
// edge would then read a geometry that was never computed.
struct StoredGeometries {
  View<double*> depth, nx, ny, px, py;
  View<int*> in_reach;
};

template <class Tag>
KOKKOS_INLINE_FUNCTION ContactGeometry pair_geometry(Tag tag, const StoredGeometries&, int, const PairModels& m,
                                                     int ti, int tj, const OrientedBody& bi, const OrientedBody& bj,
                                                     bool has_warm, double warm_angle) {
  return pair_geometry(tag, m, ti, tj, bi, bj, has_warm, warm_angle);
}
// The stored table geometry of entry e, or the exact solver for a pair type without a table.
KOKKOS_INLINE_FUNCTION ContactGeometry pair_geometry(TagTableStored, const StoredGeometries& stored, int e,
                                                     const PairModels& m, int ti, int tj, const OrientedBody& bi,
                                                     const OrientedBody& bj, bool has_warm, double warm_angle) {
  if (!m.use_table[ti + tj]) return solve_common_normal(bi, bj, has_warm, warm_angle);
  ContactGeometry g{};
  g.status = ContactStatus::converged;
  g.evaluations = 1;
  g.depth = stored.depth(e);
  g.normal = {stored.nx(e), stored.ny(e)};
  g.point = {stored.px(e), stored.py(e)};
  return g;
}

// Whether a pair type's contacts go to the exact solver (which wants the previous normal as its warm start).
KOKKOS_INLINE_FUNCTION bool uses_solver(TagExact, const PairModels&, int) { return true; }
template <class Tag>
KOKKOS_INLINE_FUNCTION bool uses_solver(Tag, const PairModels& m, int type) {
  return m.use_table[type] == 0;
}

// Largest overlap and the number of contacts whose geometry could not be computed (a failed exact solve):
// those contacts get no force in that step, and the run reports them.
struct PairStats {
  double max_depth_ratio;  // d_n / D
  int failures;
  KOKKOS_INLINE_FUNCTION PairStats() : max_depth_ratio(0.0), failures(0) {}
  KOKKOS_INLINE_FUNCTION void operator+=(const PairStats& o) {
    if (o.max_depth_ratio > max_depth_ratio) max_depth_ratio = o.max_depth_ratio;
    failures += o.failures;
  }
  KOKKOS_INLINE_FUNCTION void operator+=(const volatile PairStats& o) volatile {
    if (o.max_depth_ratio > max_depth_ratio) max_depth_ratio = o.max_depth_ratio;
    failures += o.failures;
  }
};

struct ParticleViews2D {
  VecView x, v, w;  // z components stay 0 for x and v; w holds omega_z in component 2
  ScalarView theta, c, s, mass;  // orientation, its cosine and sine (integrate2d.hpp), mass
  IntView shape;
};

KOKKOS_INLINE_FUNCTION ParticleState2D load_state(const ParticleViews2D& p, const PairModels& m, int i) {
  return {m.shapes[p.shape(i)], {p.x(i, 0), p.x(i, 1)}, p.theta(i), {p.v(i, 0), p.v(i, 1)}, p.w(i, 2), p.mass(i)};
}

KOKKOS_INLINE_FUNCTION OrientedBody body_of(const ParticleViews2D& p, const ParticleState2D& st, int i) {
  return {st.shape, st.position, st.angle, p.c(i), p.s(i)};
}

// Whether the circumscribed circles of i and j overlap (otherwise the pair has no contact).
KOKKOS_INLINE_FUNCTION bool circles_overlap(Vec2 xi, Vec2 xj, double reach) {
  const Vec2 d = xj - xi;
  return dot(d, d) < reach * reach;
}
// The pair kernel's test: computed, or (TagTableStored) as the stored geometries found it.
template <class Tag>
KOKKOS_INLINE_FUNCTION bool within_reach(Tag, const StoredGeometries&, int, Vec2 xi, Vec2 xj, double reach) {
  return circles_overlap(xi, xj, reach);
}
KOKKOS_INLINE_FUNCTION bool within_reach(TagTableStored, const StoredGeometries& stored, int e, Vec2, Vec2, double) {
  return stored.in_reach(e) != 0;
}

// Table 7-2 forces of every listed pair, i < j. `dt` advances the tangential history (0: evaluate only).
struct PairForce2DKernel {
  using value_type = PairStats;
  ParticleViews2D p;
  NeighborList list;  // the half list; its history per entry (components 0, 1: normal; 2: ξ)
  PairModels models;
  PairMaterial material;
  double dt;
  ScatterVec2D force, torque;
  StoredGeometries stored;  // TagTableStored only

  template <class Tag>
  KOKKOS_INLINE_FUNCTION void operator()(Tag tag, const int i, PairStats& stats) const {
    auto f = force.access();
    auto t = torque.access();
    const ParticleState2D si = load_state(p, models, i);
    const int ti = p.shape(i);
    const OrientedBody bi = body_of(p, si, i);
    for (int s = 0; s < list.nnum(i); ++s) {
      const int e = list.entry(i, s);
      const int j = list.neigh(e);
      const int tj = p.shape(j);
      const ParticleState2D sj = load_state(p, models, j);
      const double reach = models.radius[ti] + models.radius[tj];
      if (!within_reach(tag, stored, e, si.position, sj.position, reach)) {  // no contact: the history ends
        list.hist(e, 2) = 0.0;
        continue;
      }
      const Vec2 n_old{list.hist(e, 0), list.hist(e, 1)};
      const bool has_warm = n_old.x != 0.0 || n_old.y != 0.0;
      const double warm =
          has_warm && uses_solver(tag, models, ti + tj) ? Kokkos::Experimental::atan2(n_old.y, n_old.x) : 0.0;
      const ContactGeometry g =
          pair_geometry(tag, stored, e, models, ti, tj, bi, body_of(p, sj, j), has_warm, warm);
      if (!g.ok()) {
        stats.failures += 1;
        list.hist(e, 2) = 0.0;
        continue;
      }
      double xi_t = has_warm ? list.hist(e, 2) * odd_sign(n_old) : 0.0;
      const ContactForce2D c = contact_force(si, sj, g, material, models.constants[ti + tj], dt, xi_t);
      list.hist(e, 0) = g.normal.x;
      list.hist(e, 1) = g.normal.y;
      list.hist(e, 2) = xi_t * odd_sign(g.normal);
      if (!(g.depth > 0.0)) continue;
      const double ratio = g.depth / reach;  // reach = (D_i + D_j) / 2
      if (ratio > stats.max_depth_ratio) stats.max_depth_ratio = ratio;
      f(i, 0) += c.force_i.x;
      f(i, 1) += c.force_i.y;
      f(j, 0) -= c.force_i.x;
      f(j, 1) -= c.force_i.y;
      t(i, 2) += c.torque_i;
      t(j, 2) += c.torque_j;
    }
  }
};

// Particle-particle contacts with a force (d_n > 0, the thesis's zero cut-off gap) per particle, for the
// coordination number. The normal history is read as the warm start and not changed.
struct ContactCount2DKernel {
  using value_type = int;  // contacts without a converged geometry
  ParticleViews2D p;
  NeighborList list;  // the half list; its history per entry (components 0, 1: normal; 2: ξ)
  PairModels models;
  IntView count;

  template <class Tag>
  KOKKOS_INLINE_FUNCTION void operator()(Tag tag, const int i, int& failures) const {
    const ParticleState2D si = load_state(p, models, i);
    const int ti = p.shape(i);
    for (int s = 0; s < list.nnum(i); ++s) {
      const int e = list.entry(i, s);
      const int j = list.neigh(e);
      const int tj = p.shape(j);
      const ParticleState2D sj = load_state(p, models, j);
      const double reach = models.radius[ti] + models.radius[tj];
      if (!circles_overlap(si.position, sj.position, reach)) continue;
      const Vec2 n_old{list.hist(e, 0), list.hist(e, 1)};
      const bool has_warm = n_old.x != 0.0 || n_old.y != 0.0;
      const double warm =
          has_warm && uses_solver(tag, models, ti + tj) ? Kokkos::Experimental::atan2(n_old.y, n_old.x) : 0.0;
      const ContactGeometry g =
          pair_geometry(tag, models, ti, tj, body_of(p, si, i), body_of(p, sj, j), has_warm, warm);
      if (!g.ok()) {
        ++failures;
        continue;
      }
      if (g.depth > 0.0) {
        Kokkos::atomic_add(&count(i), 1);
        Kokkos::atomic_add(&count(j), 1);
      }
    }
  }
};

// The box: floor y = floor_y (inward normal +y), side walls x = left and x = right (inward normals +x, -x).
constexpr int kWalls2D = 3;
struct Walls2D {
  double floor_y, left, right;
};

KOKKOS_INLINE_FUNCTION void wall_plane(const Walls2D& w, int k, Vec2& inward, double& offset) {
  // Plane inward . x = offset.
  if (k == 0) {
    inward = {0.0, 1.0};
    offset = w.floor_y;
  } else if (k == 1) {
    inward = {1.0, 0.0};
    offset = w.left;
  } else {
    inward = {-1.0, 0.0};
    offset = -w.right;
  }
}

// Superellipse-plane contact: the particle's extent towards the wall is its support function h(-m) in the
// direction -m (ORACLES.md; Eq. 7.7 gives the deepest point), so d_n = h(-m) - (m . x_i - offset); the normal from
// the particle to the wall is -m and the contact point lies midway between the deepest point and the plane.
KOKKOS_INLINE_FUNCTION ContactGeometry wall_geometry(const Shape& s, Vec2 x, double c, double sn, Vec2 inward,
                                                     double offset) {
  const Vec2 out = -inward;
  const Vec2 body_point = surface_point_from_normal(s, rotate_back(out, c, sn));
  const Vec2 deepest = x + rotate(body_point, c, sn);
  ContactGeometry g;
  g.status = ContactStatus::converged;
  g.depth = offset - dot(inward, deepest);  // = h(-m) - (m . x - offset)
  g.normal = out;
  g.point = deepest + (0.5 * g.depth) * inward;
  g.normal_angle = Kokkos::Experimental::atan2(out.y, out.x);
  g.evaluations = 1;
  return g;
}

KOKKOS_INLINE_FUNCTION ContactGeometry wall_geometry(const Shape& s, Vec2 x, double angle, Vec2 inward,
                                                     double offset) {
  return wall_geometry(s, x, Kokkos::Experimental::cos(angle), Kokkos::Experimental::sin(angle), inward, offset);
}

// Table 7-2 between a particle and a fixed wall (infinite mass and radius of curvature, so m_ij = m_i and
// R_m = R_i), with one tangential history per particle and wall.
struct WallForce2DKernel {
  using value_type = double;  // largest d_n / D
  ParticleViews2D p;
  VecView force, torque;
  View<double* [kWalls2D]> hist;
  PairModels models;
  PairMaterial material;  // the wall has the particles' elastic constants (Table 7-3)
  Walls2D walls;
  double dt;

  KOKKOS_INLINE_FUNCTION void operator()(const int i, double& max_ratio) const {
    const ParticleState2D si = load_state(p, models, i);
    const double big = 1e100;
    const ParticleState2D wall{{big, big, 2.0}, {0.0, 0.0}, 0.0, {0.0, 0.0}, 0.0, big};
    for (int k = 0; k < kWalls2D; ++k) {
      Vec2 m;
      double offset;
      wall_plane(walls, k, m, offset);
      if (dot(m, si.position) - offset >= models.radius[p.shape(i)]) {
        hist(i, k) = 0.0;
        continue;
      }
      const ContactGeometry g = wall_geometry(si.shape, si.position, p.c(i), p.s(i), m, offset);
      double xi_t = hist(i, k);
      const ContactForce2D c = contact_force(si, wall, g, material, models.wall_constants[p.shape(i)], dt, xi_t);
      hist(i, k) = xi_t;
      if (!(g.depth > 0.0)) continue;
      const double ratio = g.depth / (2.0 * models.radius[p.shape(i)]);
      if (ratio > max_ratio) max_ratio = ratio;
      force(i, 0) += c.force_i.x;
      force(i, 1) += c.force_i.y;
      torque(i, 2) += c.torque_i;
    }
  }
};

// The orientation follows the half-kicked angular velocity (velocity Verlet, Eq. 4.2 in 2D): theta += dt omega.
struct OrientationDriftKernel {
  ScalarView theta;
  VecView w;
  double dt;
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const { theta(i) += dt * w(i, 2); }
};

}  // namespace sievelab::superellipse
