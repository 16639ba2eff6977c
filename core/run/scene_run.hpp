#pragma once
// Runs a scene into a run directory (run_directory.hpp): insertions at their times, sinks and observers
// every observer interval, snapshots, a progress line with ETA, checkpoints on a wall-clock interval and
// when a stop is requested (Ctrl-C), and resuming from the checkpoint. Restarting continues the run
// exactly: events happen at fixed step counts, and the checkpoint holds the whole state.
#include <atomic>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/scene/scene_spec.hpp"

namespace sievelab {

struct RunOptions {
  std::string out_dir;
  bool resume = false;
  bool progress = true;
  std::string scene_source;  // the scene file, or "built-in:<name>" (recorded in summary.json)
  long stop_after_steps = 0;  // > 0: stop like Ctrl-C once this many steps are done (tests of restarts)
  bool profile = false;       // time each phase (core/step_profile.hpp): summary.json "profile", a table at the end
};

struct RunOutcome {
  bool completed = false;
  nlohmann::json summary;  // when completed
  std::string error;       // a batched scene that failed and was taken out of its batch (also its error.json)
  long steps = 0;
  double time = 0;
};

// Set from a signal handler: the run writes a checkpoint at the next observer sample and returns.
std::atomic<bool>& stop_requested();

RunOutcome run_scene(const SceneSpec& scene, const RunOptions& options);

// Runs several scenes batched in one world (core/run/batch_world.hpp says what they must share), each
// into its own run directory, as each would run alone. A batch checkpoints like a scene alone (Ctrl-C, the
// first scene's checkpoint interval) into its first scene's directory, and resumes (resume set for every
// scene) with the same scenes in the same order and directories. On an error every scene's directory gets
// error.json.
std::vector<RunOutcome> run_batch(const std::vector<const SceneSpec*>& scenes, const std::vector<RunOptions>& options);

}  // namespace sievelab
