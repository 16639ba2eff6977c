#pragma once
// Shared helpers of the superellipse benchmarks: machine description and atomic file output.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <thread>

#include "bench/common/machine_info.hpp"
#include "core/io/atomic_write.hpp"

namespace sievelab::bench {

inline nlohmann::json machine_json() {
  return {{"cpu", cpu_model()}, {"cores", std::thread::hardware_concurrency()}};
}

inline std::string command_line(int argc, char** argv) {
  std::string s;
  for (int k = 0; k < argc; ++k) s += (k ? " " : "") + std::string(argv[k]);
  return s;
}

// Best of `repeats` passes of f over `items`, in nanoseconds per item; `sink` keeps the results observable.
template <class Items, class F>
double best_ns_per_item(const Items& items, F f, double& sink, int repeats) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    double acc = 0.0;
    for (const auto& item : items) acc += f(item);
    const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
    best = std::min(best, ns / static_cast<double>(items.size()));
    sink += acc;
  }
  return best;
}

}  // namespace sievelab::bench
