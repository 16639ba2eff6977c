#pragma once
// The snapshots of a run directory (snapshots/snap_<step>.h5, docs/scene-format.md) in step order, and
// the resolved scene its summary.json records.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sievelab::render {

// Paths of the snapshots, sorted by step. InputError when `rundir` is not a directory or holds none.
std::vector<std::string> run_snapshots(const std::string& rundir);

// The snapshot at `index` (negative: from the end, -1 the last); InputError naming the range otherwise.
std::string run_snapshot(const std::string& rundir, long index);

// summary.json's "parameters" (the resolved scene), or null when the run has no summary.json (yet).
nlohmann::json run_parameters(const std::string& rundir);

}  // namespace sievelab::render
