#pragma once
// The kick-drift on host backends, vectorised (included by core/simulation_step.cpp only: the file compiled
// with -fopenmp-simd, core/CMakeLists.txt).
#include <cstddef>
#include <type_traits>

#include "kokkos_kernels/integrate.hpp"
#include "kokkos_kernels/simd_loop.hpp"

namespace sievelab {


// The update of m components of the flat arrays: KickDriftKernel::row's arithmetic, component by component;
// leaves the squared displacement and the squared spin of each component in dd and ww. A function of its own
// with restrict pointers: inlined into the functor, GCC 12 did not vectorise it ("no vectype").
template <bool ClosingKick, bool LockRotation>
[[gnu::noinline]] inline void kick_drift_flat(const int m, const double dt, const double h,
                                              const double* SIEVELAB_RESTRICT im3, const double* SIEVELAB_RESTRICT ii3,
                                              const double* SIEVELAB_RESTRICT g3, double* SIEVELAB_RESTRICT f,
                                              double* SIEVELAB_RESTRICT t, const double* SIEVELAB_RESTRICT xb,
                                              double* SIEVELAB_RESTRICT x, double* SIEVELAB_RESTRICT v,
                                              double* SIEVELAB_RESTRICT w, double* SIEVELAB_RESTRICT dd,
                                              double* SIEVELAB_RESTRICT ww) {
  for (int c = 0; c < m; ++c) {
    double va = v[c], wa = w[c];
    const double fc = f[c], tc = t[c];
    if (ClosingKick) {
      va += h * (fc * im3[c] + g3[c]);
      wa += h * tc * ii3[c];
    }
    va = va + h * (fc * im3[c] + g3[c]);
    const double xa = x[c] + dt * va;
    const double da = xa - xb[c];
    dd[c] = da * da;
    v[c] = va;
    x[c] = xa;
    if (!LockRotation) {
      wa = wa + h * tc * ii3[c];
      w[c] = wa;
    } else {
      wa = w[c];  // locked: ω keeps its value (the closing kick's update of it is never stored, as in row())
    }
    ww[c] = wa * wa;
    f[c] = 0.0;  // used: the force kernels accumulate this step's forces from zero
    t[c] = 0.0;
  }
}

// The kick-drift on host backends, over work items of kRowsPerItem rows. A row's 3-vectors are interleaved in
// memory (x(i, 0..2) adjacent: what the pair kernel's gathers want), so a loop over rows reads them with
// stride 3, element by element. Here the update runs instead over the item's components as one flat array
// (x.data()[3i + a]): unit stride, full vector loads and stores; the per-row factors (1/m, 1/I) are expanded
// to the components first, and the per-row sums (displacement², |ω|²) come after, from the squares the flat
// loop left in small buffers. The arithmetic is KickDriftKernel::row's, operation by operation (no
// contraction into FMA in this file either): the same numbers bit for bit (tests/dem/test_kick_drift.cpp).
// GPUs launch KickDriftKernel a row a thread.
struct KickDriftChunked {
  using value_type = StepMonitor;
  static constexpr int kRowsPerItem = 128;
  static constexpr int kComps = 3 * kRowsPerItem;
  KickDriftKernel k;
  int np = 0;

  static int items(int np) { return (np + kRowsPerItem - 1) / kRowsPerItem; }

  template <bool ClosingKick, bool LockRotation>
  void operator()(TagKickDrift<ClosingKick, LockRotation>, const int item, StepMonitor& mon) const {
    static_assert(std::is_same<VecView::array_layout, Kokkos::LayoutRight>::value ||
                      !Kokkos::SpaceAccessibility<Kokkos::HostSpace, MemSpace>::accessible,  // (GPUs: never run)
                  "the flat loop reads a row's components as adjacent doubles");
    const int begin = item * kRowsPerItem;
    const int n = np - begin < kRowsPerItem ? np - begin : kRowsPerItem;
    const int m = 3 * n;
    const IntegrateParams& p = k.p;
    const double dt = p.dt, h = 0.5 * dt;  // locals: the stores below may alias p as far as the compiler knows
    const std::size_t o = 3 * static_cast<std::size_t>(begin);
    double* const x = k.x.data() + o;
    double* const v = k.v.data() + o;
    double* const w = k.w.data() + o;
    double* const f = k.force.data() + o;
    double* const t = k.torque.data() + o;
    const double* const xb = k.x_build.data() + o;
    const double* const im = k.inv_mass.data() + begin;
    const double* const ii = k.inv_inertia.data() + begin;
    alignas(64) double im3[kComps], ii3[kComps], g3[kComps], dd[kComps], ww[kComps];
    for (int r = 0; r < n; ++r)
      for (int a = 0; a < 3; ++a) {
        im3[3 * r + a] = im[r];
        ii3[3 * r + a] = ii[r];
        g3[3 * r + a] = p.g[a];
      }
#pragma GCC diagnostic push  // (GCC cannot see that the expansion above filled the m components it reads)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
    kick_drift_flat<ClosingKick, LockRotation>(m, dt, h, im3, ii3, g3, f, t, xb, x, v, w, dd, ww);
#pragma GCC diagnostic pop
    double* const w_inv_norm = k.w_inv_norm.data() + begin;
    double d2[kRowsPerItem];
    SIEVELAB_SIMD_LOOP()
    for (int r = 0; r < n; ++r) {
      // row(): d2 = 0 + dd0 + dd1 + dd2 (0 + dd0 is dd0 exactly), w2 = ww0 + ww1 + ww2, left to right
      d2[r] = (dd[3 * r] + dd[3 * r + 1]) + dd[3 * r + 2];
      const double w2 = (ww[3 * r] + ww[3 * r + 1]) + ww[3 * r + 2];
      w_inv_norm[r] = w2 > 0.0 ? 1.0 / Kokkos::Experimental::sqrt(w2) : 0.0;
    }
    // KickDriftKernel::monitor over the item, as one vector loop: the largest displacement (a NaN is no
    // candidate, as there: it is counted as non-finite and the step fails), the non-finite rows, and how many
    // rows moved far enough to mark their scene; only then the rows one by one.
    double largest = mon.max_disp2;
    int bad = 0, far = 0;
    const double join = p.join_skin2;
    SIEVELAB_SIMD_LOOP(reduction(max : largest) reduction(+ : bad, far))
    for (int r = 0; r < n; ++r) {
      largest = d2[r] > largest ? d2[r] : largest;
      bad += !(d2[r] <= KickDriftKernel::kFiniteDisp2);
      far += d2[r] > join;
    }
    mon.max_disp2 = largest;
    mon.nonfinite += bad;
    if (far > 0)
      for (int r = 0; r < n; ++r)
        if (d2[r] > join) k.moved(k.scene(begin + r)) = 1;
  }
};

}  // namespace sievelab
