#pragma once
// Pair forces on host backends, with the force law evaluated by the CPU's vector units.
//
// The row kernel (pair_forces.hpp) takes one contact after the other: the law's five square roots and three
// divisions a contact run one lane wide, and in a settled bed they are most of a step (scene "settle",
// 10 000 spheres: the pair kernel 80 % of the step). This kernel takes a range of rows in three passes over
// chunks of up to kChunk touching pairs:
//   A  (scalar) walk the rows' entries, forget the history of pairs that do not touch, and copy the inputs of
//      those that do into the chunk, one array per quantity;
//   B  (vector) pair_contact over the chunk: the same function as the row kernel's, inlined into a loop that
//      GCC vectorises (8 doubles per AVX-512 instruction; contact_law.hpp is written without branches for it);
//   C  (scalar) add the results to the rows and partners in the row kernel's order, and store the histories.
// The arithmetic of every contact and the order of every sum are the row kernel's, so on one thread the
// forces, torques and histories are the same bit for bit (tests/dem/test_pair_kernels.cpp).
// GPUs keep the row kernel: a warp is already a vector unit.
#include "kokkos_kernels/pair_forces.hpp"

#if defined(__GNUC__) && !defined(__clang__) && !defined(__CUDACC__)
#define SIEVELAB_VECTOR_LOOP _Pragma("GCC ivdep")
#else
#define SIEVELAB_VECTOR_LOOP
#endif

namespace sievelab {

constexpr int kChunk = 64;

// The inputs and outputs of pass B, one array per quantity (structure of arrays: unit-stride vector loads).
template <class Real>
struct PairChunk {
  int n = 0;
  int row[kChunk], partner[kChunk], entry[kChunk];
  double dx[kChunk], dy[kChunk], dz[kChunk], ri[kChunk], rj[kChunk], mi[kChunk], mj[kChunk];
  double e_eff[kChunk], shear_ratio[kChunk], gamma_n[kChunk], mu_s[kChunk], mu_r[kChunk];
  int damping[kChunk];
  Real dvx[kChunk], dvy[kChunk], dvz[kChunk];
  Real wix[kChunk], wiy[kChunk], wiz[kChunk], wjx[kChunk], wjy[kChunk], wjz[kChunk];
  Real hix[kChunk], hiy[kChunk], hiz[kChunk], hjx[kChunk], hjy[kChunk], hjz[kChunk];  // ŵ_i, ŵ_j
  Real xsx[kChunk], xsy[kChunk], xsz[kChunk];  // ξ in, ξ out
  Real fx[kChunk], fy[kChunk], fz[kChunk], tix[kChunk], tiy[kChunk], tiz[kChunk], tjx[kChunk], tjy[kChunk],
      tjz[kChunk];
  double delta[kChunk], dmin[kChunk], ratio[kChunk];
};

template <class Real, bool Direct = false>
struct PairForceChunkedKernel : PairForceKernelT<Real, Direct> {
  using Base = PairForceKernelT<Real, Direct>;
  using value_type = double;
  using V = Vec3T<Real>;
  int rows_per_item = 64;  // rows per work item of operator() (the RangePolicy runs over items)
  int np = 0;

  template <bool Friction, bool Rolling>
  void operator()(TagPair<Friction, Rolling> tag, const int item, double& max_ratio) const {
    const int begin = item * rows_per_item;
    rows(tag, begin, begin + rows_per_item < np ? begin + rows_per_item : np, max_ratio);
  }

  // The sums of the row being visited: added to it when its row ends (the row kernel's order).
  struct RowSums {
    int row = -1;
    V f{0, 0, 0}, t{0, 0, 0};
  };

  template <bool Friction, bool Rolling>
  void rows(TagPair<Friction, Rolling>, const int begin, const int end, double& max_ratio) const {
    PairChunk<Real> c;
    RowSums sums;
    const auto& list = this->list;
    const int step = list.stride();
    for (int i = begin; i < end; ++i) {
      const int count = list.nnum(i);
      if (count == 0) continue;
      const Vec3 xi = load(this->x, i);
      const double ri = this->radius(i), mi = this->mass(i);
      const int mat_i = this->material(i);
      const V vi = convert<Real>(load(this->v, i));
      const V wi = convert<Real>(load(this->w, i));
      const V wi_hat = static_cast<Real>(this->w_inv_norm(i)) * wi;
      const int e0 = list.first(i);
      for (int s = 0; s < count; ++s) {  // pass A
        const int e = e0 + s * step;
        const int j = list.neigh(e);
        const Vec3 d = this->box.min_image(xi - load(this->x, j));  // from j to i
        const double rj = this->radius(j);
        const double rsum = ri + rj;
        if (dot(d, d) >= rsum * rsum) {
          if (Friction) forget_history(list.hist, e);
          continue;
        }
        if (c.n == kChunk) flush<Friction, Rolling>(c, sums, max_ratio);
        const int k = c.n++;
        c.row[k] = i;
        c.partner[k] = j;
        c.entry[k] = e;
        c.dx[k] = d.x, c.dy[k] = d.y, c.dz[k] = d.z;
        c.ri[k] = ri, c.rj[k] = rj, c.mi[k] = mi, c.mj[k] = this->mass(j);
        const PairCoeffs pc = this->coeffs(mat_i, this->material(j));
        c.e_eff[k] = pc.e_eff, c.shear_ratio[k] = pc.shear_ratio, c.gamma_n[k] = pc.gamma_n;
        c.mu_s[k] = pc.mu_s, c.mu_r[k] = pc.mu_r, c.damping[k] = pc.damping;
        const V dv = vi - convert<Real>(load(this->v, j));
        c.dvx[k] = dv.x, c.dvy[k] = dv.y, c.dvz[k] = dv.z;
        const V wj = convert<Real>(load(this->w, j));
        c.wix[k] = wi.x, c.wiy[k] = wi.y, c.wiz[k] = wi.z;
        c.wjx[k] = wj.x, c.wjy[k] = wj.y, c.wjz[k] = wj.z;
        if (Rolling) {
          const V wj_hat = static_cast<Real>(this->w_inv_norm(j)) * wj;
          c.hix[k] = wi_hat.x, c.hiy[k] = wi_hat.y, c.hiz[k] = wi_hat.z;
          c.hjx[k] = wj_hat.x, c.hjy[k] = wj_hat.y, c.hjz[k] = wj_hat.z;
        }
        if (Friction) {
          const V xs = convert<Real>(load(list.hist, e));
          c.xsx[k] = xs.x, c.xsy[k] = xs.y, c.xsz[k] = xs.z;
        }
        c.delta[k] = rsum;  // (pass B takes the distance off)
        c.dmin[k] = 2.0 * (ri < rj ? ri : rj);
      }
    }
    flush<Friction, Rolling>(c, sums, max_ratio);
    add_row(sums);
  }

 private:
  void add_row(const RowSums& sums) const {
    if (sums.row < 0) return;
    auto fa = Base::access(this->force, this->force_direct);
    auto ta = Base::access(this->torque, this->torque_direct);
    add_to(fa, sums.row, convert<double>(sums.f));
    add_to(ta, sums.row, convert<double>(sums.t));
  }

  // Passes B and C over the chunk; empties it.
  template <bool Friction, bool Rolling>
  void flush(PairChunk<Real>& c, RowSums& sums, double& max_ratio) const {
    const int n = c.n;
    const Real dt = static_cast<Real>(this->dt);
    SIEVELAB_VECTOR_LOOP
    for (int k = 0; k < n; ++k) {  // pass B
      const Vec3 d{c.dx[k], c.dy[k], c.dz[k]};
      const double dist = Kokkos::Experimental::sqrt(dot(d, d));
      const double delta = c.delta[k] - dist;
      c.delta[k] = delta;
      c.ratio[k] = delta / c.dmin[k];
      PairCoeffs pc;
      pc.e_eff = c.e_eff[k], pc.shear_ratio = c.shear_ratio[k], pc.gamma_n = c.gamma_n[k];
      pc.mu_s = c.mu_s[k], pc.mu_r = c.mu_r[k], pc.damping = c.damping[k];
      V xs{c.xsx[k], c.xsy[k], c.xsz[k]};
      const V wi{c.wix[k], c.wiy[k], c.wiz[k]}, wj{c.wjx[k], c.wjy[k], c.wjz[k]};
      const V wi_hat = Rolling ? V{c.hix[k], c.hiy[k], c.hiz[k]} : wi;
      const V wj_hat = Rolling ? V{c.hjx[k], c.hjy[k], c.hjz[k]} : wj;
      const PairContact<Real> r = pair_contact<Real, Friction, Rolling>(
          pc, d, dist, delta, c.ri[k], c.rj[k], c.mi[k], c.mj[k], V{c.dvx[k], c.dvy[k], c.dvz[k]}, wi, wj, wi_hat,
          wj_hat, dt, xs);
      c.xsx[k] = xs.x, c.xsy[k] = xs.y, c.xsz[k] = xs.z;
      c.fx[k] = r.f.x, c.fy[k] = r.f.y, c.fz[k] = r.f.z;
      c.tix[k] = r.ti.x, c.tiy[k] = r.ti.y, c.tiz[k] = r.ti.z;
      c.tjx[k] = r.tj.x, c.tjy[k] = r.tj.y, c.tjz[k] = r.tj.z;
    }
    auto fa = Base::access(this->force, this->force_direct);
    auto ta = Base::access(this->torque, this->torque_direct);
    for (int k = 0; k < n; ++k) {  // pass C
      const int i = c.row[k], j = c.partner[k];
      if (i != sums.row) {
        add_row(sums);
        sums = RowSums{i, {0, 0, 0}, {0, 0, 0}};
      }
      if (c.delta[k] > max_ratio * c.dmin[k]) max_ratio = c.ratio[k];
      if (c.delta[k] > this->limit * c.dmin[k]) Kokkos::atomic_fetch_max(&this->scene_ratio(this->scene(i)), c.ratio[k]);
      const V f{c.fx[k], c.fy[k], c.fz[k]};
      sums.f = sums.f + f;
      sums.t = sums.t + V{c.tix[k], c.tiy[k], c.tiz[k]};
      add_to(fa, j, convert<double>(Real(-1) * f));
      add_to(ta, j, convert<double>(V{c.tjx[k], c.tjy[k], c.tjz[k]}));
      if (Friction) store(this->list.hist, c.entry[k], convert<double>(V{c.xsx[k], c.xsy[k], c.xsz[k]}));
    }
    c.n = 0;
  }
};

}  // namespace sievelab
