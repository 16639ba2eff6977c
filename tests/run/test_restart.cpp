// A run stopped (as by Ctrl-C) and resumed from its checkpoint ends exactly where the uninterrupted run
// ends: the same particles, bit for bit on Serial, the same observer series and the same results.
#include <gtest/gtest.h>

#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "tests/common/backend.hpp"
#include "core/errors.hpp"
#include "core/io/h5md.hpp"
#include "core/run/scene_run.hpp"
#include "tests/run/run_test_util.hpp"

using namespace sievelab;


TEST(Restart, ResumedRunEqualsUninterruptedRun) {
  const SceneSpec scene = test::small_percolation_scene();
  RunOptions a;
  a.out_dir = test::scratch_dir("whole");
  a.progress = false;
  const RunOutcome whole = run_scene(scene, a);
  ASSERT_TRUE(whole.completed);

  RunOptions b = a;
  b.out_dir = test::scratch_dir("parts");
  b.stop_after_steps = whole.steps / 2;  // stops at the first observer sample after half the steps
  const RunOutcome first = run_scene(scene, b);
  ASSERT_FALSE(first.completed);
  EXPECT_GE(first.steps, whole.steps / 2);
  EXPECT_LT(first.steps, whole.steps);
  EXPECT_TRUE(std::filesystem::exists(b.out_dir + "/checkpoint.svl"));
  EXPECT_FALSE(std::filesystem::exists(b.out_dir + "/summary.json"));
  b.stop_after_steps = 0;
  b.resume = true;
  const RunOutcome second = run_scene(scene, b);
  ASSERT_TRUE(second.completed);
  EXPECT_EQ(second.steps, whole.steps);
  EXPECT_FALSE(std::filesystem::exists(b.out_dir + "/checkpoint.svl"));

  // the last snapshot of both
  const std::string last = "/snapshots/snap_" + [&] {
    char s[16];
    std::snprintf(s, sizeof s, "%010ld", whole.steps);
    return std::string(s);
  }() + ".h5";
  const ParticleFrame fa = read_h5md_frame(a.out_dir + last), fb = read_h5md_frame(b.out_dir + last);
  ASSERT_EQ(fa.size(), fb.size());
  ASSERT_GT(fa.size(), 60u);  // the bed and the fines still in it
  EXPECT_EQ(fa.id, fb.id);
  if (test::is_serial()) {
    for (std::size_t i = 0; i < fa.size(); ++i)
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(fa.position[i][c], fb.position[i][c]);
        EXPECT_EQ(fa.velocity[i][c], fb.velocity[i][c]);
        EXPECT_EQ(fa.omega[i][c], fb.omega[i][c]);
      }
  } else {
    // Threads and GPUs sum contact forces in a varying order, and the bed's dynamics amplify that
    // round-off (a fixed bound of 1e-8 m passed in one run on an H200 and failed in the next, at 1.65e-8 m).
    // The yardstick is the spread the backend itself gives: further uninterrupted runs, whose differences
    // start at the first step, as the resumed run's does. A resume that lost state moves the bed far more:
    // a lost contact history, 25-90 times round-off in a vibrated bed (Checkpoint.LostHistoryIsFarAboveRoundOff).
    // The measure is the rms over all coordinates, and the spread the largest of the three pairs of three
    // uninterrupted runs: with the largest coordinate and one pair, two runs that happened to stay close made
    // the yardstick 10 times too small once in six H200 runs (resumed 5.78e-8 m against 5.38e-9 m), while
    // the rms of one pair gave ratios of 0.85-1.04 in five runs there (2026-12-21). The factor 5 leaves room
    // for the chaos to grow more in one run than in another; the floor of 1e-10 m covers runs that agree.
    std::vector<ParticleFrame> whole_runs = {fa};
    for (const char* name : {"whole-again", "whole-third"}) {
      RunOptions c = a;
      c.out_dir = test::scratch_dir(name);
      ASSERT_TRUE(run_scene(scene, c).completed);
      whole_runs.push_back(read_h5md_frame(c.out_dir + last));
      ASSERT_EQ(fa.id, whole_runs.back().id);
    }
    auto rms = [](const ParticleFrame& p, const ParticleFrame& q) {
      double ss = 0;
      for (std::size_t i = 0; i < p.size(); ++i)
        for (int k = 0; k < 3; ++k) ss += (p.position[i][k] - q.position[i][k]) * (p.position[i][k] - q.position[i][k]);
      return std::sqrt(ss / (3.0 * static_cast<double>(p.size())));
    };
    const double spread = std::max({rms(whole_runs[0], whole_runs[1]), rms(whole_runs[0], whole_runs[2]),
                                    rms(whole_runs[1], whole_runs[2])});
    const double resumed = rms(fa, fb);
    std::printf("[ restart ] rms position difference: resumed %.3g m, uninterrupted runs (largest of three pairs) %.3g m\n",
                resumed, spread);
    EXPECT_LE(resumed, std::max(5 * spread, 1e-10)) << "the resumed run differs by more than round-off";
  }
  if (test::is_serial()) {
    EXPECT_EQ(test::read_text(a.out_dir + "/observers.csv"), test::read_text(b.out_dir + "/observers.csv"));
    EXPECT_EQ(test::read_text(a.out_dir + "/removed.csv"), test::read_text(b.out_dir + "/removed.csv"));
    EXPECT_EQ(whole.summary["vp"], second.summary["vp"]);
    EXPECT_EQ(whole.summary["n_passed"], second.summary["n_passed"]);
    EXPECT_EQ(whole.summary["er_cm2_per_s"], second.summary["er_cm2_per_s"]);
  }
  EXPECT_EQ(whole.summary["outputs"]["snapshots"], second.summary["outputs"]["snapshots"]);
}

TEST(Restart, ResumeRefusesAnotherScene) {
  const SceneSpec scene = test::small_percolation_scene();
  RunOptions o;
  o.out_dir = test::scratch_dir("other-scene");
  o.progress = false;
  o.stop_after_steps = 1000;
  ASSERT_FALSE(run_scene(scene, o).completed);
  o.stop_after_steps = 0;
  o.resume = true;
  const SceneSpec changed = test::small_percolation_scene({"walls.floor.vibration.frequency=12.0"});
  EXPECT_THROW(run_scene(changed, o), InputError);
}
