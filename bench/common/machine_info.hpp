#pragma once
// The machine a benchmark ran on, for the JSON of every benchmark: CPU model from /proc/cpuinfo, logical
// cores, OMP_NUM_THREADS and the load average at the start.
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

namespace sievelab::bench {

inline std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

inline nlohmann::json machine_info() {
  std::ifstream load("/proc/loadavg");
  std::string load1;
  load >> load1;
  const char* omp = std::getenv("OMP_NUM_THREADS");
  return {{"cpu", cpu_model()},
          {"logical_cores", std::thread::hardware_concurrency()},
          {"OMP_NUM_THREADS", omp ? omp : "unset"},
          {"load_average_1min_at_start", load1}};
}

}  // namespace sievelab::bench
