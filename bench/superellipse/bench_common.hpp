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

#include <vector>

#include "bench/common/machine_info.hpp"
#include "core/io/atomic_write.hpp"
#include "core/superellipse/table_contact_batch.hpp"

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

// All pairs' table contacts in one call of the vector loop (table_contact_batch.hpp), from the bodies (the
// OrientedBody members I and J of each pair) gathered into arrays first, as the DEM does; one shape.
template <class Pair, superellipse::OrientedBody Pair::*I, superellipse::OrientedBody Pair::*J>
struct BatchedTable {
  std::vector<double> in[10], out[5];
  explicit BatchedTable(std::size_t n) {
    for (auto& a : in) a.resize(n);
    for (auto& a : out) a.resize(n);
  }
  void run(const superellipse::FourierTableView& tv, const superellipse::Shape& s, const std::vector<Pair>& pairs) {
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const superellipse::OrientedBody* b[2] = {&(pairs[k].*I), &(pairs[k].*J)};
      for (int side = 0; side < 2; ++side) {
        in[5 * side][k] = b[side]->position.x;
        in[5 * side + 1][k] = b[side]->position.y;
        in[5 * side + 2][k] = b[side]->angle;
        in[5 * side + 3][k] = b[side]->c;
        in[5 * side + 4][k] = b[side]->s;
      }
    }
    superellipse::table_contacts(tv, s, s, static_cast<int>(pairs.size()),
                                 {in[0].data(), in[1].data(), in[2].data(), in[3].data(), in[4].data(), in[5].data(),
                                  in[6].data(), in[7].data(), in[8].data(), in[9].data()},
                                 {out[0].data(), out[1].data(), out[2].data(), out[3].data(), out[4].data()});
  }
  superellipse::ContactGeometry geometry(std::size_t k) const {
    superellipse::ContactGeometry g{};
    g.depth = out[0][k];
    g.normal = {out[1][k], out[2][k]};
    g.point = {out[3][k], out[4][k]};
    return g;
  }
  // Best of `repeats` calls of run(), in ns per pair (the gather included).
  double best_ns_per_contact(const superellipse::FourierTableView& tv, const superellipse::Shape& s,
                             const std::vector<Pair>& pairs, double& sink, int repeats = 5) {
    double best = 1e300;
    for (int r = 0; r < repeats; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      run(tv, s, pairs);
      const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
      best = std::min(best, ns / static_cast<double>(pairs.size()));
      for (double d : out[0]) sink += d;
    }
    return best;
  }
};

}  // namespace sievelab::bench
