#include "core/sweep/sweep_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <stdexcept>

namespace sievelab::sweep {
namespace {

int open_lock(const std::string& path, bool inherit) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | (inherit ? 0 : O_CLOEXEC), 0644);
  if (fd < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  return fd;
}

// Takes the lock, waiting (with a note) when someone holds it.
void take(int fd, int how, const std::string& path, const std::string& waiting, bool quiet) {
  if (::flock(fd, how | LOCK_NB) == 0) return;
  if (errno != EWOULDBLOCK) throw std::runtime_error("cannot lock " + path + ": " + std::strerror(errno));
  if (!quiet) std::cerr << "sievelab sweep: " << waiting << "\n";
  int r;
  do r = ::flock(fd, how);
  while (r != 0 && errno == EINTR);
  if (r != 0) throw std::runtime_error("cannot lock " + path + ": " + std::strerror(errno));
}

}  // namespace

SweepLock::~SweepLock() {
  if (lock_fd_ >= 0) ::close(lock_fd_);
  if (busy_fd_ >= 0) ::close(busy_fd_);
}

void SweepLock::acquire_exclusive(const SweepDir& d, bool quiet) {
  lock_fd_ = open_lock(d.lock(), false);
  take(lock_fd_, LOCK_EX, d.lock(), "another sweep is running in " + d.dir + "; waiting for it to end", quiet);
  const int busy = open_lock(d.busy(), false);
  take(busy, LOCK_EX, d.busy(),
       "processes of an earlier sweep in " + d.dir + " are still running (writing their checkpoints); waiting", quiet);
  ::close(busy);  // releases it: from here on .sweep.lock keeps other sweeps out
}

void SweepLock::share_busy(const SweepDir& d) {
  busy_fd_ = open_lock(d.busy(), true);
  take(busy_fd_, LOCK_SH, d.busy(), "", true);
}

}  // namespace sievelab::sweep
