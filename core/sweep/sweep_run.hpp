#pragma once
// `sievelab sweep`: reads and checks the sweep, writes (or checks) the manifest, runs the cases that are
// not done (spread over MPI ranks when started by mpirun), and collects the results table
// (docs/sweeps.md). Exit status: 0 when every case is done, 3 when the sweep ended with failed cases,
// 130 when it was interrupted (rerun the same command to continue); errors throw.
#include <string>
#include <vector>

namespace sievelab::sweep {

// What the children compute on: it sets the default number of jobs and the children's environment.
enum class Device {
  cpu,          // Serial: one core per child; jobs = cores
  cpu_threads,  // OpenMP: jobs = cores, OMP_NUM_THREADS = cores / jobs (unless set)
  gpu,          // CUDA: one child at a time per rank, one GPU per rank (CUDA_VISIBLE_DEVICES)
};

struct SweepOptions {
  std::string sweep_file;
  std::string out;
  int jobs = 0;  // 0: the default of the device
  int batch = 0;  // cases per process (core/sweep/batch_jobs.hpp); 0: 256 on a GPU build, 1 otherwise
  double size_spread = 1;  // > 1: cases differing in particle sizes within this factor share batches
  int limit = 0;  // > 0: run at most this many of the cases to run (a chunk of a sweep), then collect
  // Run only these cases (manifest indices) of those still to run, then collect: an active-learning round
  // (cli/sweep_active.cpp); `restrict_to_only` with an empty list writes the manifest and runs nothing.
  bool restrict_to_only = false;
  std::vector<int> only;
  bool dry_run = false;
  bool retry_failed = false;
  bool quiet = false;  // no progress lines (errors and the final line still print)
  Device device = Device::cpu;
  std::string exe;  // the sievelab executable for the children; empty: this one
};

int run_sweep(const SweepOptions& o);

// Rebuilds DIR/results.csv, results.h5 and failed.json from the case folders (also while a sweep runs).
int collect_only(const std::string& dir, bool quiet);

}  // namespace sievelab::sweep
