#pragma once
// Running the cases of a sweep as child processes, at most `jobs` at a time.
//
// The unit of work is a Job: the cases one child process runs and its command. Every job here is one case,
// `sievelab run BASE --set ... --out DIR/cases/<id> --quiet [--resume]` (single_case_job). A batched runner
// (M cases in one process, e.g. one GPU launch) would make one Job of several cases: each case's outcome is
// read from its own case folder when the job's process ends (summary.json: done), so run_jobs, the
// progress line, the failure records and the results table need no change.
#include <string>
#include <utility>
#include <vector>

#include "core/sweep/child_process.hpp"
#include "core/sweep/manifest.hpp"
#include "core/sweep/sweep_progress.hpp"

namespace sievelab::sweep {

// What a case folder says about its case.
enum class CaseState {
  pending,      // no folder, or one without summary, checkpoint or failure record (a start that was cut short)
  interrupted,  // a checkpoint: `sievelab run --resume` continues it
  done,         // summary.json
  failed,       // case_failed.json (written by the sweep when its child failed)
};
CaseState case_state(const CaseDir& d);
const char* state_name(CaseState s);

struct JobCase {
  int index = 0;        // into Manifest::cases
  bool resume = false;  // continue from its checkpoint; otherwise its folder is emptied first
};

struct Job {
  std::vector<JobCase> cases;
  ChildCommand command;
};

struct RunnerOptions {
  std::string exe;  // the sievelab executable (as the records show it)
  // what the children execute: empty, `exe`; /proc/self/exe for this sweep's own binary, so that every
  // case runs the binary the sweep started with even when a rebuild replaces the file meanwhile
  std::string exec_path;
  int jobs = 1;     // child processes at a time
  std::vector<std::pair<std::string, std::string>> env;  // for every child (OMP_NUM_THREADS, CUDA_VISIBLE_DEVICES)
  int rank = 0;
};

Job single_case_job(const Manifest& m, const SweepDir& d, const JobCase& c, const RunnerOptions& o);

struct RunTally {
  int done = 0, failed = 0, interrupted = 0, not_started = 0;
  bool stopped = false;  // SIGINT or SIGTERM arrived
};

// Runs the jobs in order. SIGINT or SIGTERM (Ctrl-C; mpirun passes it on) stops it: no new job starts,
// and each running child gets one SIGINT, on which `sievelab run` writes a checkpoint and exits; a second
// signal kills the children at once. A job that fails does not stop the others: each of its cases without
// a summary gets case_failed.json with the exit status and the end of its log.
RunTally run_jobs(const Manifest& m, const SweepDir& d, const std::vector<Job>& jobs, const RunnerOptions& o,
                  SweepProgress& progress);

}  // namespace sievelab::sweep
