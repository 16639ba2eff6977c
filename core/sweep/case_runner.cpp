#include "core/sweep/case_runner.hpp"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <ctime>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "core/io/atomic_write.hpp"

namespace sievelab::sweep {
namespace {

namespace fs = std::filesystem;

volatile std::sig_atomic_t g_signals = 0;

extern "C" void on_stop_signal(int) { g_signals = g_signals + 1; }

// SIGINT and SIGTERM counted while alive (no SA_RESTART: they interrupt the sleep); the old handlers come back.
class StopSignals {
 public:
  StopSignals() {
    g_signals = 0;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  int count() const { return g_signals; }

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

std::string now_iso() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::string joined(const std::vector<std::string>& argv) {
  std::string out;
  for (const std::string& a : argv) out += (out.empty() ? "" : " ") + a;
  return out;
}

// The one-line error of a failed case: what `sievelab run` wrote to error.json, else its log's last line.
std::string case_error(const CaseDir& cd, const ExitStatus& status) {
  std::ifstream in(cd.run_error());
  if (in) {
    try {
      const nlohmann::json j = nlohmann::json::parse(in);
      if (j.contains("error") && j["error"].is_string()) return j["error"];
    } catch (const nlohmann::json::exception&) {
    }
  }
  const std::string last = tail_lines(cd.log(), 1, 1000);
  return last.empty() ? status.str() : last;
}

void record_failure(const ManifestCase& c, const CaseDir& cd, const ExitStatus& status, int rank, const std::string& log) {
  nlohmann::json j;
  j["id"] = c.id;
  j["index"] = c.index;
  j["status"] = status.str();
  j["exit_code"] = status.code;
  j["signal"] = status.signal;
  j["error"] = case_error(cd, status);
  j["log_tail"] = tail_lines(log, 20);  // the case's run.log, or its batch's log
  j["time"] = now_iso();
  j["host"] = host_name();
  j["rank"] = rank;
  write_file_atomic(cd.failed(), j.dump(2) + "\n");
}

bool interrupted_status(const ExitStatus& s) { return s.code == 130 || s.signal == SIGINT; }

struct Running {
  pid_t pid;
  std::size_t job;
};

}  // namespace

CaseState case_state(const CaseDir& d) {
  std::error_code ec;
  if (fs::exists(d.summary(), ec)) return CaseState::done;
  if (fs::exists(d.failed(), ec)) return CaseState::failed;
  if (fs::exists(d.checkpoint(), ec)) return CaseState::interrupted;
  return CaseState::pending;
}

const char* state_name(CaseState s) {
  switch (s) {
    case CaseState::done: return "done";
    case CaseState::failed: return "failed";
    case CaseState::interrupted: return "interrupted";
    default: return "pending";
  }
}

Job single_case_job(const Manifest& m, const SweepDir& d, const JobCase& c, const RunnerOptions& o) {
  const ManifestCase& mc = m.cases.at(static_cast<std::size_t>(c.index));
  const CaseDir cd = d.case_dir(mc.id);
  Job job;
  job.cases = {c};
  std::vector<std::string>& argv = job.command.argv;
  argv = {o.exe, "run", m.base};
  job.command.exec_path = o.exec_path;
  for (const std::string& s : mc.set) argv.insert(argv.end(), {"--set", s});
  argv.insert(argv.end(), {"--out", cd.dir, "--quiet"});
  if (c.resume) argv.push_back("--resume");
  job.command.log = cd.log();
  job.command.env = o.env;
  return job;
}

RunTally run_jobs(const Manifest& m, const SweepDir& d, const std::vector<Job>& jobs, const RunnerOptions& o,
                  SweepProgress& progress) {
  StopSignals signals;
  RunTally tally;
  std::deque<std::size_t> queue;
  for (std::size_t j = 0; j < jobs.size(); ++j) queue.push_back(j);
  std::vector<Running> running;
  int signals_handled = 0;
  const std::string host = host_name();

  auto launch = [&](std::size_t j) {
    const Job& job = jobs[j];
    for (const JobCase& c : job.cases) {
      const CaseDir cd = d.case_dir(m.cases.at(static_cast<std::size_t>(c.index)).id);
      if (!c.resume) fs::remove_all(cd.dir);  // a start that was cut short leaves files a fresh run must not see
      fs::create_directories(cd.dir);
    }
    ChildCommand cmd = job.command;
    const std::string started = now_iso();
    cmd.header = "# sievelab sweep, " + started + " on " + host + " (rank " + std::to_string(o.rank) + "): " +
                 joined(cmd.argv) + "\n";
    const pid_t pid = spawn(cmd);
    running.push_back({pid, j});
    for (const JobCase& c : job.cases) {
      const ManifestCase& mc = m.cases.at(static_cast<std::size_t>(c.index));
      nlohmann::json rec;
      rec["id"] = mc.id;
      rec["index"] = mc.index;
      rec["command"] = job.command.argv;
      rec["env"] = nlohmann::json::object();
      for (const auto& [k, v] : job.command.env) rec["env"][k] = v;
      rec["host"] = host;
      rec["rank"] = o.rank;
      rec["pid"] = pid;
      rec["started"] = started;
      rec["resumed"] = c.resume;
      write_file_atomic(d.case_dir(mc.id).record(), rec.dump(2) + "\n");
      progress.started();
    }
  };

  auto ended = [&](const Running& r, const ExitStatus& status) {
    for (const JobCase& c : jobs[r.job].cases) {
      const ManifestCase& mc = m.cases.at(static_cast<std::size_t>(c.index));
      const CaseDir cd = d.case_dir(mc.id);
      if (case_state(cd) == CaseState::done) {
        ++tally.done;
        progress.finished(true);
      } else if (signals_handled > 0 || interrupted_status(status)) {
        ++tally.interrupted;  // its checkpoint (if it got to write one) is resumed by the next run
        progress.interrupted();
      } else {
        record_failure(mc, cd, status, o.rank, jobs[r.job].command.log);
        ++tally.failed;
        progress.finished(false);
      }
    }
  };

  while (!queue.empty() || !running.empty()) {
    if (signals.count() > signals_handled) {
      // first signal: one SIGINT per child (its process group), which checkpoints; later ones: SIGKILL
      const int sig = signals_handled == 0 ? SIGINT : SIGKILL;
      for (const Running& r : running) ::kill(-r.pid, sig);
      std::cerr << "sievelab sweep: "
                << (sig == SIGINT ? "stopping: the running cases write their checkpoints (again: kill them now)"
                                  : "killing the running cases")
                << std::endl;
      signals_handled = signals.count();
      tally.stopped = true;
      for (const std::size_t j : queue) tally.not_started += static_cast<int>(jobs[j].cases.size());
      queue.clear();
    }
    while (signals_handled == 0 && static_cast<int>(running.size()) < o.jobs && !queue.empty()) {
      launch(queue.front());
      queue.pop_front();
    }
    for (std::size_t i = 0; i < running.size();) {
      if (const auto status = poll(running[i].pid)) {
        ended(running[i], *status);
        running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
      } else {
        ++i;
      }
    }
    progress.report();
    if (!running.empty() || !queue.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return tally;
}

}  // namespace sievelab::sweep
