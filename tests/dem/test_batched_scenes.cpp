// Scenes batched in one world (issue 9): a scene run among others, in the same space, with their own
// vibrating floors, particles added and removed mid-run, and neighbour rebuilds at other steps than its
// own, moves exactly as it moves alone. On Serial bit for bit: its cells, rows' order, neighbour lists
// and wall loop are its own (kokkos_kernels/neighbor_list.hpp, walls.hpp). On backends that sum contact
// forces with atomics or per-thread copies (OpenMP, CUDA) two runs of even one scene differ by round-off
// that the contacts amplify; there the bound is on a short run (see BatchedScenes.WithinRoundOff).
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "core/scenes/settle.hpp"
#include "core/simulation.hpp"
#include "tests/common/backend.hpp"
#include "tests/dem/helpers.hpp"

using namespace sievelab;

namespace {

constexpr int kPerScene = 300;
constexpr int kAdded = 5;

// The settle scene (core/scenes/settle.hpp) shrunk to 300 spheres in a 12 mm box, its floor vibrated.
SystemSpec one_scene(double jitter, double amplitude, double frequency) {
  SettleParams p;
  p.n = kPerScene;
  p.side = 0.012;
  p.jitter = jitter;
  SystemSpec s = settle_scene(p);
  for (Wall& w : s.walls) set_vibration(w, amplitude, frequency, {0, 0, 1}, 0.0);
  return s;
}

// Spheres dropped onto scene `scene` mid-run (high above its bed: z = 60 mm).
std::vector<ParticleSpec> late_spheres(int scene, double shift) {
  std::vector<ParticleSpec> ps(kAdded);
  for (int k = 0; k < kAdded; ++k) {
    ps[k].x = {0.001 + 0.0022 * k + shift, 0.006, 0.060};
    ps[k].v = {0.0, 0.0, -0.5};
    ps[k].radius = 0.001;
    ps[k].scene_id = scene;
  }
  return ps;
}

struct SceneARun {
  HostSnapshot scene_a;  // scene A's particles, tags as in the run alone
  long rebuilds = 0;
  long partial = 0;      // of them, rebuilds of some scenes' rows only (core/simulation_partial_rebuild.cpp)
  long contacts = 0;     // particle–particle contacts of scene A at the end (alone)
  std::vector<RetiredScene> retired;  // scenes the world took out
  int left_in_c = 0;                  // particles of scene C at the end
};

// Scene A (jitter 0.1 mm, A = 0.5 mm at 40 Hz) alone, for `steps` steps, spheres added at steps / 2.
SceneARun alone(long steps) {
  SystemSpec s = one_scene(1e-4, 5e-4, 40);
  Simulation sim(s, test::test_options());
  sim.step(steps / 2);
  sim.add_particles(late_spheres(0, 0.0));
  sim.step(steps - steps / 2);
  std::vector<int> pc, wc;
  sim.contact_counts(pc, wc);
  long contacts = 0;
  for (int c : pc) contacts += c;
  SceneARun out;
  out.scene_a = sim.snapshot();
  out.rebuilds = sim.rebuilds();
  out.partial = sim.partial_rebuilds();
  out.contacts = contacts / 2;
  return out;
}

// The world: B (scene 0), A (scene 1), C (scene 2), overlapping in space; B and C shaken harder; at
// steps / 2, C gets spheres, then A gets its own, and a sink takes C's new spheres one step later. With
// `projectile`, C also gets a sphere shot into its bed at 300 m/s (2 mm a step), which C cannot survive:
// the overlap limit trips a few steps later.
SceneARun batched(long steps, int keep_spare_buffers = -1, double rebuild_join = 1.0, bool projectile = false,
                  bool retire = true, int compressed_list = -2) {
  SystemSpec world = one_scene(1e-4, 0, 0);  // box and materials; particles and walls replaced below
  world.particles.clear();
  world.walls.clear();
  const SystemSpec scenes[3] = {one_scene(2e-4, 1.5e-3, 25), one_scene(1e-4, 5e-4, 40), one_scene(2.2e-4, 1e-3, 60)};
  for (int k = 0; k < 3; ++k) {
    for (ParticleSpec p : scenes[k].particles) {
      p.scene_id = k;
      world.add_particle(p);
    }
    for (Wall w : scenes[k].walls) {
      w.scene_id = k;
      world.add_wall(w);
    }
  }
  SimOptions opt = test::test_options();
  opt.keep_spare_buffers = keep_spare_buffers;
  opt.rebuild_join = rebuild_join;
  opt.retire_failed_scenes = retire;
  if (compressed_list > -2) opt.compressed_list = compressed_list;  // (−2: as test_options says)
  opt.warn = false;
  Simulation sim(world, opt);
  EXPECT_EQ(sim.scenes(), 3);
  sim.step(steps / 2);
  std::vector<ParticleSpec> to_c = late_spheres(2, 0.001);
  if (projectile) {
    ParticleSpec p = to_c.front();
    p.x = {0.006, 0.006, 0.054};  // below the sink, 6 mm above the lattice's top
    p.v = {0.0, 0.0, -300.0};
    to_c.push_back(p);
  }
  sim.add_particles(to_c);
  const int first_a = sim.add_particles(late_spheres(1, 0.0));
  sim.step(1);
  Sink sink;
  sink.axis = 2;
  sink.above = 0.055;  // above the lattice (48 mm), below the new spheres
  sink.scene_id = 2;
  const auto removed = sim.apply_sinks({sink});
  EXPECT_EQ(static_cast<int>(removed.size()), kAdded);  // C's new spheres, nobody of A's
  for (const auto& r : removed) EXPECT_EQ(r.scene_id, 2);
  sim.step(steps - steps / 2 - 1);
  const HostSnapshot h = sim.snapshot();
  SceneARun out;
  out.rebuilds = sim.rebuilds();
  out.partial = sim.partial_rebuilds();
  out.retired = sim.retired_scenes();
  for (std::size_t i = 0; i < h.size(); ++i) {
    out.left_in_c += h.scene_id[i] == 2;
    if (h.scene_id[i] != 1) continue;
    const int t = h.tag[i];
    out.scene_a.x.push_back(h.x[i]);
    out.scene_a.v.push_back(h.v[i]);
    out.scene_a.w.push_back(h.w[i]);
    out.scene_a.tag.push_back(t < 2 * kPerScene ? t - kPerScene : t - first_a + kPerScene);
  }
  return out;
}

double worst_difference(const SceneARun& a, const SceneARun& b, bool& same_bits) {
  same_bits = true;
  double worst = 0;
  for (std::size_t i = 0; i < a.scene_a.x.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      same_bits = same_bits && a.scene_a.x[i][c] == b.scene_a.x[i][c] && a.scene_a.v[i][c] == b.scene_a.v[i][c] &&
                  a.scene_a.w[i][c] == b.scene_a.w[i][c];
      worst = std::max(worst, std::fabs(a.scene_a.x[i][c] - b.scene_a.x[i][c]));
    }
  return worst;
}

// Two runs of the world that must not differ (an option that changes nothing): the same rebuilds, partial
// ones among them, and scene A bit for bit.
void expect_same_run(const SceneARun& a, const SceneARun& b) {
  ASSERT_EQ(b.scene_a.x.size(), a.scene_a.x.size());
  EXPECT_EQ(b.rebuilds, a.rebuilds);
  EXPECT_GT(b.partial, 0);
  EXPECT_GT(b.rebuilds, 5);
  bool same = false;
  const double worst = worst_difference(a, b, same);
  EXPECT_TRUE(same) << "worst position difference " << worst << " m";
}

}  // namespace

TEST(BatchedScenes, SceneInABatchRunsBitForBitAsAlone) {
  if (!test::is_serial()) GTEST_SKIP() << "bit for bit only on Serial (fixed summation order)";
  const long steps = 20000;  // 0.04 s: the bed has landed on the shaken floor and is in contact
  const SceneARun a = alone(steps), b = batched(steps);
  ASSERT_EQ(a.scene_a.x.size(), static_cast<std::size_t>(kPerScene + kAdded));
  ASSERT_EQ(b.scene_a.x.size(), a.scene_a.x.size());
  for (std::size_t i = 0; i < a.scene_a.tag.size(); ++i) ASSERT_EQ(a.scene_a.tag[i], b.scene_a.tag[i]);
  // the world rebuilt at other steps too (B and C move differently), so the equality is not trivial
  EXPECT_GT(b.rebuilds, a.rebuilds);
  EXPECT_GT(a.rebuilds, 10);
  // most of the world's rebuilds touched some scenes' rows only; a scene alone never needs that
  EXPECT_GT(b.partial, b.rebuilds / 2);
  EXPECT_EQ(a.partial, 0);
  EXPECT_GT(a.contacts, 50);  // a shaken bed in contact: friction and wall history took part
  bool same = false;
  const double worst = worst_difference(a, b, same);
  std::printf("[ batch ] %ld rebuilds alone, %ld in the world (%ld partial), %ld contacts in A; worst position difference %.3e m\n",
              a.rebuilds, b.rebuilds, b.partial, a.contacts, worst);
  EXPECT_TRUE(same) << "worst position difference " << worst << " m";
}

// Other backends: over 300 steps (the spheres fall and the first ones land) the round-off of unordered
// force sums stays far below 1 nm (the run alone against itself differs by as much); 1e-9 m is 1e-6 of a
// diameter, and a scene mixed up with another (a wrong wall, a neighbour of another scene) would move it
// by millimetres.
TEST(BatchedScenes, WithinRoundOff) {
  const long steps = 300;
  const SceneARun a = alone(steps), b = batched(steps);
  ASSERT_EQ(b.scene_a.x.size(), a.scene_a.x.size());
  bool same = false;
  const double worst = worst_difference(a, b, same);
  std::printf("[ batch ] %ld steps: worst position difference %.3e m (%s)\n", steps, worst,
              same ? "bit for bit" : "round-off");
  EXPECT_LT(worst, 1e-9);
}

// The buffers a rebuild sorts into are kept for the next rebuild on GPUs and freed on the host; either way
// the run is the same, bit for bit on Serial, through rebuilds, additions and a sink (both paths are
// exercised here, whatever the backend's default).
TEST(BatchedScenes, KeptSpareBuffersChangeNothing) {
  if (!test::is_serial()) GTEST_SKIP() << "bit for bit only on Serial (fixed summation order)";
  const long steps = 6000;
  expect_same_run(batched(steps, 0), batched(steps, 1));
}

// The neighbour list compressed (the host's default) or padded (the GPU's): the same run bit for bit on
// Serial, through full and partial rebuilds (a partial one merges the rebuilt rows into a compressed list,
// and writes them in place in a padded one), particles added and a sink.
TEST(BatchedScenes, ListLayoutsChangeNothing) {
  if (!test::is_serial()) GTEST_SKIP() << "bit for bit only on Serial (fixed summation order)";
  const long steps = 6000;
  expect_same_run(batched(steps, -1, 1.0, false, true, 0), batched(steps, -1, 1.0, false, true, 1));
}

// Scenes that join another's rebuild (SimOptions::rebuild_join < 1, the GPU default) share rebuild events:
// the world rebuilds less often, and scene A still moves as alone. A scene rebuilt early has another row
// order, so its force sums differ by round-off, which the contacts amplify; over 3000 steps (the spheres
// land on the shaken floors, 2 mm below their start, with rebuilds of every scene) the bound of 1e-7 m is
// 5e-5 of a diameter, while a contact missed because a list was stale would change an overlap of order
// 1e-5 m (the beds' weight on soft spheres) and move the spheres by that much.
TEST(BatchedScenes, JoinedRebuildsAreFewerAndChangeOnlyRoundOff) {
  const long steps = 3000;
  const SceneARun a = alone(steps), own = batched(steps, -1, 1.0), joined = batched(steps, -1, 0.5);
  ASSERT_EQ(joined.scene_a.x.size(), a.scene_a.x.size());
  bool same = false;
  const double worst = worst_difference(a, joined, same);
  const double worst_own = worst_difference(a, own, same);
  std::printf("[ batch ] %ld steps: %ld rebuilds alone, %ld in the world, %ld when joined; worst position difference %.3e m joined, %.3e m not\n",
              steps, a.rebuilds, own.rebuilds, joined.rebuilds, worst, worst_own);
  EXPECT_GT(a.rebuilds, 2);
  EXPECT_LT(joined.rebuilds, own.rebuilds);
  EXPECT_LT(worst, 1e-7);
}

// A scene that fails in a batch (C, hit by a sphere at 300 m/s: an overlap far past the limit) is taken out
// of the world, its particles removed and its error kept, and the others run on as they would have: A bit
// for bit as alone on Serial, through the rebuilds after the removal (2000 steps); elsewhere within the
// round-off bound of WithinRoundOff (300 steps).
TEST(BatchedScenes, AFailedSceneIsTakenOutAndTheOthersRunOn) {
  const long steps = test::is_serial() ? 2000 : 300;
  const SceneARun a = alone(steps), b = batched(steps, -1, 1.0, true);
  ASSERT_EQ(b.retired.size(), 1u);
  EXPECT_EQ(b.retired[0].scene, 2);
  EXPECT_NE(b.retired[0].reason.find("overlap of"), std::string::npos) << b.retired[0].reason;
  EXPECT_GT(b.retired[0].step, steps / 2 + 1);  // after the sink's step: C's spheres had left by the sink
  EXPECT_LT(b.retired[0].step, steps / 2 + 10);
  EXPECT_EQ(b.left_in_c, 0);
  ASSERT_EQ(b.scene_a.x.size(), a.scene_a.x.size());
  bool same = false;
  const double worst = worst_difference(a, b, same);
  if (test::is_serial())
    EXPECT_TRUE(same) << "worst position difference " << worst << " m";
  else
    EXPECT_LT(worst, 1e-9);
}

// Without retire_failed_scenes (a run of one scene, or a caller that wants it) the failure stops the world
// and names the scene.
TEST(BatchedScenes, AFailedSceneStopsTheWorldUnlessRetired) {
  try {
    batched(300, -1, 1.0, true, false);
    ADD_FAILURE() << "no SimulationError";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("scene 2 of the batch: step "), std::string::npos) << e.what();
  }
}
