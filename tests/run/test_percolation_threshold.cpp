// The spontaneous-percolation threshold (chapter 3; ORACLES: d/D = 2/√3 − 1 = 0.1547, the largest sphere
// that passes between three touching ones) in a reduced static bed (scenarios/percolation/
// threshold_static_reduced.toml, 300 bed spheres about 16 D deep, 40 fines, 2.95 s after release): fines of
// d/D = 0.10 and 0.13 percolate, fines of d/D = 0.17 and 0.20 are held (fraction passed below 5 %).
// Below the threshold every triangular throat of the bed is wide enough; the fines that stay are wedged
// between two bed spheres whose gap (0.10–0.12 D, measured in the final snapshots) is narrower than the
// fine, where friction (μs = 0.3) holds them; the thesis notes such jamming in spontaneous percolation.
// The fraction that passes below the threshold depends on the particular random bed (its wedging gaps):
// over beds that differ only in the order particles were sorted (the cell grid of an older build, the
// CUDA backend) it was 0.850–0.925 at 0.10 and 0.725–0.875 at 0.13 for seed 7 (40 fines: one fine is
// 2.5 %, the binomial σ about 0.06). So the bounds are what the threshold means, with that spread as
// margin: most fines pass at 0.10 (> 75 %), a clear majority of two beds' 80 fines at 0.13 (> 60 %, σ of
// the pooled fraction 0.05), and almost none above it (< 5 %: a fine larger than every throat cannot
// pass however the bed is arranged; measured 0–2.5 % on every backend).
// The full-size bed (20 D deep, 500 fines, docs/results.md) traps more: 89 % pass at 0.10 and 61 % at 0.13
// with μs = 0.3 (the fines crowd near its top), 92 % at 0.13 with μs = 0.1; 1.4 % and 0 % at 0.17 and 0.20.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/common/source_paths.hpp"
#include "core/run/scene_run.hpp"
#include "tests/run/run_test_util.hpp"

using namespace sievelab;

namespace {

constexpr double kBedDiameter = 0.0117;

double fraction_passed(double size_ratio, int seed = 7) {
  char set[64];
  std::snprintf(set, sizeof set, "classes.fines.diameter=%.9g", size_ratio * kBedDiameter);
  const SceneSpec scene = load_scene(std::string(SIEVELAB_SCENARIOS_DIR) + "/percolation/threshold_static_reduced.toml",
                                     {set, "scene.seed=" + std::to_string(seed)});
  RunOptions o;
  o.out_dir = test::scratch_dir("threshold-" + std::to_string(size_ratio) + "-" + std::to_string(seed));
  o.progress = false;
  const RunOutcome r = run_scene(scene, o);
  EXPECT_TRUE(r.completed);
  EXPECT_EQ(r.summary["n0"], 40);
  return r.summary["fraction_passed"].get<double>();
}

}  // namespace

TEST(PercolationThreshold, BelowThresholdPercolates) {
  const double f10 = fraction_passed(0.10);
  std::printf("[ threshold ] d/D = 0.10, seed 7: %.3f passed\n", f10);
  EXPECT_GT(f10, 0.75);
}

TEST(PercolationThreshold, NearBelowThresholdMostPercolateInTwoBeds) {
  const double a = fraction_passed(0.13, 7), b = fraction_passed(0.13, 8);
  std::printf("[ threshold ] d/D = 0.13: %.3f (seed 7), %.3f (seed 8) passed\n", a, b);
  EXPECT_GT(0.5 * (a + b), 0.60);
}

TEST(PercolationThreshold, AboveThresholdIsHeld) {
  EXPECT_LT(fraction_passed(0.17), 0.05);
  EXPECT_LT(fraction_passed(0.20), 0.05);
}
