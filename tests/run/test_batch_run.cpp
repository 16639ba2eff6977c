// Scenes batched in one run (core/run/batch_world.hpp, `sievelab batch`): each scene's run directory holds
// what a run of the scene alone writes. On Serial bit for bit (the engine keeps scenes apart exactly:
// tests/dem/test_batched_scenes.cpp); elsewhere the same particles and events with round-off in the
// trajectories. Scenes that cannot share a world are refused with the reason.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "core/io/h5md.hpp"
#include "core/run/scene_run.hpp"
#include "tests/common/backend.hpp"
#include "tests/run/run_test_util.hpp"

using namespace sievelab;

namespace {

RunOptions quiet(const std::string& name) {
  RunOptions o;
  o.out_dir = test::scratch_dir(name);
  o.progress = false;
  return o;
}

// A batch's scene that finished beside one taken out ran as alone: the same particles and steps, and on
// Serial the same numbers and observer series.
void expect_as_alone(const RunOutcome& in_batch, const std::string& batch_dir, const RunOutcome& alone,
                     const std::string& alone_dir) {
  ASSERT_TRUE(in_batch.completed);
  EXPECT_FALSE(std::filesystem::exists(batch_dir + "/error.json"));
  EXPECT_EQ(in_batch.summary["n_inserted"], alone.summary["n_inserted"]);
  EXPECT_EQ(in_batch.summary["steps"], alone.summary["steps"]);
  if (!test::is_serial()) return;  // beyond here: equality of floating-point results
  for (const char* key : {"vp", "fraction_passed", "n_removed", "kinetic_energy_J"})
    EXPECT_EQ(in_batch.summary[key], alone.summary[key]) << key;
  EXPECT_EQ(test::read_text(batch_dir + "/observers.csv"), test::read_text(alone_dir + "/observers.csv"));
}

}  // namespace

TEST(BatchRun, EachSceneOfABatchWritesWhatItWritesAlone) {
  // A: the small percolation scene; B and C: other seeds and other floor vibrations, in the same world
  const SceneSpec a = test::small_percolation_scene({"walls.floor.vibration.amplitude=0.002"});
  const SceneSpec b = test::small_percolation_scene({"scene.seed=11", "walls.floor.vibration.frequency=25"});
  const SceneSpec c = test::small_percolation_scene({"scene.seed=12", "walls.floor.vibration.amplitude=0.004"});
  const RunOptions alone_opt = quiet("batch-alone");
  const RunOutcome alone = run_scene(a, alone_opt);
  ASSERT_TRUE(alone.completed);

  const std::vector<RunOptions> opts = {quiet("batch-b"), quiet("batch-a"), quiet("batch-c")};
  const auto out = run_batch({&b, &a, &c}, opts);
  ASSERT_EQ(out.size(), 3u);
  for (const auto& o : out) ASSERT_TRUE(o.completed);
  const nlohmann::json& sa = alone.summary;
  const nlohmann::json& sb = out[1].summary;  // A in the batch
  EXPECT_EQ(sb["batch"]["scenes"], 3);
  EXPECT_EQ(sb["n_inserted"], sa["n_inserted"]);
  EXPECT_EQ(sb["n0"], sa["n0"]);
  EXPECT_EQ(sb["steps"], sa["steps"]);
  EXPECT_GT(sa["n_removed"].get<int>(), 0);  // fines passed and were removed: sinks and tags took part
  // the batch's other scenes are not A
  EXPECT_NE(out[0].summary["kinetic_energy_J"], sa["kinetic_energy_J"]);
  if (!test::is_serial()) return;  // beyond here: equality of floating-point results
  for (const char* key : {"vp", "fraction_passed", "n_removed", "n_passed", "n_jammed", "er_cm2_per_s", "kinetic_energy_J"})
    EXPECT_EQ(sb[key], sa[key]) << key;
  for (const char* file : {"/observers.csv", "/removed.csv", "/percolation_passes.csv", "/percolation_dispersion.csv",
                           "/snapshots.xmf"})
    EXPECT_EQ(test::read_text(opts[1].out_dir + file), test::read_text(alone_opt.out_dir + file)) << file;
  char last[64];
  std::snprintf(last, sizeof last, "/snapshots/snap_%010ld.h5", alone.steps);
  const ParticleFrame fa = read_h5md_frame(alone_opt.out_dir + last), fb = read_h5md_frame(opts[1].out_dir + last);
  ASSERT_EQ(fa.size(), fb.size());
  EXPECT_EQ(fa.id, fb.id);
  EXPECT_EQ(fa.position, fb.position);
  EXPECT_EQ(fa.velocity, fb.velocity);
  EXPECT_EQ(fa.scene_id, fb.scene_id);
}

// A scene that fails in a batch (here its spheres are so soft, E = 1 kPa, that they sink 20 % of a diameter
// into the floor as they land) writes its error.json and nothing else of a finished run; the batch runs on,
// and its other scene writes what it writes alone.
TEST(BatchRun, AFailedSceneIsReportedAndTheOthersFinish) {
  const SceneSpec a = test::small_percolation_scene();
  const SceneSpec soft = test::small_percolation_scene({"scene.seed=2", "materials.glass.youngs_modulus=1e3"});
  const RunOptions alone_opt = quiet("failed-alone");
  const RunOutcome alone = run_scene(a, alone_opt);
  const std::vector<RunOptions> opts = {quiet("failed-soft"), quiet("failed-a")};
  const auto out = run_batch({&soft, &a}, opts);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_FALSE(out[0].completed);
  EXPECT_NE(out[0].error.find("overlap of"), std::string::npos) << out[0].error;
  const std::string err = test::read_text(opts[0].out_dir + "/error.json");
  EXPECT_NE(err.find("taken out of its batch of 2 scenes"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(opts[0].out_dir + "/summary.json"));
  expect_as_alone(out[1], opts[1].out_dir, alone, alone_opt.out_dir);
}

// A scene of a batch that cannot be set up (its fines cannot fit their insertion region) is taken out
// before the start with the reason, instead of stopping its batch in the world's first insertion (a sweep
// batches cases on a GPU by default, so one bad case would fail all its batch-mates); the others run as
// alone. A batch none of whose scenes can be set up fails with the first scene's error.
TEST(BatchRun, ASceneThatCannotBeSetUpIsTakenOutBeforeTheStart) {
  const SceneSpec a = test::small_percolation_scene();
  const SceneSpec crowded = test::small_percolation_scene({"scene.seed=3", "classes.fines.count=5000"});
  const RunOptions alone_opt = quiet("crowded-alone");
  const RunOutcome alone = run_scene(a, alone_opt);
  EXPECT_THROW(run_scene(crowded, quiet("crowded-only")), InputError);  // alone: the run fails

  const std::vector<RunOptions> opts = {quiet("crowded-c"), quiet("crowded-a")};
  const auto out = run_batch({&crowded, &a}, opts);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_FALSE(out[0].completed);
  EXPECT_NE(out[0].error.find("taken out of its batch of 2 scenes before the start"), std::string::npos) << out[0].error;
  EXPECT_NE(out[0].error.find("found no free place"), std::string::npos) << out[0].error;
  const std::string err = test::read_text(opts[0].out_dir + "/error.json");
  EXPECT_NE(err.find("\"input\""), std::string::npos) << err;  // a scene's error, not the simulation's
  EXPECT_FALSE(std::filesystem::exists(opts[0].out_dir + "/summary.json"));
  EXPECT_FALSE(std::filesystem::exists(opts[0].out_dir + "/snapshots.xmf"));
  expect_as_alone(out[1], opts[1].out_dir, alone, alone_opt.out_dir);
  const SceneSpec crowded2 = test::small_percolation_scene({"scene.seed=4", "classes.fines.count=5000"});
  try {
    run_batch({&crowded, &crowded2}, {quiet("crowded-both-1"), quiet("crowded-both-2")});
    ADD_FAILURE() << "a batch of two scenes that cannot be set up ran";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene 0 of the batch: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("found no free place"), std::string::npos) << e.what();
  }
}

// A later insertion that fits an empty region but not the bed already in it (here 400 fines d = 4 mm into the
// lowest 2 cm of the box, where the 60 bed spheres lie) cannot be foreseen before the start. Alone, the
// run stops with the reason; in a batch, the scene is taken out when its time comes, with the reason
// (kind "input"), and the others run on as alone.
TEST(BatchRun, ALaterInsertionThatCannotBePlacedTakesOnlyItsSceneOut) {
  const SceneSpec a = test::small_percolation_scene();
  const SceneSpec full = test::small_percolation_scene(
      {"scene.seed=5", "classes.fines.count=400", "classes.fines.diameter=0.004", "insert.fines.time=0.2",
       "insert.fines.region={ shape = \"box\", lo = [0.0, 0.0, 0.0], hi = [0.0585, 0.0585, 0.02] }"});
  try {
    run_scene(full, quiet("full-only"));
    ADD_FAILURE() << "400 fines were placed among the bed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("make the region taller or insert fewer particles"), std::string::npos) << e.what();
  }
  const RunOptions alone_opt = quiet("full-alone");
  const RunOutcome alone = run_scene(a, alone_opt);
  const std::vector<RunOptions> opts = {quiet("full-a"), quiet("full-f")};
  const auto out = run_batch({&a, &full}, opts);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_FALSE(out[1].completed);
  EXPECT_NE(out[1].error.find("taken out of its batch of 2 scenes: at t = 0.2"), std::string::npos) << out[1].error;
  EXPECT_NE(out[1].error.find("make the region taller or insert fewer particles"), std::string::npos) << out[1].error;
  const std::string err = test::read_text(opts[1].out_dir + "/error.json");
  EXPECT_NE(err.find("\"input\""), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(opts[1].out_dir + "/summary.json"));
  expect_as_alone(out[0], opts[0].out_dir, alone, alone_opt.out_dir);
  // the only scene left fails: the batch stops with the scene's own error, as the scene alone does
  const SceneSpec full2 = test::small_percolation_scene(
      {"scene.seed=6", "classes.fines.count=400", "classes.fines.diameter=0.004", "insert.fines.time=0.2",
       "insert.fines.region={ shape = \"box\", lo = [0.0, 0.0, 0.0], hi = [0.0585, 0.0585, 0.02] }"});
  try {
    run_batch({&full, &full2}, {quiet("full-both-1"), quiet("full-both-2")});
    ADD_FAILURE() << "a batch whose scenes both cannot place their fines finished";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("of the batch: at t = 0.2"), std::string::npos) << e.what();
  }
}

// A batch stopped (as by Ctrl-C) leaves one checkpoint, in its first scene's directory, with every scene in
// it; resumed, each scene ends as in the uninterrupted batch: bit for bit on Serial, the same events
// elsewhere. The batch holds a scene that failed before the stop: it stays failed and the others finish.
TEST(BatchRun, AStoppedBatchResumesWhereItStopped) {
  const SceneSpec soft = test::small_percolation_scene({"scene.seed=2", "materials.glass.youngs_modulus=1e3"});
  const SceneSpec a = test::small_percolation_scene({"walls.floor.vibration.amplitude=0.002"});
  const SceneSpec b = test::small_percolation_scene({"scene.seed=11", "walls.floor.vibration.frequency=25"});
  const std::vector<RunOptions> whole_opt = {quiet("resume-whole-soft"), quiet("resume-whole-a"), quiet("resume-whole-b")};
  const auto whole = run_batch({&soft, &a, &b}, whole_opt);
  ASSERT_TRUE(whole[1].completed && whole[2].completed);
  ASSERT_FALSE(whole[0].completed);

  std::vector<RunOptions> opt = {quiet("resume-parts-soft"), quiet("resume-parts-a"), quiet("resume-parts-b")};
  for (auto& o : opt) o.stop_after_steps = whole[1].steps / 2;
  const auto first = run_batch({&soft, &a, &b}, opt);
  for (const auto& o : first) ASSERT_FALSE(o.completed);
  EXPECT_GT(first[1].steps, 0);
  EXPECT_TRUE(std::filesystem::exists(opt[0].out_dir + "/checkpoint.svl"));
  EXPECT_TRUE(std::filesystem::exists(opt[0].out_dir + "/batch_checkpoint.json"));
  EXPECT_FALSE(std::filesystem::exists(opt[1].out_dir + "/checkpoint.svl"));
  EXPECT_TRUE(std::filesystem::exists(opt[0].out_dir + "/error.json"));  // the soft scene failed before the stop
  // a new start over the stopped batch is refused, as over a stopped run
  EXPECT_THROW(run_batch({&soft, &a, &b}, opt), InputError);
  // the batch resumes only as it was: the same scenes in the same order
  for (auto& o : opt) o.resume = true, o.stop_after_steps = 0;
  EXPECT_THROW(run_batch({&soft, &b, &a}, {opt[0], opt[2], opt[1]}), InputError);
  EXPECT_THROW(run_batch({&soft, &a}, {opt[0], opt[1]}), InputError);

  const auto second = run_batch({&soft, &a, &b}, opt);
  EXPECT_FALSE(second[0].completed);
  EXPECT_NE(second[0].error.find("taken out of its batch"), std::string::npos) << second[0].error;
  EXPECT_FALSE(std::filesystem::exists(opt[0].out_dir + "/summary.json"));
  const std::string err = test::read_text(opt[0].out_dir + "/error.json");  // kept through the resume
  EXPECT_NE(err.find("taken out of its batch of 3 scenes"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(opt[0].out_dir + "/checkpoint.svl"));
  EXPECT_FALSE(std::filesystem::exists(opt[0].out_dir + "/batch_checkpoint.json"));
  for (int k : {1, 2}) {
    ASSERT_TRUE(second[k].completed) << k;
    EXPECT_EQ(second[k].summary["steps"], whole[k].summary["steps"]);
    EXPECT_EQ(second[k].summary["n_inserted"], whole[k].summary["n_inserted"]);
    if (!test::is_serial()) continue;  // beyond here: equality of floating-point results
    for (const char* key : {"vp", "fraction_passed", "n_removed", "n_passed", "er_cm2_per_s", "kinetic_energy_J"})
      EXPECT_EQ(second[k].summary[key], whole[k].summary[key]) << key << " of scene " << k;
    for (const char* file : {"/observers.csv", "/removed.csv", "/percolation_passes.csv", "/snapshots.xmf"})
      EXPECT_EQ(test::read_text(opt[k].out_dir + file), test::read_text(whole_opt[k].out_dir + file)) << file;
  }
}

TEST(BatchRun, ScenesThatCannotShareAWorldAreRefused) {
  const SceneSpec a = test::small_percolation_scene();
  const SceneSpec wider = test::small_percolation_scene({"domain.hi=[0.07, 0.0585, 0.30]"});
  const SceneSpec longer = test::small_percolation_scene({"scene.duration=0.4"});
  try {
    run_batch({&a, &wider}, {quiet("refuse-a"), quiet("refuse-b")});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("domain differs"), std::string::npos) << e.what();
  }
  try {
    run_batch({&a, &longer}, {quiet("refuse-c"), quiet("refuse-d")});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("duration differs"), std::string::npos) << e.what();
  }
  const RunOptions same = quiet("refuse-same");
  EXPECT_THROW(run_batch({&a, &a}, {same, same}), InputError);  // one run directory for two scenes
  EXPECT_FALSE(std::filesystem::exists(same.out_dir + "/summary.json"));
}
