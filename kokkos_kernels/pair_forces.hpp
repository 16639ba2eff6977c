#pragma once
// Particle–particle contact forces over the half neighbour list (each pair once).
// Contributions to j go through a ScatterView: plain adds on Serial, per-thread copies on OpenMP,
// atomics on CUDA. Compile-time variants (LAMMPS-style tags) drop friction/history and rolling work
// for scenes that do not need them.
#include <Kokkos_ScatterView.hpp>

#include "kokkos_kernels/box.hpp"
#include "kokkos_kernels/contact_law.hpp"

namespace sievelab {

template <bool Friction, bool Rolling>
struct TagPair {};

using ScatterVec = Kokkos::Experimental::ScatterView<double* [3], VecView::array_layout, DeviceType>;

struct PairForceKernel {
  using value_type = double;  // the reduced largest overlap ratio
  VecView x, v, w;
  ScalarView w_inv_norm;
  ScalarView radius, mass;
  IntView material;
  View<int**> neigh;
  IntView nnum;
  HistoryView hist;
  View<PairCoeffs**> coeffs;
  ScatterVec force, torque;
  Box box;
  double dt = 0;
  // Overlaps past `limit` (of the smaller diameter) also raise their scene's entry of scene_ratio (a
  // batched world takes out only the scenes that failed); the branch is taken only then.
  IntView scene;
  ScalarView scene_ratio;
  double limit = 1e300;

  // Reduces the largest overlap relative to the smaller diameter (stability monitor).
  template <bool Friction, bool Rolling>
  KOKKOS_INLINE_FUNCTION void operator()(TagPair<Friction, Rolling>, const int i, double& max_ratio) const {
    auto fa = force.access();
    auto ta = torque.access();
    const Vec3 xi = load(x, i);
    const Vec3 vi = load(v, i);
    const Vec3 wi = load(w, i);
    const double ri = radius(i), mi = mass(i);
    const int mat_i = material(i);
    const Vec3 wi_hat = w_inv_norm(i) * wi;
    Vec3 fi{0, 0, 0}, ti{0, 0, 0};
    const int count = nnum(i);
    for (int s = 0; s < count; ++s) {
      const int j = neigh(i, s);
      const Vec3 d = box.min_image(xi - load(x, j));  // from j to i
      const double rj = radius(j);
      const double rsum = ri + rj;
      const double dist2 = dot(d, d);
      if (dist2 >= rsum * rsum) {
        // contact ended (or never began): forget its history; write only when there is something to forget
        if (Friction && (hist(i, s, 0) != 0.0 || hist(i, s, 1) != 0.0 || hist(i, s, 2) != 0.0))
          hist(i, s, 0) = hist(i, s, 1) = hist(i, s, 2) = 0.0;
        continue;
      }
      const double dist = Kokkos::Experimental::sqrt(dist2);
      const Vec3 n = (1.0 / dist) * d;
      const double delta = rsum - dist;
      const double dmin = 2.0 * (ri < rj ? ri : rj);
      if (delta > max_ratio * dmin) max_ratio = delta / dmin;
      if (delta > limit * dmin) Kokkos::atomic_fetch_max(&scene_ratio(scene(i)), delta / dmin);
      const double mj = mass(j);
      const double inv = 1.0 / (rsum * (mi + mj));  // one division for both reduced quantities
      const double r_eff = ri * rj * (mi + mj) * inv;
      const double m_eff = mi * mj * rsum * inv;
      const PairCoeffs c = coeffs(mat_i, material(j));
      const Vec3 vj = load(v, j);
      const Vec3 wj = load(w, j);
      // relative velocity of the contact points (contact point at −R_i·n from i and +R_j·n from j)
      const Vec3 vrel = (vi - vj) - cross(ri * wi + rj * wj, n);
      const double vn = dot(vrel, n);
      const double fn = normal_force(c, r_eff, m_eff, delta, vn);
      Vec3 fij = fn * n;
      Vec3 tij{0, 0, 0};  // torque on i from the tangential force; on j it is (rj/ri)·tij
      if (Friction) {
        const Vec3 vt = vrel - vn * n;
        Vec3 xs = load(hist, i, s);
        const Vec3 ft = tangential_force(c, fn, delta, n, vt, dt, xs);
        store(hist, i, s, xs);
        fij = fij + ft;
        tij = -1.0 * cross(n, ft);  // per unit radius: (−R n) × Ft = −R (n × Ft)
      }
      Vec3 ti_c = ri * tij;
      Vec3 tj_c = rj * tij;
      if (Rolling) {
        ti_c = ti_c + rolling_torque(c, ri, fn, wi_hat);
        tj_c = tj_c + rolling_torque(c, rj, fn, w_inv_norm(j) * wj);
      }
      fi = fi + fij;
      ti = ti + ti_c;
      add_to(fa, j, -1.0 * fij);
      add_to(ta, j, tj_c);
    }
    add_to(fa, i, fi);
    add_to(ta, i, ti);
  }
};

}  // namespace sievelab
