#pragma once
// The machine a benchmark ran on (CPU model from /proc/cpuinfo, logical cores, OMP_NUM_THREADS, load average).
#include <nlohmann/json.hpp>

namespace sievelab::bench {
nlohmann::json machine_info();
}
