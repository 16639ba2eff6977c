// `sievelab sweep SWEEP.toml --out DIR [--jobs N] [--dry-run] [--retry-failed] [--quiet]` runs the cases of a
// sweep file as `sievelab run` children and collects their summaries into DIR/results.csv and results.h5;
// `sievelab sweep --collect-only DIR` rebuilds the table. Under `mpirun -np N` the ranks share the cases.
// The format and the folder: docs/sweeps.md; the work: core/sweep/.
#include <CLI/CLI.hpp>
#include <Kokkos_Core.hpp>

#include <memory>
#include <type_traits>

#include "cli/commands.hpp"
#include "core/errors.hpp"
#include "cli/sweep_active.hpp"
#include "core/sweep/sweep_run.hpp"

namespace sievelab::cli {

namespace {

struct SweepArgs {
  sweep::SweepOptions options;
  std::string collect_dir;
  ActiveSweepArgs active;
};

// What the children of this build compute on: the default execution space tells (no Kokkos start needed).
sweep::Device build_device() {
  using Exec = Kokkos::DefaultExecutionSpace;
  if (!std::is_same<Exec::memory_space, Kokkos::HostSpace>::value) return sweep::Device::gpu;
  if (std::is_same<Exec, Kokkos::Serial>::value) return sweep::Device::cpu;
  return sweep::Device::cpu_threads;
}

int sweep_command(SweepArgs a) {
  if (!a.collect_dir.empty()) {
    if (!a.options.sweep_file.empty() || !a.options.out.empty())
      throw InputError("sievelab sweep: --collect-only DIR takes no sweep file and no --out");
    return sweep::collect_only(a.collect_dir, a.options.quiet);
  }
  if (a.options.sweep_file.empty())
    throw InputError("sievelab sweep: a sweep file is required (or --collect-only DIR); see docs/sweeps.md");
  if (a.options.jobs < 0) throw InputError("sievelab sweep: --jobs must be >= 1");
  if (a.options.batch < 0) throw InputError("sievelab sweep: --batch must be >= 1");
  if (!(a.options.size_spread >= 1)) throw InputError("sievelab sweep: --batch-size-spread must be >= 1");
  if (a.options.limit < 0) throw InputError("sievelab sweep: --limit must be >= 1");
  a.options.device = build_device();
  if (!a.active.key.empty()) {
    if (a.options.limit > 0) throw InputError("sievelab sweep: --active chooses its own cases; drop --limit (use --max-cases)");
#ifdef SIEVELAB_HAVE_ML
    return run_active_sweep(a.options, a.active);
#else
    throw InputError("sievelab sweep: --active needs the ML component (build with SIEVELAB_ENABLE_ML=ON)");
#endif
  }
  return sweep::run_sweep(a.options);
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run the cases of a sweep file (grid, listed cases, Latin hypercube) and collect their results");
  cmd->add_option("sweep", a->options.sweep_file, "sweep file (TOML, see docs/sweeps.md)");
  cmd->add_option("--out", a->options.out, "sweep folder: the cases, the manifest and the results table");
  cmd->add_option("--jobs", a->options.jobs,
                  "child processes at a time (per MPI rank); default: the cores, or 1 on a GPU build");
  cmd->add_option("--batch", a->options.batch,
                  "cases per process, run batched in one world (sievelab batch); default: 256 on a GPU build, 1 otherwise");
  cmd->add_option("--batch-size-spread", a->options.size_spread,
                  "let cases that differ only in particle sizes share a batch when their smallest diameters differ by at most "
                  "this factor (the batch runs at the smallest time step); default 1: only equal sizes");
  cmd->add_option("--limit", a->options.limit, "run at most this many of the cases still to run (a chunk), then collect");
  cmd->add_flag("--dry-run", a->options.dry_run, "print the cases and check that every case's scene loads; run nothing");
  cmd->add_flag("--retry-failed", a->options.retry_failed, "run the cases that failed in an earlier run again");
  cmd->add_option("--collect-only", a->collect_dir, "rebuild DIR/results.csv and results.h5 from its cases; run nothing");
  cmd->add_flag("--quiet", a->options.quiet, "no progress lines");
  cmd->add_option("--active", a->active.key,
                  "run the cases in active-learning rounds on this summary key (e.g. vp) instead of all (issue 8)");
  cmd->add_option("--active-task", a->active.task, "regression (largest GPR variance next) or classification (straddle next)")
      ->check(CLI::IsMember({"regression", "classification"}));
  cmd->add_option("--initial", a->active.initial, "--active: cases of the first (maximin) round");
  cmd->add_option("--per-round", a->active.per_round, "--active: cases per later round");
  cmd->add_option("--max-cases", a->active.max_cases, "--active: stop at this many cases run (default: the whole design)");
  cmd->add_option("--goal", a->active.goal,
                  "--active: stop when the GPR's expected error over the cases not run is at most this (regression: "
                  "its RMSE; classification: the fraction still uncertain)");
  cmd->callback([a]() {
    const int rc = sweep_command(*a);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace sievelab::cli
