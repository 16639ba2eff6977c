#pragma once
// Particle–particle contact forces over the half neighbour list (each pair once).
// Contributions to j go through a ScatterView: plain adds on Serial, per-thread copies on OpenMP,
// atomics on CUDA; or, on host threads, plain adds to the force arrays themselves when the rows are run in
// blocks that never write the same row at the same time (kokkos_kernels/pair_blocks.hpp). Compile-time
// variants (LAMMPS-style tags) drop friction/history and rolling work for scenes that do not need them.
#include <Kokkos_ScatterView.hpp>

#include "kokkos_kernels/box.hpp"
#include "kokkos_kernels/contact_law.hpp"
#include "kokkos_kernels/neighbor_list.hpp"

namespace sievelab {

template <bool Friction, bool Rolling>
struct TagPair {};

using ScatterVec = Kokkos::Experimental::ScatterView<double* [3], VecView::array_layout, DeviceType>;
// Plain adds into the force arrays (no copies, no atomics): for launches in which no two threads write one row.
using DirectVec = Kokkos::Experimental::ScatterView<double* [3], VecView::array_layout, DeviceType,
                                                    Kokkos::Experimental::ScatterSum,
                                                    Kokkos::Experimental::ScatterNonDuplicated,
                                                    Kokkos::Experimental::ScatterNonAtomic>;

// The views and parameters of the pair kernel, whatever the precision of its force arithmetic.
struct PairForceData {
  VecView x, v, w;
  ScalarView w_inv_norm;
  ScalarView radius, mass;
  IntView material;
  NeighborList list;  // the half list and its pair history (either layout)
  View<PairCoeffs**> coeffs;
  bool uniform_coeffs = false;  // every entry of coeffs is coeffs(0, 0) (the chunked kernel's fast path)
  ScatterVec force, torque;
  DirectVec force_direct, torque_direct;  // the kernel's Direct variant adds through these instead
  Box box;
  double dt = 0;
  // Overlaps past `limit` (of the smaller diameter) also raise their scene's entry of scene_ratio (a
  // batched world takes out only the scenes that failed); the branch is taken only then.
  IntView scene;
  ScalarView scene_ratio;
  double limit = 1e300;
};

// What one touching pair adds: the force on i (on j it is −f) and the torques on i and j.
template <class Real>
struct PairContact {
  Vec3T<Real> f, ti, tj;
};

// The force law of one touching pair (contact_law.hpp: Eq. 3.3/4.3, 4.4, 3.5), written once for the row
// kernel below and the chunked host kernel (pair_forces_chunked.hpp): d from j to i, |d| = dist,
// δ = R_i + R_j − dist > 0, dv = v_i − v_j; ŵ = ω/|ω| (read only with Rolling). ξ (xs) is updated in place.
template <class Real, bool Friction, bool Rolling>
KOKKOS_FORCEINLINE_FUNCTION PairContact<Real> pair_contact(const PairCoeffs& c, const Vec3& d, double dist, double delta,
                                                      double ri, double rj, double mi, double mj, Vec3T<Real> dv,
                                                      Vec3T<Real> wi, Vec3T<Real> wj, Vec3T<Real> wi_hat,
                                                      Vec3T<Real> wj_hat, Real dt, Vec3T<Real>& xs) {
  using V = Vec3T<Real>;
  const V n = convert<Real>((1.0 / dist) * d);
  const double inv = 1.0 / ((ri + rj) * (mi + mj));  // one division for both reduced quantities
  const Real r_eff = static_cast<Real>(ri * rj * (mi + mj) * inv);
  const Real m_eff = static_cast<Real>(mi * mj * (ri + rj) * inv);
  const Real ri_r = static_cast<Real>(ri), rj_r = static_cast<Real>(rj);
  // relative velocity of the contact points (contact point at −R_i·n from i and +R_j·n from j)
  const V vrel = dv - cross(ri_r * wi + rj_r * wj, n);
  const Real vn = dot(vrel, n);
  const Real fn = normal_force(c, r_eff, m_eff, static_cast<Real>(delta), vn);
  PairContact<Real> out;
  out.f = fn * n;
  V tij{0, 0, 0};  // torque on i from the tangential force; on j it is (rj/ri)·tij
  if constexpr (Friction) {
    const V vt = vrel - vn * n;
    const V ft = tangential_force(c, fn, static_cast<Real>(delta), n, vt, dt, xs);
    out.f = out.f + ft;
    tij = Real(-1) * cross(n, ft);  // per unit radius: (−R n) × Ft = −R (n × Ft)
  }
  out.ti = ri_r * tij;
  out.tj = rj_r * tij;
  if constexpr (Rolling) {
    out.ti = out.ti + rolling_torque(c, ri_r, fn, wi_hat);
    out.tj = out.tj + rolling_torque(c, rj_r, fn, wj_hat);
  }
  return out;
}

// Real = double: everything in FP64. Real = float (SimOptions::precision = Mixed): positions, the
// separation, the distance and the overlap δ = R_i + R_j − |d| stay FP64 (δ is a small difference of
// large numbers); the force law, the history update and the per-particle sums run in FP32, and the sums
// are added to the FP64 force and torque arrays. The history is kept in FP64 between steps.
// Direct = true: the forces go through force_direct and torque_direct (a launch by pair_blocks.hpp).
template <class Real, bool Direct = false>
struct PairForceKernelT : PairForceData {
  using value_type = double;  // the reduced largest overlap ratio
  using V = Vec3T<Real>;

  // Reduces the largest overlap relative to the smaller diameter (stability monitor).
  template <bool Friction, bool Rolling>
  KOKKOS_INLINE_FUNCTION void operator()(TagPair<Friction, Rolling>, const int i, double& max_ratio) const {
    const int count = list.nnum(i);
    if (count == 0) return;  // (most rows of a loose or falling bed: nothing to load, nothing to add)
    auto fa = access(force, force_direct);
    auto ta = access(torque, torque_direct);
    const Vec3 xi = load(x, i);
    const V vi = convert<Real>(load(v, i));
    const V wi = convert<Real>(load(w, i));
    const double ri = radius(i), mi = mass(i);
    const int mat_i = material(i);
    const V wi_hat = static_cast<Real>(w_inv_norm(i)) * wi;
    V fi{0, 0, 0}, ti{0, 0, 0};
    bool touched = false;
    const int e0 = list.first(i), step = list.stride();
    const PairHistoryView& hist = list.hist;
    for (int s = 0; s < count; ++s) {
      const int e = e0 + s * step;
      const int j = list.neigh(e);
      const Vec3 d = box.min_image(xi - load(x, j));  // from j to i
      const double rj = radius(j);
      const double rsum = ri + rj;
      const double dist2 = dot(d, d);
      if (dist2 >= rsum * rsum) {
        // contact ended (or never began): forget its history; write only when there is something to forget
        if (Friction) forget_history(hist, e);
        continue;
      }
      touched = true;
      const double dist = Kokkos::Experimental::sqrt(dist2);
      const double delta = rsum - dist;
      const double dmin = 2.0 * (ri < rj ? ri : rj);
      if (delta > max_ratio * dmin) max_ratio = delta / dmin;
      if (delta > limit * dmin) Kokkos::atomic_fetch_max(&scene_ratio(scene(i)), delta / dmin);
      const PairCoeffs c = coeffs(mat_i, material(j));
      const V wj = convert<Real>(load(w, j));
      const V wj_hat = Rolling ? static_cast<Real>(w_inv_norm(j)) * wj : wj;
      V xs{0, 0, 0};
      if (Friction) xs = convert<Real>(load(hist, e));
      const PairContact<Real> pc = pair_contact<Real, Friction, Rolling>(
          c, d, dist, delta, ri, rj, mi, mass(j), vi - convert<Real>(load(v, j)), wi, wj, wi_hat, wj_hat,
          static_cast<Real>(dt), xs);
      if (Friction) store(hist, e, convert<double>(xs));
      const V fij = pc.f;
      fi = fi + fij;
      ti = ti + pc.ti;
      add_to(fa, j, convert<double>(Real(-1) * fij));
      add_to(ta, j, convert<double>(pc.tj));
    }
    if (!touched) return;  // (pairs listed, none in contact: the sums are zero)
    add_to(fa, i, convert<double>(fi));
    add_to(ta, i, convert<double>(ti));
  }

  // Rows begin .. end − 1, one after the other (what the block runner of pair_blocks.hpp calls).
  template <class Tag>
  KOKKOS_INLINE_FUNCTION void rows(Tag tag, const int begin, const int end, double& max_ratio) const {
    for (int i = begin; i < end; ++i) (*this)(tag, i, max_ratio);
  }

  template <class S, class D>
  KOKKOS_INLINE_FUNCTION static auto access(const S& scatter, const D& direct) {
    if constexpr (Direct)
      return direct.access();
    else
      return scatter.access();
  }
};

using PairForceKernel = PairForceKernelT<double>;

}  // namespace sievelab
