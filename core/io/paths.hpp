#pragma once
// One spelling of a path for comparisons across processes: absolute and lexically normal (a batch's
// checkpoint records its scenes' directories this way, and a sweep reading it compares them so).
#include <filesystem>
#include <string>

namespace sievelab {

inline std::string absolute_normal_path(const std::string& path) {
  return std::filesystem::absolute(path).lexically_normal().string();
}

}  // namespace sievelab
