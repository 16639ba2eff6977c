// The run directory: the keys of summary.json scripts rely on, consistent with each other; the files it
// holds; and the rules that protect finished and interrupted runs from being overwritten.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/common/error_message.hpp"
#include "core/errors.hpp"
#include "core/io/h5md.hpp"
#include "core/run/scene_run.hpp"
#include "tests/run/run_test_util.hpp"

using namespace sievelab;
namespace fs = std::filesystem;

TEST(RunDirectory, SummaryKeysAndFiles) {
  const SceneSpec scene = test::small_percolation_scene();
  RunOptions o;
  o.out_dir = test::scratch_dir("summary");
  o.progress = false;
  const RunOutcome r = run_scene(scene, o);
  ASSERT_TRUE(r.completed);
  const auto& j = r.summary;
  for (const char* k : {"scene", "backend", "steps", "simulated_time_s", "wall_time_s", "particle_steps_per_s", "vp",
                        "er_cm2_per_s", "fraction_passed", "n_jammed", "vb", "parameters", "version"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["scene"], "default-vibrated-percolation");
  EXPECT_NEAR(j["simulated_time_s"].get<double>(), 0.3, j["dt_s"].get<double>());
  EXPECT_EQ(j["n_inserted"], 80);
  EXPECT_EQ(j["n_particles"].get<int>() + j["n_removed"].get<int>(), 80);
  // every removed particle is a fine that passed: n_passed ≤ removed, fraction = passed / N0
  EXPECT_EQ(j["n0"], 20);
  EXPECT_DOUBLE_EQ(j["fraction_passed"].get<double>(), j["n_passed"].get<double>() / 20.0);
  // Vb = 2π(A/D) f √(D/g) with A = 0.1 D, f = 10 Hz, D = 11.7 mm (hand value 0.216989)
  EXPECT_NEAR(j["vb"].get<double>(), 0.216989, 1e-6);
  EXPECT_EQ(j["parameters"]["classes"]["bed"]["count"], 60);
  // files
  EXPECT_TRUE(fs::exists(o.out_dir + "/summary.json"));
  EXPECT_TRUE(fs::exists(o.out_dir + "/snapshots.xmf"));
  EXPECT_TRUE(fs::exists(o.out_dir + "/observers.csv"));
  // one line per passed fine (after two comment/header lines), v_p,i > 0
  {
    std::ifstream in(o.out_dir + "/percolation_passes.csv");
    std::string line;
    int rows = 0;
    while (std::getline(in, line))
      if (!line.empty() && line[0] != '#' && line.rfind("tag", 0) != 0) {
        ++rows;
        EXPECT_GT(std::stod(line.substr(line.rfind(',') + 1)), 0.0) << line;
      }
    EXPECT_EQ(rows, j["n_passed"].get<int>());
  }
  const int frames = j["outputs"]["snapshots"];
  EXPECT_EQ(frames, 7);  // t = 0 and every 0.05 s to 0.3 s
  int h5 = 0;
  for (const auto& e : fs::directory_iterator(o.out_dir + "/snapshots")) {
    EXPECT_EQ(e.path().extension(), ".h5") << e.path();  // no temporary left behind
    ++h5;
  }
  EXPECT_EQ(h5, frames);
  const ParticleFrame f0 = read_h5md_frame(o.out_dir + "/snapshots/snap_0000000000.h5");
  EXPECT_EQ(f0.size(), 60u);  // the bed alone at t = 0
  EXPECT_EQ(f0.time, 0.0);
}

TEST(RunDirectory, ProfileAccountsForTheTimeLoop) {
  // --profile charges the time loop to phases; the phases add up to at most the run's wall time (the scene
  // build before the loop is not in them) and to most of it, and every kernel phase a run has is non-zero.
  const SceneSpec scene = test::small_percolation_scene({"scene.duration=0.15", "output.snapshot_interval=0"});
  RunOptions o;
  o.out_dir = test::scratch_dir("profile");
  o.progress = false;
  o.profile = true;
  const RunOutcome r = run_scene(scene, o);
  ASSERT_TRUE(r.completed);
  ASSERT_TRUE(r.summary.contains("profile_s"));
  const auto& p = r.summary["profile_s"];
  double sum = 0;
  for (auto it = p.begin(); it != p.end(); ++it) sum += it.value().get<double>();
  const double wall = r.summary["wall_time_s"];
  EXPECT_LE(sum, wall * 1.001 + 1e-3);
  EXPECT_GE(sum, 0.5 * wall);
  for (const char* k : {"kick_drift", "pair_forces", "wall_forces", "kick", "rebuild_list"})
    EXPECT_GT(p[k].get<double>(), 0.0) << k;
  RunOptions plain = o;
  plain.out_dir = test::scratch_dir("profile-off");
  plain.profile = false;
  EXPECT_FALSE(run_scene(scene, plain).summary.contains("profile_s"));
}

TEST(RunDirectory, RefusesToOverwriteOrResumeWrongly) {
  const SceneSpec scene = test::small_percolation_scene({"scene.duration=0.13"});
  RunOptions o;
  o.out_dir = test::scratch_dir("rules");
  o.progress = false;
  ASSERT_TRUE(run_scene(scene, o).completed);
  EXPECT_THROW(run_scene(scene, o), InputError);  // finished run there
  o.resume = true;
  EXPECT_THROW(run_scene(scene, o), InputError);  // nothing to resume
  RunOptions fresh;
  fresh.out_dir = test::scratch_dir("rules-empty");
  fresh.progress = false;
  fresh.resume = true;
  EXPECT_THROW(run_scene(scene, fresh), InputError);
}

TEST(RunDirectory, ImpossibleInsertionNamesTheScene) {
  // 2000 bed spheres cannot fit the 12 cm region: the error names the file, the line and the key
  const SceneSpec scene = test::small_percolation_scene({"classes.bed.count=2000"});
  RunOptions o;
  o.out_dir = test::scratch_dir("impossible");
  o.progress = false;
  const std::string e = test::error_message([&] { run_scene(scene, o); });
  EXPECT_NE(e.find("default.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("insert.bed.region"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(o.out_dir + "/summary.json"));
}

TEST(RunDirectory, LateInsertionThatCannotFitFailsAtTheStart) {
  // the fines come at 0.12 s; 20000 of them cannot fit their region: reported before the first step
  const SceneSpec scene = test::small_percolation_scene({"classes.fines.count=20000"});
  RunOptions o;
  o.out_dir = test::scratch_dir("impossible-late");
  o.progress = false;
  const std::string e = test::error_message([&] { run_scene(scene, o); });
  EXPECT_NE(e.find("insert.fines.region"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(o.out_dir + "/snapshots.xmf"));  // not one step was run
  // the reason is kept for whoever looks at the directory later (sweeps of many runs)
  std::ifstream in(o.out_dir + "/error.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_NE(j["error"].get<std::string>().find("insert.fines.region"), std::string::npos);
  EXPECT_EQ(j["kind"], "input");
}
