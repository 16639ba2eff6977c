#pragma once
// Child processes of a sweep (POSIX, Linux): started with their output in a log file, in their own process
// group (so that a Ctrl-C on the terminal reaches only the sweep, which passes exactly one SIGINT on; a
// second one would end `sievelab run` before its checkpoint), and sent SIGINT by the kernel when the sweep
// dies, even by kill -9 (PR_SET_PDEATHSIG), so that no orphan keeps running a case that a rerun redoes.
#include <sys/types.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sievelab::sweep {

struct ChildCommand {
  std::vector<std::string> argv;  // argv[0] is the executable's path
  std::string log;                // stdout and stderr are appended here; stdin is /dev/null
  std::string header;             // written to the log before the child starts
  std::vector<std::pair<std::string, std::string>> env;  // set (or replaced) in the child's environment
  std::string exec_path;          // the file to execute, when not argv[0] (/proc/self/exe: this very binary)
};

struct ExitStatus {
  int code = 0;    // exit code, when it exited
  int signal = 0;  // the signal that ended it, otherwise
  bool ok() const { return code == 0 && signal == 0; }
  std::string str() const;  // "exit code 1", "killed by signal 9 (Killed)"
};

// Starts the child; throws std::runtime_error when it cannot (the log cannot be opened, fork fails).
// A child that cannot exec says why in its log and exits with 127.
pid_t spawn(const ChildCommand& c);

// The child's status once it has ended (reaped), or nothing while it runs.
std::optional<ExitStatus> poll(pid_t pid);

// The path of the running executable (/proc/self/exe).
std::string self_executable();

// The last `n` lines of a text file (at most `max_chars` characters); empty when it cannot be read.
std::string tail_lines(const std::string& path, int n, std::size_t max_chars = 4000);

}  // namespace sievelab::sweep
