#pragma once
// Shared helpers of the superellipse benchmarks: machine description and atomic file output.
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


}  // namespace sievelab::bench
