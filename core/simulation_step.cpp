// Simulation::step: the velocity-Verlet loop (kokkos_kernels/integrate.hpp) around the force kernels.
// A file of its own so that it is compiled without contraction into FMA instructions even in a native
// build (core/CMakeLists.txt): the kick-drift kernel with the previous step's closing kick fused in must
// round exactly as the closing kick kernel does, or a run would depend on how its steps were split into
// step() calls (the Serial bit-for-bit guarantees of restarts and batches). The force kernels, in
// simulation.cpp, keep the contraction.
#include "core/simulation.hpp"
#include "kokkos_kernels/integrate.hpp"
#include "kokkos_kernels/integrate_chunked.hpp"
#include "kokkos_kernels/reduce_to_device.hpp"

namespace sievelab {

void Simulation::step(long n) {
  IntegrateParams ip;
  ip.dt = dt_;
  for (int a = 0; a < 3; ++a) ip.g[a] = spec_.gravity[a];
  ip.lock_rotation = opt_.lock_rotation ? 1 : 0;
  const double half_skin2 = 0.25 * skin_ * skin_;
  ip.join_skin2 = rebuild_join_ * rebuild_join_ * half_skin2;
  profile_.mark(StepProfile::Host);  // what the caller did since the last step
  const bool as_for = reductions_as_for();  // (the monitor was zeroed by the last compute_forces)
  for (long k = 0; k < n; ++k) {
    // a step's closing half kick is the next kick-drift's first part; the last one, below, leaves the
    // velocities synchronous with the positions when step() returns
    ip.closing_kick = k > 0 ? 1 : 0;
    KickDriftKernel kd{s_.x, s_.v, s_.w, s_.force, s_.torque, s_.x_build, s_.inv_mass, s_.inv_inertia,
                       s_.w_inv_norm, s_.scene_id, moved_, ip};
    // The one host synchronisation of a step: this kick-drift's monitor, and the overlap ratios the last
    // step's force kernels left (checked here, one kick-drift late, so that no launch waits on them).
    const View<StepMonitor> mon_dev(&flags_.data()->mon);  // member addresses: nothing is read on the host
    auto run = [&](auto tag) {
      if constexpr (Kokkos::SpaceAccessibility<Kokkos::HostSpace, MemSpace>::accessible) {
        if (opt_.kick_drift_chunks != 0) {  // the host's vectorised launch (integrate.hpp)
          reduce_to_device("sievelab::kick_drift_chunked",
                           Kokkos::RangePolicy<ExecSpace, decltype(tag)>(0, KickDriftChunked::items(np_)),
                           KickDriftChunked{kd, np_}, mon_dev);
          return;
        }
      }
      const Kokkos::RangePolicy<ExecSpace, decltype(tag)> policy(0, np_);
      if (as_for)
        Kokkos::parallel_for("sievelab::kick_drift", policy, KickDriftAsFor{kd, mon_dev.data(), half_skin2});
      else
        reduce_to_device("sievelab::kick_drift", policy, kd, mon_dev);
    };
    if (ip.closing_kick) {
      if (ip.lock_rotation) run(TagKickDrift<true, true>{});
      else run(TagKickDrift<true, false>{});
    } else {
      if (ip.lock_rotation) run(TagKickDrift<false, true>{});
      else run(TagKickDrift<false, false>{});
    }
    Kokkos::deep_copy(flags_host_, flags_);
    if (forces_unchecked_) check_ratios();
    const StepMonitor mon = flags_host_().mon;
    if (mon.nonfinite > 0) fail_scenes(nonfinite_failures());  // retires the scenes or throws
    profile_.mark(StepProfile::KickDrift);
    time_ += dt_;
    ++steps_;
    if (mon.max_disp2 > half_skin2) {  // some scene must: it and the scenes that join it (flagged by kick-drift)
      auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), moved_);
      rebuild_scenes(IntView(), 0, std::vector<int>(h.data(), h.data() + nscenes_), true);
    }
    compute_forces(dt_);
  }
  if (n > 0) {
    KickKernel kick{s_.v, s_.w, s_.force, s_.torque, s_.inv_mass, s_.inv_inertia, ip};
    Kokkos::parallel_for("sievelab::kick", Kokkos::RangePolicy<ExecSpace>(0, np_), kick);
    profile_.mark(StepProfile::Kick);
  }
  check_forces();  // the last step's overlaps
}

}  // namespace sievelab
