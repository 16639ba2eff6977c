#include "core/sweep/sweep_run.hpp"

#include <sched.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "core/errors.hpp"
#include "core/sweep/batch_jobs.hpp"
#include "core/sweep/case_runner.hpp"
#include "core/sweep/cases.hpp"
#include "core/sweep/manifest.hpp"
#include "core/sweep/ranks.hpp"
#include "core/sweep/results_table.hpp"
#include "core/sweep/sweep_file.hpp"
#include "core/sweep/sweep_lock.hpp"

namespace sievelab::sweep {
namespace {

namespace fs = std::filesystem;

// Rank 0's verdict on the sweep file, thrown on rank 0 once every rank knows it (they all leave then).
struct RejectedSweep : InputError {
  using InputError::InputError;
};

int cores_available() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

// The cores one rank may use: its affinity when the launcher bound it; the host's share otherwise.
int cores_per_rank(const Ranks& r) {
  int c = cores_available();
  const int host = static_cast<int>(std::thread::hardware_concurrency());
  if (r.local_size() > 1 && c >= host) c = std::max(1, c / r.local_size());
  return c;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string part; std::getline(in, part, sep);)
    if (!part.empty()) out.push_back(part);
  return out;
}

// The number of children at a time and their environment on this rank.
RunnerOptions runner_options(const SweepOptions& o, const Ranks& ranks, const std::string& label) {
  RunnerOptions r;
  r.exe = o.exe.empty() ? self_executable() : o.exe;
  if (o.exe.empty()) r.exec_path = "/proc/self/exe";
  r.rank = ranks.rank();
  const int cores = cores_per_rank(ranks);
  r.jobs = o.jobs > 0 ? o.jobs : (o.device == Device::gpu ? 1 : cores);
  if (o.device == Device::cpu_threads) {
    if (const char* given = std::getenv("OMP_NUM_THREADS")) {
      const int t = std::atoi(given);
      if (t * r.jobs > cores && !o.quiet)
        std::cerr << "sievelab sweep" << label << ": warning: " << r.jobs << " jobs x OMP_NUM_THREADS=" << t << " > "
                  << cores << " cores\n";
    } else {
      r.env.emplace_back("OMP_NUM_THREADS", std::to_string(std::max(1, cores / r.jobs)));
    }
  }
  if (o.device == Device::gpu && ranks.local_size() > 1) {
    // one GPU per rank: the local rank's device, or its entry of a list the launcher or user gave
    const char* given = std::getenv("CUDA_VISIBLE_DEVICES");
    const std::vector<std::string> list = given ? split(given, ',') : std::vector<std::string>{};
    r.env.emplace_back("CUDA_VISIBLE_DEVICES",
                       list.empty() ? std::to_string(ranks.local_rank())
                                    : list[static_cast<std::size_t>(ranks.local_rank()) % list.size()]);
  }
  return r;
}

std::string design_text(const SweepSpec& s, std::size_t n) {
  std::vector<std::string> parts;
  for (const GridAxis& a : s.grid) parts.push_back(std::to_string(a.values.size()));
  std::string grid;
  for (const std::string& p : parts) grid += (grid.empty() ? "" : " x ") + p;
  std::string out;
  const auto add = [&](const std::string& p) { out += (out.empty() ? "" : ") x (") + p; };
  if (!s.grid.empty()) add("grid " + grid);
  if (!s.cases.empty()) add(std::to_string(s.cases.size()) + " listed cases");
  if (s.lhs) add("LHS " + std::to_string(s.lhs->samples) + " samples");
  if (s.repeats > 1 || out.empty()) add(std::to_string(s.repeats) + (s.repeats == 1 ? " repeat" : " repeats"));
  return std::to_string(n) + " cases = (" + out + ")";
}

struct Plan {
  std::vector<JobCase> todo;
  int done = 0, failed = 0, resumed = 0;
};

Plan make_plan(const Manifest& m, const SweepDir& d, bool retry_failed) {
  Plan p;
  for (const ManifestCase& c : m.cases) {
    switch (case_state(d.case_dir(c.id))) {
      case CaseState::done: ++p.done; break;
      case CaseState::failed:
        if (retry_failed) p.todo.push_back({c.index, false});
        else ++p.failed;
        break;
      case CaseState::interrupted:
        p.todo.push_back({c.index, true});
        ++p.resumed;
        break;
      default: p.todo.push_back({c.index, false}); break;
    }
  }
  return p;
}

void print_dry_run(const SweepSpec& s, const std::vector<Case>& cases, const std::string& out) {
  std::cout << "sweep \"" << s.name << "\" (" << s.file << "): " << design_text(s, cases.size()) << "\n"
            << "base scene: " << s.base << "\n";
  for (const Value& v : s.fixed) std::cout << "every case: " << v.key << " = " << v.literal << "\n";
  for (const Case& c : cases) std::cout << "  " << c.id << "  " << describe(c) << "\n";
  std::cout << "the scenes of all " << cases.size() << " cases load; nothing was run (--dry-run)\n";
  if (out.empty()) return;
  const SweepDir d{out};
  if (!fs::exists(d.manifest())) return;
  const Manifest m = make_manifest(s, cases);
  const std::string note = write_or_check_manifest(d, m, false);
  if (!note.empty()) std::cout << note << "\n";
  const Plan p = make_plan(m, d, false);
  std::cout << out << ": " << p.done << " done, " << p.failed << " failed, " << p.todo.size() << " to run ("
            << p.resumed << " from checkpoints)\n";
}

void print_collected(const ResultsTable& t, const SweepDir& d) {
  std::cerr << "sievelab sweep: " << t.done << "/" << t.rows << " cases done";
  if (t.failed) std::cerr << ", " << t.failed << " failed (" << d.failed() << ")";
  if (t.interrupted) std::cerr << ", " << t.interrupted << " interrupted";
  if (t.pending) std::cerr << ", " << t.pending << " not run";
  std::cerr << "; results in " << d.results_csv() << " and " << d.results_h5() << "\n";
}

int sweep_body(const SweepOptions& o, const Ranks& ranks) {
  const bool root = ranks.rank() == 0;
  const std::string label =
      ranks.size() > 1 ? " [rank " + std::to_string(ranks.rank()) + "/" + std::to_string(ranks.size()) + "]" : "";
  const SweepDir d{o.out.empty() ? "" : fs::absolute(o.out).lexically_normal().string()};
  SweepLock lock;

  // Rank 0 reads and checks everything before anything is written; the others wait for its verdict.
  std::string error;
  bool ok = true;
  if (root) {
    try {
      const SweepSpec spec = load_sweep(o.sweep_file);
      const std::vector<Case> cases = cases_with_scenes(spec);
      if (o.dry_run) {
        print_dry_run(spec, cases, o.out);
      } else {
        if (o.out.empty()) throw InputError("sievelab sweep: --out DIR is required (the folder of the sweep)");
        fs::create_directories(o.out);
        lock.acquire_exclusive(d, o.quiet);
        const std::string note = write_or_check_manifest(d, make_manifest(spec, cases));
        if (!note.empty() && !o.quiet) std::cerr << "sievelab sweep: " << note << "\n";
      }
    } catch (const std::exception& e) {
      error = e.what();
      ok = false;
    }
  }
  if (!ranks.broadcast(ok)) {
    if (root) throw RejectedSweep(error);
    return 1;
  }
  if (o.dry_run) return 0;

  const Manifest m = read_manifest(d);
  lock.share_busy(d);
  // One view of the folder, rank 0's, so that the ranks split the same list.
  Plan plan;
  std::vector<int> encoded;
  const int batch = o.batch > 0 ? o.batch : (o.device == Device::gpu ? 256 : 1);
  if (root) {
    plan = make_plan(m, d, o.retry_failed);
    if (o.restrict_to_only) {
      const std::set<int> wanted(o.only.begin(), o.only.end());
      std::vector<JobCase> kept;
      for (const JobCase& c : plan.todo)
        if (wanted.count(c.index)) kept.push_back(c);
      plan.todo = kept;
    }
    // a chunk (--limit) takes the cases in the order the jobs would run them: whole batches first
    const bool chunk = o.limit > 0 && static_cast<int>(plan.todo.size()) > o.limit;
    for (const auto& g : batch_groups(m, d, plan.todo, chunk ? batch : 1, o.size_spread))
      for (const JobCase& c : g) encoded.push_back(2 * c.index + (c.resume ? 1 : 0));
    if (chunk) encoded.resize(static_cast<std::size_t>(o.limit));
  }
  ranks.broadcast(encoded);
  std::vector<JobCase> mine;
  for (std::size_t i = 0; i < encoded.size(); ++i)
    if (static_cast<int>(i % static_cast<std::size_t>(ranks.size())) == ranks.rank())
      mine.push_back({encoded[i] / 2, encoded[i] % 2 == 1});

  const RunnerOptions ro = runner_options(o, ranks, label);
  if (root && !o.quiet) {
    std::cerr << "sievelab sweep \"" << m.name << "\": " << m.cases.size() << " cases in " << d.dir << ": " << plan.done
              << " done, ";
    if (plan.failed) std::cerr << plan.failed << " failed (--retry-failed runs them again), ";
    std::cerr << plan.todo.size() << " to run";
    if (encoded.size() < plan.todo.size()) std::cerr << ", " << encoded.size() << " of them now (--limit)";
    if (plan.resumed) std::cerr << " (" << plan.resumed << " from their checkpoints)";
    std::cerr << "; " << ro.jobs << (ro.jobs == 1 ? " job" : " jobs");
    if (ranks.size() > 1) std::cerr << " per rank on " << ranks.size() << " ranks";
    std::cerr << "\n";
  }
  const std::vector<Job> jobs = make_jobs(m, d, mine, ro, batch, o.size_spread);
  const bool one = ranks.size() == 1;  // several ranks: each reports its own share
  // the progress counts what this run can reach: the whole design, or a round's cases (--active) on top of
  // those already done or failed
  const int reach = o.restrict_to_only ? plan.done + plan.failed + static_cast<int>(encoded.size())
                                       : static_cast<int>(m.cases.size());
  SweepProgress progress(one ? reach : static_cast<int>(mine.size()), one ? plan.done : 0, one ? plan.failed : 0, label,
                         !o.quiet);
  const RunTally tally = run_jobs(m, d, jobs, ro, progress);

  const bool all_finished = ranks.all(!tally.stopped);  // also the barrier before rank 0 reads every case
  if (!root) return all_finished ? 0 : 130;
  const ResultsTable t = collect_results(m, d);
  write_results(t, m, d);
  print_collected(t, d);
  if (!all_finished) {
    std::cerr << "sievelab sweep: interrupted; run the same command again to finish the sweep\n";
    return 130;
  }
  return t.failed > 0 ? 3 : 0;
}

}  // namespace

int run_sweep(const SweepOptions& o) {
  if (!Ranks::built_with_mpi() && Ranks::launched_by_mpi() && !o.quiet)
    std::cerr << "sievelab sweep: warning: started by an MPI launcher, but this sievelab was built without MPI "
                 "(SIEVELAB_ENABLE_MPI): every process runs the whole sweep, one after another (the folder's lock "
                 "keeps them apart)\n";
  const Ranks ranks;
  if (ranks.size() == 1) return sweep_body(o, ranks);
  try {
    return sweep_body(o, ranks);
  } catch (const RejectedSweep&) {
    throw;  // every rank has left sweep_body: MPI_Finalize will not wait for anyone
  } catch (const std::exception& e) {
    // an error on one rank while the others go on: they would wait for it forever
    std::cerr << "sievelab sweep [rank " << ranks.rank() << "/" << ranks.size() << "]: error: " << e.what() << "\n";
    ranks.abort(1);
  }
}

int collect_only(const std::string& dir, bool quiet) {
  const SweepDir d{dir};
  const Manifest m = read_manifest(d);
  const ResultsTable t = collect_results(m, d);
  write_results(t, m, d);
  if (!quiet) print_collected(t, d);
  return 0;
}

}  // namespace sievelab::sweep
