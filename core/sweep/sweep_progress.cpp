#include "core/sweep/sweep_progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace sievelab::sweep {

SweepProgress::SweepProgress(int total, int already_done, int already_failed, std::string label, bool enabled,
                             double interval_s)
    : total_(total),
      already_done_(already_done),
      already_failed_(already_failed),
      label_(std::move(label)),
      enabled_(enabled),
      interval_s_(interval_s) {}

void SweepProgress::finished(bool ok) {
  --running_;
  (ok ? done_ : failed_)++;
  report(true);
}

double SweepProgress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string SweepProgress::duration(double s) {
  char buf[32];
  if (s < 90) std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 5400) std::snprintf(buf, sizeof buf, "%.0f min", s / 60);
  else std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  return buf;
}

std::string SweepProgress::line() const {
  const int ended = done_ + failed_;  // in this session: the rate
  const int remaining = total_ - already_done_ - already_failed_ - ended - running_;
  const double elapsed = elapsed_s();
  std::string eta = "ETA --";
  if (remaining + running_ <= 0) eta = "finished";
  else if (ended > 0) eta = "ETA " + duration(elapsed / ended * (remaining + running_));
  char buf[256];
  std::snprintf(buf, sizeof buf, "%d/%d cases done, %d failed, %d running, %d waiting; %s elapsed, %s",
                already_done_ + done_, total_, already_failed_ + failed_, running_, std::max(0, remaining),
                duration(elapsed).c_str(), eta.c_str());
  return "sievelab sweep" + label_ + ": " + buf;
}

void SweepProgress::report(bool force) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && std::chrono::duration<double>(now - last_).count() < interval_s_) return;
  last_ = now;
  std::cerr << line() << std::endl;
}

}  // namespace sievelab::sweep
