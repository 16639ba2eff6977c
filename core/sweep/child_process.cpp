#include "core/sweep/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <stdexcept>

extern char** environ;

namespace sievelab::sweep {
namespace {

// A child is not an MPI process: the launcher's variables (Open MPI, PMIx, PMI) would make a library in
// it believe it was one of the ranks.
bool launcher_variable(const std::string& entry) {
  for (const char* prefix : {"OMPI_", "PMIX_", "PMI_"})
    if (entry.rfind(prefix, 0) == 0) return true;
  return false;
}

std::vector<std::string> child_environment(const ChildCommand& c) {
  std::vector<std::string> out;
  for (char** e = environ; *e; ++e) {
    const std::string entry(*e);
    if (launcher_variable(entry)) continue;
    bool replaced = false;
    for (const auto& [k, v] : c.env) replaced = replaced || entry.rfind(k + "=", 0) == 0;
    if (!replaced) out.push_back(entry);
  }
  for (const auto& [k, v] : c.env) out.push_back(k + "=" + v);
  return out;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (std::string& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// Only async-signal-safe calls between fork and exec.
void write_all(int fd, const char* s) {
  std::size_t n = std::strlen(s);
  while (n > 0) {
    const ssize_t w = ::write(fd, s, n);
    if (w <= 0) return;
    s += w;
    n -= static_cast<std::size_t>(w);
  }
}

}  // namespace

std::string ExitStatus::str() const {
  if (signal != 0) return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  return "exit code " + std::to_string(code);
}

pid_t spawn(const ChildCommand& c) {
  if (c.argv.empty()) throw std::runtime_error("spawn: no command");
  // Everything the child needs is prepared before fork: after it, only system calls.
  std::vector<std::string> args = c.argv, env = child_environment(c);
  std::vector<char*> argp = pointers(args), envp = pointers(env);
  const char* exec_file = c.exec_path.empty() ? argp[0] : c.exec_path.c_str();
  const int log = ::open(c.log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) throw std::runtime_error("cannot open " + c.log + ": " + std::strerror(errno));
  write_all(log, c.header.c_str());
  const int null_in = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const std::string reason = std::strerror(errno);
    ::close(log);
    if (null_in >= 0) ::close(null_in);
    throw std::runtime_error("cannot start a child process: " + reason);
  }
  if (pid == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGINT);
    if (::getppid() != parent) ::_exit(130);  // the sweep died before prctl took effect
    // the sweep's own handlers and mask are not the child's
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    if (null_in >= 0) ::dup2(null_in, 0);
    ::dup2(log, 1);
    ::dup2(log, 2);
    ::execve(exec_file, argp.data(), envp.data());
    write_all(2, "sievelab sweep: cannot execute ");
    write_all(2, exec_file);
    write_all(2, ": ");
    write_all(2, std::strerror(errno));
    write_all(2, "\n");
    ::_exit(127);
  }
  ::close(log);
  if (null_in >= 0) ::close(null_in);
  return pid;
}

std::optional<ExitStatus> poll(pid_t pid) {
  int status = 0;
  pid_t r;
  do r = ::waitpid(pid, &status, WNOHANG);
  while (r < 0 && errno == EINTR);
  if (r == 0) return std::nullopt;
  if (r < 0) throw std::runtime_error("waitpid(" + std::to_string(pid) + "): " + std::strerror(errno));
  ExitStatus s;
  if (WIFEXITED(status)) s.code = WEXITSTATUS(status);
  else if (WIFSIGNALED(status)) s.signal = WTERMSIG(status);
  return s;
}

std::string self_executable() {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the running executable (/proc/self/exe): " + ec.message());
  return p.string();
}

std::string tail_lines(const std::string& path, int n, std::size_t max_chars) {
  std::ifstream in(path);
  std::deque<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    lines.push_back(line);
    if (static_cast<int>(lines.size()) > n) lines.pop_front();
  }
  std::string out;
  for (const std::string& l : lines) out += (out.empty() ? "" : "\n") + l;
  if (out.size() > max_chars) out = "..." + out.substr(out.size() - max_chars);
  return out;
}

}  // namespace sievelab::sweep
