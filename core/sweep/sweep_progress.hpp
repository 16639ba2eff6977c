#pragma once
// The sweep's progress line on stderr: cases done of the total, failures, running children, and an ETA
// from the rate of this session (cases that were already done when it started do not count towards the
// rate). Under MPI every rank reports its own share.
#include <chrono>
#include <string>

namespace sievelab::sweep {

class SweepProgress {
 public:
  // total: the cases this process accounts for; already_done, already_failed: those of them that ended
  // before it started.
  SweepProgress(int total, int already_done, int already_failed, std::string label, bool enabled,
                double interval_s = 30.0);

  void started() { ++running_; }
  void finished(bool ok);   // a case ended done (ok) or failed
  void interrupted() { --running_; }
  // Prints when forced, or when `interval_s` passed since the last line.
  void report(bool force = false);
  std::string line() const;
  double elapsed_s() const;

  static std::string duration(double seconds);  // "42 s", "12 min", "3.4 h"

 private:
  int total_, already_done_, already_failed_, done_ = 0, failed_ = 0, running_ = 0;
  std::string label_;
  bool enabled_;
  double interval_s_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_ = start_;
};

}  // namespace sievelab::sweep
