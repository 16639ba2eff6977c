// The two pair kernels of the host backends give the same forces: the row kernel (pair_forces.hpp, one
// contact after the other, what GPUs run) and the chunked kernel (pair_forces_chunked.hpp, the force law in
// vector lanes over chunks of 64 contacts, the host's default; SimOptions::pair_chunks).
// On Serial they must agree bit for bit: the same arithmetic per contact (one function, pair_contact), and
// every sum in the same order. Any slip shows: a contact dropped at a chunk's edge, a row's sum added twice or
// to the wrong row, a lane taking the wrong side of a select, or a history not stored. The bed below has
// rows of more than 64 contacts (a large sphere among small ones), both damping laws, friction with sticking
// and sliding contacts, a frictionless material pair (ξs,max = 0) and rolling resistance.
// On OpenMP the threads split the rows differently between the kernels (work items of 64 rows against single
// rows), so their per-thread force copies sum in another order: round-off. Without rolling resistance it stays
// round-off: after 200 steps the kernels still agree to 2e-15 of the largest value (measured at 2-16 threads),
// so the bounds are 1e-12 throughout. With rolling resistance it does not: Eq. 3.5's torque -μr r Fn ω̂ flips
// with the sign of ω, and a spin that chatters about zero lands on either side of it depending on the last bits,
// so the two runs can end a rolling impulse (μr r Fn dt / I) apart. That shows in w first, then in v and x
// through the tangential forces. Largest relative differences measured in 48 runs at 2, 4, 8 and 16 threads
// (2026-12-21, a 2-core machine): w 2.0e-6, v 5.8e-11, x 3.9e-13, forces 4.5e-10. The rolling bounds
// below are 15-25 times these. A bug the bounds must catch shows anyway: a contact or row summed wrongly in
// the step-0 forces (1e-12), a history not stored in the test without rolling (1e-12 after 200 steps).
// GPUs run the row kernel only, and the option is ignored there: nothing to compare.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "tests/dem/helpers.hpp"

using namespace sievelab;
using namespace sievelab::test;

namespace {

constexpr bool kHost = Kokkos::SpaceAccessibility<Kokkos::HostSpace, MemSpace>::accessible;
constexpr bool kOneThread = std::is_same<ExecSpace, Kokkos::Serial>::value;

// 3000 random spheres of radii 0.25-1 mm, and (`big`) three of 4.5 mm, in a box periodic in x and y, overlapping where
// they fall; three materials: "a" and "b" (Tsuji damping, friction, rolling), "c" (Brilliantov damping with a,
// frictionless with b).
// one_material: every sphere of "a" (the kernel's path for a table of equal coefficients). rolling: the rolling
// resistance coefficients (with friction only).
SystemSpec mixed_bed(bool friction, bool rolling, bool big, bool one_material) {
  Props p;
  const double side = 0.025;
  SystemSpec s;
  s.set_box({0, 0, 0}, {side, side, side}, {true, true, false});
  const int a = s.materials.add({"a", p.density, p.E, p.poisson});
  const int b = s.materials.add({"b", 1.5 * p.density, 3 * p.E, 0.25});
  const int c = s.materials.add({"c", 0.8 * p.density, 0.5 * p.E, 0.35});
  const bool roll = friction && rolling;
  s.materials.set_default({DampingLaw::Tsuji, 0.3, friction ? 0.5 : 0.0, roll ? 0.05 : 0.0});
  s.materials.set_pair(a, c, {DampingLaw::Brilliantov, 2e-5, friction ? 0.3 : 0.0, 0.0});
  s.materials.set_pair(b, c, {DampingLaw::Tsuji, 0.5, 0.0, roll ? 0.02 : 0.0});
  s.gravity = {0, 0, -9.81};
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> pos(0, side), rad(0.25e-3, 1e-3), vel(-0.3, 0.3);
  std::uniform_int_distribution<int> mat(0, 2);
  const int nbig = big ? 3 : 0;
  for (int i = 0; i < 3000 + nbig; ++i) {
    ParticleSpec q;
    q.radius = i < nbig ? 4.5e-3 : rad(rng);
    q.x = {pos(rng), pos(rng), i < nbig ? side / 2 : pos(rng)};
    q.v = {vel(rng), vel(rng), vel(rng)};
    q.w = {vel(rng) * 300, vel(rng) * 300, vel(rng) * 300};
    q.material = mat(rng);
    if (one_material) q.material = a;
    s.add_particle(q);
  }
  return s;
}

SimOptions options(int chunks) {
  SimOptions o = test_options();
  o.pair_chunks = chunks;
  o.max_overlap_ratio = 1e9;  // random placement overlaps
  o.dt = 1e-7;
  return o;
}

// Serial: equal bit for bit. OpenMP: within `bound` of the largest value.
void expect_same(const std::vector<std::array<double, 3>>& a, const std::vector<std::array<double, 3>>& b,
                 double bound, const char* what) {
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(largest(a), 0.0) << what;
  if (kOneThread) {
    long differ = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      for (int c = 0; c < 3; ++c) differ += a[i][c] != b[i][c];
    EXPECT_EQ(differ, 0) << what << ": components that differ";
  } else {
    EXPECT_LT(relative_difference(a, b), bound) << what;
  }
}

// The largest number of listed partners of one row (the chunks hold 64 contacts).
int longest_row(const Simulation& sim) {
  const HostListRows rows = host_rows(sim.neighbors(), sim.size());
  int m = 0;
  for (int i = 0; i < sim.size(); ++i) m = std::max(m, rows.start[i + 1] - rows.start[i]);
  return m;
}

void expect_kernels_agree(bool friction, bool rolling, int pair_blocks, bool one_material = false) {
  if (!kHost) GTEST_SKIP() << "GPU backends run the row kernel only";
  // (the large spheres make cells so large that the list gives no blocks: the blocks run without them)
  SystemSpec bed = mixed_bed(friction, rolling, pair_blocks == 0, one_material);
  if (one_material) {  // a table of one material: every pair has the default law
    SystemSpec one;
    one.box = bed.box;
    one.gravity = bed.gravity;
    one.materials.add(bed.materials.material(0));
    one.materials.set_default(bed.materials.law(0, 0));
    one.particles = bed.particles;
    bed = one;
  }
  SimOptions row_opt = options(0), chunk_opt = options(1);
  row_opt.pair_blocks = chunk_opt.pair_blocks = pair_blocks;
  Simulation rows(bed, row_opt), chunks(bed, chunk_opt);
  if (pair_blocks == 0) {
    ASSERT_GT(longest_row(chunks), 64) << "the bed should have a row longer than a chunk";
  }
  rows.evaluate_forces();
  chunks.evaluate_forces();
  if (pair_blocks == 1) {
    ASSERT_GT(chunks.pair_block_rows(), 0) << "the list should allow blocks";
  }
  // (bounds on OpenMP: FP64 a few ulp of the largest force; FP32 pair arithmetic ~20 terms of FP32 round-off;
  // after 200 steps, FP64: the header's; FP32: the growth test_pair_blocks.cpp measured, x 20-60)
  const bool mixed = test_options().precision == Precision::Mixed;
  const bool chatter = friction && rolling;  // (the flips of ω̂ of the header)
  HostSnapshot a = rows.snapshot(), b = chunks.snapshot();
  expect_same(a.force, b.force, mixed ? 1e-6 : 1e-12, "force");
  if (friction) expect_same(a.torque, b.torque, mixed ? 1e-6 : 1e-12, "torque");  // (none without friction)
  rows.step(200);
  chunks.step(200);
  EXPECT_GT(chunks.rebuilds(), 1);
  a = rows.snapshot();
  b = chunks.snapshot();
  expect_same(a.x, b.x, mixed ? 1e-7 : chatter ? 1e-11 : 1e-12, "x after 200 steps");
  expect_same(a.v, b.v, mixed ? 1e-5 : chatter ? 1e-9 : 1e-12, "v after 200 steps");
  // (w: the initial spins, without friction)
  expect_same(a.w, b.w, mixed ? 1e-4 : chatter ? 3e-5 : 1e-12, "w after 200 steps");
  // (ξ too: a wrong history changes the tangential forces)
  expect_same(a.force, b.force, mixed ? 1e-4 : chatter ? 1e-8 : 1e-12, "force after 200 steps");
}

}  // namespace

TEST(PairKernels, ChunkedEqualsRowKernelWithFrictionAndRolling) { expect_kernels_agree(true, true, 0); }
TEST(PairKernels, ChunkedEqualsRowKernelWithFriction) { expect_kernels_agree(true, false, 0); }
TEST(PairKernels, ChunkedEqualsRowKernelFrictionless) { expect_kernels_agree(false, false, 0); }
TEST(PairKernels, ChunkedEqualsRowKernelOneMaterial) { expect_kernels_agree(true, true, 0, true); }
// the blocks of rows of pair_blocks.hpp run the chunked kernel over each block
TEST(PairKernels, ChunkedEqualsRowKernelInBlocks) { expect_kernels_agree(true, true, 1); }
