#include "render/run_frames.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/errors.hpp"

namespace sievelab::render {

namespace fs = std::filesystem;

std::vector<std::string> run_snapshots(const std::string& rundir) {
  if (!fs::is_directory(rundir)) throw InputError(rundir + ": not a directory");
  const fs::path dir = fs::path(rundir) / "snapshots";
  std::vector<std::string> out;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("snap_", 0) == 0 && e.path().extension() == ".h5") out.push_back(e.path().string());
    }
  if (out.empty()) throw InputError(rundir + ": no snapshots (snapshots/snap_<step>.h5); was output.snapshots off?");
  // The step is zero-padded to the same width, so names sort by step.
  std::sort(out.begin(), out.end());
  return out;
}

std::string run_snapshot(const std::string& rundir, long index) {
  const std::vector<std::string> all = run_snapshots(rundir);
  const long n = static_cast<long>(all.size());
  const long i = index < 0 ? n + index : index;
  if (i < 0 || i >= n)
    throw InputError("--frame " + std::to_string(index) + ": " + rundir + " holds " + std::to_string(n) +
                     " snapshots (frames 0.." + std::to_string(n - 1) + ", or -1 for the last)");
  return all[static_cast<std::size_t>(i)];
}

nlohmann::json run_parameters(const std::string& rundir) {
  const fs::path summary = fs::path(rundir) / "summary.json";
  if (!fs::exists(summary)) return nullptr;
  std::ifstream in(summary);
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    return j.contains("parameters") ? j["parameters"] : nlohmann::json();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(summary.string() + ": not valid JSON (" + e.what() + ")");
  }
}

}  // namespace sievelab::render
