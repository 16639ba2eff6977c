// Pair forces in blocks of rows (kokkos_kernels/pair_blocks.hpp, SimOptions::pair_blocks), the OpenMP path
// without per-thread force copies:
//  - its safety condition, checked by brute force on a real list and on the lists of later rebuilds: no two
//    blocks of one color write a common row (the rows of a block's pairs, both partners), so threads running
//    one color never write the same row;
//  - the same for the regions of a thread each (plan_pair_regions), launch by launch, and their balance;
//  - the forces and torques (friction and rolling on) equal those of the scatter-view path within round-off
//    (the same terms, summed in another order), after one evaluation and after 200 steps (on Serial this is
//    what shows that every row is run exactly once: a left-out block differs by whole contact forces).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "tests/dem/helpers.hpp"

using namespace sievelab;
using namespace sievelab::test;

namespace {
// Pair blocks and regions are a host backend's way of summing pair forces without per-thread copies of
// the force arrays (Simulation::use_pair_blocks); a GPU sums with atomics and never plans them, so the
// tests of the simulation's own plan and of its forces through blocks have nothing to test there. (The
// planning functions themselves are host code and are tested on every backend.)
constexpr bool kHostBackend = Kokkos::SpaceAccessibility<Kokkos::HostSpace, MemSpace>::accessible;
constexpr const char* kHostOnly = "GPU backends sum pair forces with atomics: no blocks are planned";

// 3000 random spheres of radii 0.25-1 mm (1:4) in a box periodic in x and y, overlapping where they fall.
SystemSpec random_bed() {
  Props p;
  const double rmax = 1e-3, rmin = rmax / 4, side = 0.03;
  SystemSpec s;
  s.set_box({0, 0, 0}, {side, side, side}, {true, true, false});
  s.materials.add({"m", p.density, p.E, p.poisson});
  s.materials.set_default({DampingLaw::Tsuji, 0.3, 0.3, 0.05});
  s.gravity = {0, 0, -9.81};
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> pos(0, side), rad(rmin, rmax), vel(-0.2, 0.2);
  for (int i = 0; i < 3000; ++i) {
    ParticleSpec q;
    q.radius = rad(rng);
    q.x = {pos(rng), pos(rng), pos(rng)};
    q.v = {vel(rng), vel(rng), vel(rng)};
    q.w = {vel(rng) * 100, vel(rng) * 100, vel(rng) * 100};
    s.add_particle(q);
  }
  return s;
}

SimOptions options(int pair_blocks, int split = 0, int regions = 0) {
  SimOptions o = test_options();
  o.pair_blocks = pair_blocks;
  o.pair_block_split = split;
  o.pair_regions = regions;
  o.max_overlap_ratio = 1e9;  // random placement overlaps
  o.dt = 1e-7;
  return o;
}

// Brute force over the list: a row i runs in launch launch[i] (a color, or a regions' launch) as part of
// runner[i] (a block, a region); it writes its own row and its pairs' partners. No row may be written by two
// runners of one launch (those run on different threads at once).
void expect_no_common_writes(const HostListRows& list, const std::vector<int>& launch, const std::vector<int>& runner,
                             int launches) {
  const int n = static_cast<int>(launch.size());
  // owner[launch][row]: the runner of that launch that writes the row (-1: none yet)
  std::vector<std::vector<int>> owner(launches, std::vector<int>(n, -1));
  long pairs = 0, conflicts = 0;
  for (int i = 0; i < n; ++i) {
    auto claim = [&](int row) {
      int& o = owner[launch[i]][row];
      if (o >= 0 && o != runner[i]) ++conflicts;
      o = runner[i];
    };
    claim(i);
    for (int e = list.start[i]; e < list.start[i + 1]; ++e) {
      claim(list.partner[e]);
      ++pairs;
    }
  }
  EXPECT_GT(pairs, n / 2);  // a real list, not an empty one
  EXPECT_EQ(conflicts, 0);
}

// Counts the rows that two blocks of one color write (their own rows and their pairs' partners), by brute force
// over the current list and a plan: the simulation's own, or the cut of its list for a given k (k + 1 colors).
void expect_disjoint_blocks(const Simulation& sim, PairBlocks plan) {
  const int block = plan.block, colors = plan.colors;
  ASSERT_GT(block, 0) << "the list should allow blocks";
  const int n = sim.size(), blocks = (n + block - 1) / block;
  ASSERT_GE(blocks, 2 * colors) << "at least two blocks of each color, or the check below is empty";
  const HostListRows list = host_rows(sim.neighbors(), n);
  std::vector<int> launch(n), runner(n);  // a row runs in launch `color`, in block b
  for (int i = 0; i < n; ++i) runner[i] = i / block, launch[i] = runner[i] % colors;
  expect_no_common_writes(list, launch, runner, colors);
}

void expect_disjoint_blocks(const Simulation& sim) {
  PairBlocks plan;
  plan.block = sim.pair_block_rows();
  plan.colors = sim.pair_block_colors();
  expect_disjoint_blocks(sim, plan);
}

}  // namespace

TEST(PairBlocks, BlocksOfOneColorWriteDisjointRows) {
  if (!kHostBackend) GTEST_SKIP() << kHostOnly;
  Simulation sim(random_bed(), options(1));
  sim.evaluate_forces();
  expect_disjoint_blocks(sim);
  // and for the lists of later rebuilds (each plans its own blocks)
  sim.step(200);
  EXPECT_GT(sim.rebuilds(), 1);
  expect_disjoint_blocks(sim);
  // and the finer cuts of more colors (blocks of span/k rows, k + 1 colors), on the same list
  const int span = max_pair_span(sim.neighbors(), sim.size());
  for (int k = 2; k <= 4; ++k) expect_disjoint_blocks(sim, split_pair_blocks(span, sim.size(), k));
}

// The plan takes the fewest colors that give every color enough blocks.
TEST(PairBlocks, PlanTakesTheFewestColorsThatKeepThreadsBusy) {
  const PairBlocks two = plan_pair_blocks(999, 10000, 4);  // 10 blocks: 5 a color
  EXPECT_EQ(two.colors, 2);
  EXPECT_EQ(two.block, 1000);
  const PairBlocks five = plan_pair_blocks(999, 10000, 8);  // k = 4: blocks of 250, 40 blocks, 8 a color
  EXPECT_EQ(five.colors, 5);
  EXPECT_EQ(five.block, 250);
  EXPECT_EQ(five.blocks_of_color(4), 8);
  EXPECT_EQ(plan_pair_blocks(999, 10000, 100).blocks, 0);  // no k up to 8 gives 100 a color
  // no k up to 4 gives 100 a color: the fallback takes k = 4 where it gives at least that many a color
  const PairBlocks fallback = plan_pair_blocks(999, 10000, 100, 4, 8);
  EXPECT_EQ(fallback.colors, 5);
  EXPECT_EQ(fallback.block, 250);
  EXPECT_EQ(plan_pair_blocks(999, 10000, 100, 4, 9).blocks, 0);  // k = 4 gives 8 a color, not 9
  for (int k = 1; k <= 8; ++k) EXPECT_GT(k * split_pair_blocks(997, 5000, k).block, 997);
}

namespace {
// (`split`: the blocks' cut, SimOptions::pair_block_split; 0: the plan's. `regions`: SimOptions::pair_regions,
// 0: colors of blocks only)
void expect_forces_equal_the_scatter_path(int split, int regions = 0) {
  if (!kHostBackend) GTEST_SKIP() << kHostOnly;
  const SystemSpec bed = random_bed();
  Simulation a(bed, options(0)), b(bed, options(1, split, regions));
  a.evaluate_forces();
  b.evaluate_forces();
  EXPECT_EQ(a.pair_block_rows(), 0);
  ASSERT_GT(b.pair_block_rows(), 0);
  EXPECT_EQ(b.pair_block_plan().regions, regions);
  if (split > 0) {
    EXPECT_EQ(b.pair_block_colors(), split + 1);
  }
  HostSnapshot ha = a.snapshot(), hb = b.snapshot();
  ASSERT_EQ(ha.size(), hb.size());
  ASSERT_GT(largest(ha.force), 0.0);
  // The same terms summed in another order: FP64, a few ulp of the largest force. With FP32 pair arithmetic
  // (mixed) each row's own sum runs in FP32, and on OpenMP the two runs may order a cell's rows, and so a
  // row's partners, differently (the cell sort fills a cell in the threads' order): up to ~20 terms of FP32
  // round-off, 1e-6 (measured: 5e-8 on OpenMP-2, 2026-12-20). A row left out or counted twice would differ by
  // a whole contact force, 1e-3 or more of the largest in this randomly overlapping bed.
  const bool mixed = test_options().precision == Precision::Mixed;
  const double first = mixed ? 1e-6 : 1e-12;
  EXPECT_LT(relative_difference(ha.force, hb.force), first);
  EXPECT_LT(relative_difference(ha.torque, hb.torque), first);
  // 200 steps (rebuilds included): the trajectories stay within round-off growth of each other. The stiff bed
  // amplifies round-off; measured 2026-12-20 (largest over Serial and OpenMP-2 runs): FP64 x 2e-14, v 1e-11,
  // force 1.6e-9 of the largest; mixed x 7e-9, v 8e-7, force 4.5e-6. Bounds 20-60 times those.
  a.step(200);
  b.step(200);
  EXPECT_GT(b.rebuilds(), 1);
  ha = a.snapshot();
  hb = b.snapshot();
  EXPECT_LT(relative_difference(ha.x, hb.x), mixed ? 1e-7 : 1e-12);
  EXPECT_LT(relative_difference(ha.v, hb.v), mixed ? 1e-5 : 1e-9);
  EXPECT_LT(relative_difference(ha.force, hb.force), mixed ? 1e-4 : 1e-7);
}
}  // namespace

TEST(PairBlocks, ForcesEqualTheScatterPathWithinRoundOff) { expect_forces_equal_the_scatter_path(0); }
// four colors (k = 3): every row still run exactly once
TEST(PairBlocks, FinerCutForcesEqualTheScatterPathWithinRoundOff) { expect_forces_equal_the_scatter_path(3); }

// Regions (plan_pair_regions): one contiguous region of rows a thread, heads in one launch, tails in the next.
namespace {
// Brute force over the list, as for the colors: in each launch no two regions write a common row, and every
// row is run exactly once (in a head or a tail). Returns the work of each head and tail (pair_blocks.hpp's
// weights) for the balance check.
std::vector<long> expect_disjoint_regions(const Simulation& sim, const PairBlocks& plan) {
  const int n = sim.size(), regions = plan.regions;
  EXPECT_GT(regions, 0) << "the list should allow regions";
  if (regions == 0) return {};
  EXPECT_EQ(plan.bounds(0), 0);
  EXPECT_EQ(plan.bounds(2 * regions), n);
  const HostListRows list = host_rows(sim.neighbors(), n);
  std::vector<int> runs(n, 0), launch(n, 0), runner(n, 0);
  std::vector<long> work(2 * regions, 0);
  for (int part = 0; part < 2 * regions; ++part) {  // part 2 t + phase: region t's head or tail
    EXPECT_LE(plan.bounds(part), plan.bounds(part + 1));
    for (int i = plan.bounds(part); i < plan.bounds(part + 1); ++i) {
      ++runs[i];
      launch[i] = part % 2;
      runner[i] = part / 2;
      work[part] += kPairRowWeight + kPairEntryWeight * (list.start[i + 1] - list.start[i]);
    }
  }
  EXPECT_EQ(std::count(runs.begin(), runs.end(), 1), n) << "rows run other than once";
  expect_no_common_writes(list, launch, runner, 2);
  return work;
}
}  // namespace

TEST(PairRegions, RegionsWriteDisjointRowsAndShareTheWork) {
  if (!kHostBackend) GTEST_SKIP() << kHostOnly;
  Simulation sim(random_bed(), options(1, 0, 2));
  sim.evaluate_forces();
  ASSERT_EQ(sim.pair_block_plan().regions, 2);  // the simulation's own plan
  expect_disjoint_regions(sim, sim.pair_block_plan());
  sim.step(200);  // and the plans of later lists
  EXPECT_GT(sim.rebuilds(), 1);
  expect_disjoint_regions(sim, sim.pair_block_plan());
  const int span = max_pair_span(sim.neighbors(), sim.size());
  ASSERT_GT(span, 0);
  for (int regions : {2, 3}) {
    const PairBlocks plan = plan_pair_regions(sim.neighbors(), sim.size(), span, regions);
    const std::vector<long> work = expect_disjoint_regions(sim, plan);
    if (work.empty()) continue;
    // Equal work in each launch, up to the rows where the cuts fall: a region's end is placed to within one
    // row, a tail's start likewise (one row: at most 1 + 4·(widest row) units).
    const HostListRows list = host_rows(sim.neighbors(), sim.size());
    int widest = 0;
    for (int i = 0; i < sim.size(); ++i) widest = std::max(widest, list.start[i + 1] - list.start[i]);
    const long row = kPairRowWeight + kPairEntryWeight * widest;
    for (int launch = 0; launch < 2; ++launch) {
      long lo = work[launch], hi = work[launch];
      for (int t = 0; t < regions; ++t) lo = std::min(lo, work[2 * t + launch]), hi = std::max(hi, work[2 * t + launch]);
      EXPECT_LE(hi - lo, 2 * row) << regions << " regions, launch " << launch;
    }
  }
  // too few rows for the regions (each at least twice the span): no plan
  EXPECT_EQ(plan_pair_regions(sim.neighbors(), sim.size(), span, sim.size() / (2 * span) + 1).regions, 0);
}

// The forces through regions equal the scatter path's within round-off (on Serial the two regions run one
// after the other, which shows every row is run exactly once).
TEST(PairRegions, ForcesEqualTheScatterPathWithinRoundOff) { expect_forces_equal_the_scatter_path(0, 2); }
