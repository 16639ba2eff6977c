#pragma once
// A scratch directory per test and a small percolation scene (the default scene shrunk with overrides).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/common/source_paths.hpp"
#include "core/scene/scene_file.hpp"

namespace sievelab::test {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("sievelab-run-test-" + name);
  std::filesystem::remove_all(dir);
  return dir.string();
}

// 60 bed spheres and 20 fines, 0.3 s: a few seconds of Serial time.
inline SceneSpec small_percolation_scene(std::vector<std::string> extra = {}) {
  std::vector<std::string> o = {"classes.bed.count=60",     "classes.fines.count=20",
                                "scene.duration=0.3",       "insert.fines.time=0.12",
                                "walls.floor.vibration.start=0.15", "output.snapshot_interval=0.05",
                                "insert.bed.region.hi=[0.0585, 0.0585, 0.12]", "percolation.er_delta_t=0.1"};
  o.insert(o.end(), extra.begin(), extra.end());
  return load_scene(std::string(SIEVELAB_SCENARIOS_DIR) + "/default.toml", o);
}

}  // namespace sievelab::test
