#pragma once
// The CPU as `lscpu` names it (model name, sockets, cores per socket, threads per core), for the benchmark
// JSON of the render and porosity benchmarks.
#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

namespace sievelab::bench {

inline nlohmann::json lscpu_summary() {
  nlohmann::json j;
  std::FILE* p = ::popen("lscpu 2>/dev/null", "r");
  if (!p) return j;
  std::array<char, 512> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) {
    std::string line(buf.data());
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string key = line.substr(0, colon), value = line.substr(colon + 1);
    value.erase(0, value.find_first_not_of(" \t"));
    while (!value.empty() && (value.back() == '\n' || value.back() == ' ')) value.pop_back();
    for (const char* k : {"Model name", "CPU(s)", "Thread(s) per core", "Core(s) per socket", "Socket(s)", "Vendor ID"})
      if (key == k) j[key] = value;
  }
  ::pclose(p);
  return j;
}

}  // namespace sievelab::bench
