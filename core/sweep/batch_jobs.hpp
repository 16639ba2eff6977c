#pragma once
// Sweep cases batched into one process (`sievelab batch`, docs/batching.md): on a GPU, hundreds of small
// cases in one world fill the card that one case cannot. Cases go into a batch with the cases that can
// share its world: the same domain, duration and observer interval, and the same particle classes and
// materials (so the same time step and cut-off: each case then runs as it runs alone). Among those, the
// cases go in index order, at most `batch` per job. Cases resumed from a checkpoint run alone.
#include <vector>

#include "core/sweep/case_runner.hpp"

namespace sievelab::sweep {

// The key that cases must share to be batched (from the case's scene: base plus its overrides).
std::string batch_key(const Manifest& m, const ManifestCase& c);

// The jobs for `todo`: batches of at most `batch` cases that share a key; single cases otherwise. A
// batch's case list goes to DIR/batches/<first case id>.cases, its log to <first case id>.log.
std::vector<Job> make_jobs(const Manifest& m, const SweepDir& d, const std::vector<JobCase>& todo,
                           const RunnerOptions& o, int batch);

}  // namespace sievelab::sweep
