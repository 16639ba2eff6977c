#include "bench/ml/machine_info.hpp"

#include <fstream>
#include <string>
#include <thread>

#include <cstdlib>

namespace sievelab::bench {
nlohmann::json machine_info() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model = "unknown";
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  std::ifstream load("/proc/loadavg");
  std::string load1;
  load >> load1;
  return {{"cpu", model}, {"logical_cores", std::thread::hardware_concurrency()}, {"OMP_NUM_THREADS", std::getenv("OMP_NUM_THREADS") ? std::getenv("OMP_NUM_THREADS") : "unset"},
          {"load_average_1min_at_start", load1}};
}
}  // namespace sievelab::bench
