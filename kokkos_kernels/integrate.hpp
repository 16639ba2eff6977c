#pragma once
// Velocity-Verlet integration of translation and rotation (Eq. 3.1, 3.2 / 4.1, 4.2), split into the
// half kick + drift before the forces and the half kick after them.
#include "kokkos_kernels/types.hpp"

namespace sievelab {

// Largest squared displacement since the last neighbour build and the number of non-finite coordinates.
struct StepMonitor {
  double max_disp2;
  int nonfinite;
  KOKKOS_INLINE_FUNCTION StepMonitor() : max_disp2(0.0), nonfinite(0) {}
  KOKKOS_INLINE_FUNCTION void operator+=(const StepMonitor& o) {
    if (o.max_disp2 > max_disp2) max_disp2 = o.max_disp2;
    nonfinite += o.nonfinite;
  }
  KOKKOS_INLINE_FUNCTION void operator+=(const volatile StepMonitor& o) volatile {
    if (o.max_disp2 > max_disp2) max_disp2 = o.max_disp2;
    nonfinite += o.nonfinite;
  }
};

// What the kernels of a step report to the host, in one struct read back with one copy per step.
struct StepFlags {
  StepMonitor mon;  // kick-drift: largest displacement since the build, non-finite rows
  double ratio[2];  // force kernels: largest overlap / smaller diameter, pair and wall
};

struct IntegrateParams {
  double dt = 0;
  double join_skin2 = 0;  // (rebuild_join·skin/2)²: a particle that moved farther marks its scene to join one
  double g[3] = {0, 0, 0};
  int lock_rotation = 0;
  int closing_kick = 0;  // kick-drift: first the last step's closing half kick (the same forces), fused
};

// Half kick with the last forces, drift, then zero the force and torque arrays for the next accumulation.
// With closing_kick, the previous step's closing half kick (KickKernel) comes first, with the same forces
// and the same arithmetic: one pass over the rows per step instead of two, and the same numbers.
// moved(s) is set for a scene s of which some particle moved more than rebuild_join·skin/2 since its last
// build; the monitor's largest displacement says whether some scene must be rebuilt.
template <bool ClosingKick, bool LockRotation>
struct TagKickDrift {};

struct KickDriftKernel {
  using value_type = StepMonitor;  // (the tagged operator is a template: Kokkos cannot deduce it)
  VecView x, v, w, force, torque, x_build;
  ScalarView inv_mass, inv_inertia, w_inv_norm;
  IntView scene, moved;
  IntegrateParams p;

  // The row is read into registers first and written once: the views may alias as far as the compiler knows,
  // so reading as it writes would reload every value after every store. The two run-time switches are tags
  // (the closing kick is on for every step but a call's first; rotation is locked in the friction tests).
  template <bool ClosingKick, bool LockRotation>
  KOKKOS_INLINE_FUNCTION void operator()(TagKickDrift<ClosingKick, LockRotation> tag, const int i,
                                         StepMonitor& mon) const {
    monitor(i, row(tag, i), mon);
  }

  // The row's update; returns its squared displacement since the build. Without branches (the host's
  // chunked launch, KickDriftChunked, vectorises a loop over rows of it).
  template <bool ClosingKick, bool LockRotation>
  KOKKOS_FORCEINLINE_FUNCTION double row(TagKickDrift<ClosingKick, LockRotation>, const int i) const {
    const double h = 0.5 * p.dt;
    const double im = inv_mass(i), ii = inv_inertia(i);
    double f[3], t[3], va[3], wa[3], xa[3], xb[3];
    for (int a = 0; a < 3; ++a) {
      f[a] = force(i, a);
      t[a] = torque(i, a);
      va[a] = v(i, a);
      wa[a] = w(i, a);
      xa[a] = x(i, a);
      xb[a] = x_build(i, a);
    }
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a) {
      if (ClosingKick) {
        va[a] += h * (f[a] * im + p.g[a]);
        wa[a] += h * t[a] * ii;
      }
      va[a] = va[a] + h * (f[a] * im + p.g[a]);
      xa[a] = xa[a] + p.dt * va[a];
      const double da = xa[a] - xb[a];
      d2 += da * da;
      if (!LockRotation) wa[a] = wa[a] + h * t[a] * ii;
    }
    for (int a = 0; a < 3; ++a) {
      v(i, a) = va[a];
      x(i, a) = xa[a];
      if (!LockRotation) w(i, a) = wa[a];
      force(i, a) = 0.0;  // used: the force kernels accumulate this step's forces from zero
      torque(i, a) = 0.0;
    }
    // (with rotation locked, w keeps its value and wa is not written back: the closing kick's update of it,
    // as in KickKernel, is never stored)
    const double w2 = LockRotation ? w(i, 0) * w(i, 0) + w(i, 1) * w(i, 1) + w(i, 2) * w(i, 2)
                                   : wa[0] * wa[0] + wa[1] * wa[1] + wa[2] * wa[2];
    w_inv_norm(i) = w2 > 0.0 ? 1.0 / Kokkos::Experimental::sqrt(w2) : 0.0;
    return d2;
  }

  static constexpr double kFiniteDisp2 = 1e60;  // a larger squared displacement is a non-finite row

  // What row i's displacement tells the step.
  KOKKOS_INLINE_FUNCTION void monitor(const int i, const double d2, StepMonitor& mon) const {
    // One comparison finds a non-finite row: a NaN or infinite velocity makes the new position NaN or
    // infinite, and a NaN or infinite position makes d2 NaN or infinite (x_build is finite), as does a
    // position 1e30 m from where the row was built. (One test per row instead of nine: this kernel is
    // bound by its instruction count on a CPU.)
    const bool bad = !(d2 <= kFiniteDisp2);
    if (d2 > mon.max_disp2) mon.max_disp2 = d2;
    if (d2 > p.join_skin2) moved(scene(i)) = 1;  // every writer writes 1
    if (bad) mon.nonfinite += 1;
  }
};

// The kick-drift as a parallel_for (SimOptions::reductions_as_for; see MaxAboveAsFor in
// reduce_to_device.hpp): a row adds to `out`, zeroed before, only a displacement past `rebuild_disp2` (half
// the skin, squared: the host then rebuilds) and its non-finite count, with atomics. Those are the only
// questions the host asks of the monitor.
struct KickDriftAsFor {
  KickDriftKernel k;
  StepMonitor* out;
  double rebuild_disp2;
  template <class Tag>
  KOKKOS_INLINE_FUNCTION void operator()(Tag tag, const int i) const {
    StepMonitor m;
    k(tag, i, m);
    if (m.max_disp2 > rebuild_disp2) Kokkos::atomic_fetch_max(&out->max_disp2, m.max_disp2);
    if (m.nonfinite > 0) Kokkos::atomic_add(&out->nonfinite, m.nonfinite);
  }
};

struct KickKernel {
  VecView v, w, force, torque;
  ScalarView inv_mass, inv_inertia;
  IntegrateParams p;

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const double h = 0.5 * p.dt;
    for (int a = 0; a < 3; ++a) {
      v(i, a) += h * (force(i, a) * inv_mass(i) + p.g[a]);
      if (!p.lock_rotation) w(i, a) += h * torque(i, a) * inv_inertia(i);
    }
  }
};

}  // namespace sievelab
