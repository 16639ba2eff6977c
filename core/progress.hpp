#pragma once
// A progress line for long runs: simulated time, steps per second, ETA and the wall time of this leg so far
// (stderr, about once a second; bench/batch/bench_percolation_batch.sh reads the last).
#include <chrono>
#include <cstdio>

namespace sievelab {

class Progress {
 public:
  // t_start: the simulated time the run (or a resumed leg of it) starts from, so that the ETA is the
  // remaining time at the rate of this leg.
  explicit Progress(double t_end, bool enabled = true, double t_start = 0.0)
      : t_end_(t_end), t_start_(t_start), enabled_(enabled) {}
  void update(double t, long steps) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    if (since < 1.0 && t < t_end_) return;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? steps / elapsed : 0.0;
    const double frac = t_end_ > 0 ? t / t_end_ : 1.0;
    const double done = t - t_start_;  // simulated in this leg
    const double eta = done > 0 ? elapsed * (t_end_ - t) / done : 0.0;
    std::fprintf(stderr, "  t = %.4f / %.4f s  %5.1f %%  %.0f steps/s  ETA %.0f s  elapsed %.1f s\n", t, t_end_,
                 100.0 * frac, rate, eta, elapsed);
    last_ = now;
  }

 private:
  double t_end_, t_start_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_ = start_;
};

}  // namespace sievelab
