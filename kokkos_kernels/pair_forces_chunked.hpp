#pragma once
// Pair forces on host backends, with the force law evaluated by the CPU's vector units.
//
// The row kernel (pair_forces.hpp) takes one contact after the other: the law's five square roots and three
// divisions a contact run one lane wide, and in a settled bed they are most of a step (scene "settle",
// 10 000 spheres: the pair kernel 80 % of the step). This kernel takes a range of rows in three passes over
// chunks of up to kChunk touching pairs:
//   A  (scalar) walk the rows' entries and keep those that touch (the separation, the radii, the row, partner
//      and entry), without a branch on contact: it would be mispredicted half the time in a settled bed. The
//      others go to a list whose history is forgotten;
//   B  (vector) for each kept pair, gather the rest of its inputs from the particles' arrays (masses,
//      material pair, velocities, spins, history: AVX-512 gathers) and evaluate pair_contact, the same
//      function as the row kernel's, inlined into a loop that GCC vectorises (8 doubles per instruction;
//      contact_law.hpp is written without branches for it);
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

// What pass A keeps of a chunk's touching pairs and pass B leaves for pass C, one array per quantity
// (structure of arrays: unit-stride vector loads and stores).
template <class Real>
struct PairChunk {
  // (the counts of touching pairs and of pairs whose history is to be forgotten are the caller's locals:
  // kept here, they would go through memory at every entry)
  int row[kChunk], partner[kChunk], entry[kChunk], gone[kChunk];
  double dx[kChunk], dy[kChunk], dz[kChunk], ri[kChunk], rj[kChunk];
  double delta[kChunk], dmin[kChunk], ratio[kChunk];  // (delta holds R_i + R_j until pass B)
  Real xsx[kChunk], xsy[kChunk], xsz[kChunk];         // ξ after the step
  Real fx[kChunk], fy[kChunk], fz[kChunk], tix[kChunk], tiy[kChunk], tiz[kChunk], tjx[kChunk], tjy[kChunk],
      tjz[kChunk];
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
    int n = 0, ngone = 0;
    RowSums sums;
    const auto& list = this->list;
    const int step = list.stride();
    for (int i = begin; i < end; ++i) {
      const int count = list.nnum(i);
      if (count == 0) continue;
      const Vec3 xi = load(this->x, i);
      const double ri = this->radius(i);
      const int e0 = list.first(i);
      for (int s = 0; s < count; ++s) {  // pass A, without a branch on contact (it would be mispredicted)
        if (n == kChunk) n = flush<Friction, Rolling>(c, n, sums, max_ratio);
        if (ngone == kChunk) ngone = forget_gone(c, ngone);
        const int e = e0 + s * step;
        const int j = list.neigh(e);
        const Vec3 d = this->box.min_image(xi - load(this->x, j));  // from j to i
        const double rj = this->radius(j);
        const double rsum = ri + rj;
        const int touching = dot(d, d) < rsum * rsum ? 1 : 0;
        const int k = n;
        c.row[k] = i;
        c.partner[k] = j;
        c.entry[k] = e;
        c.dx[k] = d.x, c.dy[k] = d.y, c.dz[k] = d.z;
        c.ri[k] = ri, c.rj[k] = rj;
        c.delta[k] = rsum;  // (pass B takes the distance off)
        n += touching;      // kept if touching, else overwritten by the next entry
        if (Friction) {
          c.gone[ngone] = e;
          ngone += 1 - touching;
        }
      }
    }
    flush<Friction, Rolling>(c, n, sums, max_ratio);
    forget_gone(c, ngone);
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

  // The pairs listed but not touching forget their history (written only where there is one to forget).
  int forget_gone(const PairChunk<Real>& c, const int ngone) const {
    for (int g = 0; g < ngone; ++g) forget_history(this->list.hist, c.gone[g]);
    return 0;
  }

  // Pass B over the chunk's n pairs. OneMaterial: every material pair has the same coefficients (a scene of
  // one material), the same in every lane: no gathers of them.
  template <bool Friction, bool Rolling, bool OneMaterial>
  void evaluate(PairChunk<Real>& c, const int n) const {
    const PairCoeffs only = this->coeffs(0, 0);
    const Real dt = static_cast<Real>(this->dt);
    SIEVELAB_VECTOR_LOOP
    for (int k = 0; k < n; ++k) {  // pass B: the inputs gathered from the particles' arrays, then the law
      const int i = c.row[k], j = c.partner[k];
      const Vec3 d{c.dx[k], c.dy[k], c.dz[k]};
      const double dist = Kokkos::Experimental::sqrt(dot(d, d));
      const double delta = c.delta[k] - dist;
      const double ri = c.ri[k], rj = c.rj[k];
      const double dmin = 2.0 * (ri < rj ? ri : rj);
      c.delta[k] = delta;
      c.dmin[k] = dmin;
      c.ratio[k] = delta / dmin;
      // (field by field: GCC gathers named fields, not the copy of a whole struct)
      const PairCoeffs* pp = OneMaterial ? &only : &this->coeffs(this->material(i), this->material(j));
      PairCoeffs pc;
      pc.e_eff = pp->e_eff, pc.shear_ratio = pp->shear_ratio, pc.gamma_n = pp->gamma_n;
      pc.mu_s = pp->mu_s, pc.mu_r = pp->mu_r, pc.damping = pp->damping;
      V xs{0, 0, 0};
      if (Friction) xs = convert<Real>(load(this->list.hist, c.entry[k]));
      const V wi = convert<Real>(load(this->w, i)), wj = convert<Real>(load(this->w, j));
      const V wi_hat = Rolling ? static_cast<Real>(this->w_inv_norm(i)) * wi : wi;
      const V wj_hat = Rolling ? static_cast<Real>(this->w_inv_norm(j)) * wj : wj;
      const V dv = convert<Real>(load(this->v, i)) - convert<Real>(load(this->v, j));
      const PairContact<Real> r = pair_contact<Real, Friction, Rolling>(
          pc, d, dist, delta, ri, rj, this->mass(i), this->mass(j), dv, wi, wj, wi_hat, wj_hat, dt, xs);
      c.xsx[k] = xs.x, c.xsy[k] = xs.y, c.xsz[k] = xs.z;
      c.fx[k] = r.f.x, c.fy[k] = r.f.y, c.fz[k] = r.f.z;
      c.tix[k] = r.ti.x, c.tiy[k] = r.ti.y, c.tiz[k] = r.ti.z;
      c.tjx[k] = r.tj.x, c.tjy[k] = r.tj.y, c.tjz[k] = r.tj.z;
    }
  }

  // Passes B and C over the chunk's n pairs; returns the count of the emptied chunk.
  template <bool Friction, bool Rolling>
  int flush(PairChunk<Real>& c, const int n, RowSums& sums, double& max_ratio) const {
    if (this->uniform_coeffs)
      evaluate<Friction, Rolling, true>(c, n);
    else
      evaluate<Friction, Rolling, false>(c, n);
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
    return 0;
  }
};

}  // namespace sievelab
