#pragma once
// Sweep cases batched into one process (`sievelab batch`, docs/batching.md): on a GPU, hundreds of small
// cases in one world fill the card that one case cannot. Cases go into a batch with the cases that can
// share its world: the same domain, duration and observer interval, and the same particle classes and
// materials (so the same time step and cut-off: each case then runs as it runs alone). Among those, the
// cases go in index order, at most `batch` per job. A case resumed from its own checkpoint runs alone; a
// batch that a killed sweep left with a checkpoint (batch_checkpoint.json in its first case's folder)
// resumes as it was, with the same cases in the same order, before any other job.
#include <vector>

#include "core/sweep/case_runner.hpp"

namespace sievelab::sweep {

// The key that cases must share to be batched (from the case's scene: base plus its overrides); without
// the classes' sizes when `with_sizes` is false.
std::string batch_key(const Manifest& m, const ManifestCase& c, bool with_sizes = true);

// The jobs for `todo`: batches of at most `batch` cases that share a key; single cases otherwise. A
// batch's case list goes to DIR/batches/<first case id>.cases, its log to <first case id>.log.
//
// size_spread > 1 also lets cases that differ only in their particle sizes share a batch, when their
// smallest diameters differ by at most that factor: a percolation sweep whose fines size is an LHS
// variable has as many keys as fines sizes (Table 3-2: 42, seven cases each), too few cases per key to
// fill a GPU. The time step of one material scales with the smallest diameter (chapter 3.2.1), and a
// batch runs at the smallest time step of its scenes (core/run/batch_world.cpp), so a case then runs at a
// time step up to size_spread times smaller than alone (summary.json: dt_s): within the stable range,
// the same physics at a finer step. Such cases are grouped by size, largest first.
std::vector<Job> make_jobs(const Manifest& m, const SweepDir& d, const std::vector<JobCase>& todo,
                           const RunnerOptions& o, int batch, double size_spread = 1.0);

// The cases of `todo` as make_jobs groups them, one group per job (a single case is a group of one), in
// the order the jobs run; writes nothing. A chunk (--limit) takes its cases in this order, so that it runs
// whole batches rather than a few cases of each.
std::vector<std::vector<JobCase>> batch_groups(const Manifest& m, const SweepDir& d, const std::vector<JobCase>& todo,
                                               int batch, double size_spread = 1.0);

}  // namespace sievelab::sweep
