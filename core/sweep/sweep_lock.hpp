#pragma once
// Keeping sweeps apart in one folder, with flock(2) (released by the kernel when a process dies, kill -9
// included):
//   .sweep.lock  exclusive, held by the sweep (rank 0) for its lifetime: one sweep per folder at a time;
//   .sweep.busy  shared, held by every rank and inherited by every child `sievelab run`; a new sweep takes
//                it exclusively once before it touches anything, so it waits until the children of a
//                killed sweep (which the kernel sends SIGINT: they write a checkpoint and exit) are gone.
#include <string>

#include "core/sweep/sweep_dir.hpp"

namespace sievelab::sweep {

class SweepLock {
 public:
  SweepLock() = default;
  SweepLock(const SweepLock&) = delete;
  SweepLock& operator=(const SweepLock&) = delete;
  ~SweepLock();

  // Rank 0, before it writes anything: takes .sweep.lock, then waits until .sweep.busy is free. Prints a
  // line on stderr when it has to wait (unless quiet).
  void acquire_exclusive(const SweepDir& d, bool quiet);
  // Every rank, once rank 0 holds .sweep.lock: a shared hold of .sweep.busy that the children inherit.
  void share_busy(const SweepDir& d);

 private:
  int lock_fd_ = -1, busy_fd_ = -1;
};

}  // namespace sievelab::sweep
